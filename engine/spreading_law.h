#pragma once
// A 2D drop spread by its contact lines under line friction (Params::line_friction, zeta): where
// the friction dominates the bulk's dissipation each line moves at Blake's linear law,
// U = sigma (cos theta_s - cos theta) / zeta, and the drop stays a circular cap of its area A,
// so its angle is the theta of A = (L / 2)^2 (theta - sin theta cos theta) / sin^2 theta for
// its contact length L. With both lines moving, the quasi-static law is the ordinary
// differential equation
//   dL/dt = 2 sigma (cos theta_s - cos theta(L)) / zeta,
// integrated here by fourth-order Runge-Kutta (README, Contact lines).
#include <vector>

namespace droplab {

// The angle, in radians, of the circular cap of area `area` on a base `contact_length` (both > 0).
double CapAngle(double area, double contact_length);

// L at each of `times` (ascending, all >= t0) of a drop of area `area` that has contact length
// `l0` at t0, on a wall of static angle `theta_s` (radians), with tension sigma and line
// friction zeta.
std::vector<double> SpreadingByLineFriction(double area, double sigma, double theta_s, double zeta,
                                            double t0, double l0, const std::vector<double>& times);

// The largest |L / L_law - 1| over a run's rows (t, contact length, the two fitted angles in
// degrees), the law integrated from the first row whose angles are both below 150 degrees:
// before that the drop is still the disc it started as touching the wall, not a cap with two
// lines. NaN where no row is.
double DeviationFromSpreadingLaw(double area, double sigma, double theta_s, double zeta,
                                 const std::vector<double>& t, const std::vector<double>& length,
                                 const std::vector<double>& angle_left,
                                 const std::vector<double>& angle_right);

}  // namespace droplab
