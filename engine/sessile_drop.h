#pragma once
// The 2D drop on a wall under a body force across it: the Young-Laplace shape of a given area.
// Along the interface from the apex, phi the angle its tangent has turned through and zeta the
// depth below the apex, the pressure jump sigma kappa grows with depth as b sigma zeta, where
// b = (rho_drop - rho_around) g_w / sigma and g_w the body force's component towards the wall
// (b > 0 presses the drop on, b < 0 hangs it off). With dzeta / dphi = sin(phi) / kappa,
// d kappa / dphi = b sin(phi) / kappa, so
//   kappa(phi)^2 = kappa_0^2 + 2 b (1 - cos phi)
// in closed form, and the half-width x, the depth zeta and the area below the apex follow by
// quadrature in phi from 0 to the contact angle theta:
//   dx / dphi = cos(phi) / kappa,  dzeta / dphi = sin(phi) / kappa,  dA / dphi = 2 x dzeta / dphi.
// The apex curvature kappa_0 is found by bisection (the area falls as kappa_0 grows). At b = 0
// this is the circular cap of METHOD.md section 6; as b A grows the drop flattens into a puddle
// of height 2 sin(theta / 2) / sqrt(b).
namespace droplab {

struct SessileDrop {
  double contact_length = 0;  // 2 x at phi = theta, m
  double height = 0;          // zeta at phi = theta, m
  double apex_curvature = 0;  // kappa_0, 1/m
};

// theta in radians, in (0, pi); area in m^2, b in 1/m^2. A hanging drop (b < 0) whose curvature
// would reach zero before theta has no such shape: the answer is NaN then.
SessileDrop SessileDropShape(double area, double theta, double b);

}  // namespace droplab
