#pragma once
// Analytic equilibrium answers (METHOD.md section 6), named as the diagnostics.
// Meniscus between walls a width W apart, contact angle theta through the main phase (taken from
// the left wall): R = W / (2 |cos theta|), A_seg = R^2 (|pi/2 - theta| - |cos theta| sin theta),
// the level at the wall moves by sign(cos theta) A_seg / W and the centre by that minus
// sign(cos theta) R (1 - sin theta).
// Drop on the wall Params::diagnostics_wall with area A = N_main dx^2: A = R^2 (theta - sin theta
// cos theta), contact_length = 2 R sin theta, height = R (1 - cos theta), both angles theta (theta:
// the wall's static angle); with a hysteresis window on that wall, contact_drift 0; spread by
// line friction alone (FollowsSpreadingLaw), law_deviation 0 (spreading_law.h). With a body
// force across that wall the drop is the Young-Laplace shape of sessile_drop.h instead (contact
// length and height only). Free drop of
// area A = N_main dx^2 = pi R^2: pressure_jump = sigma / R (2D Laplace), deformation 0 and every
// speed 0 at rest (what moves is spurious). A drop that starts as an ellipse oscillates in the n =
// 2 mode: period and decay_rate are those of the least damped normal mode of the viscous linear
// theory (drop_mode.h), the period times the share of a square periodic box (README,
// "Convergence", derives both).
#include <limits>

#include "diagnostics.h"

namespace droplab {

// The radius of a disc of N_main lattice cells, sqrt(N_main dx^2 / pi): a free drop's R.
double AreaRadius(const Params& params, int main_phase_particles);

// Whether the main phase is filled into an ellipse that is not a circle: the drop oscillates.
bool StartsAsEllipse(const Params& params);

// b = (rho_main - rho_around) g_w / sigma of sessile_drop.h for the diagnostics wall, g_w the
// body force's component towards it (the other phase around the drop), the force a ramp ends
// at; 0 without one.
double PressingCurvature(const Params& params);

// Whether the drop's spreading has Blake's law of spreading_law.h to follow: the contact-line
// force model with line friction, no window and no body force across the wall.
bool FollowsSpreadingLaw(const Params& params);

// The meniscus between walls `width` apart at contact angle th (radians, through the main
// phase): the arc's radius (infinite: flat), the level's move at the walls and at the centre.
struct Meniscus {
  double radius = std::numeric_limits<double>::infinity();
  double rise = 0, centre = 0;
};
Meniscus MeniscusShape(double width, double th);

// The circular cap of `area` on a wall at contact angle th (radians).
struct Cap {
  double radius = 0, contact_length = 0, height = 0;
};
Cap CapShape(double area, double th);

// Names and values of the answers this case has (none for a case without diagnostics).
Diagnostics ReferenceAnswers(const Params& params, int main_phase_particles);

}  // namespace droplab
