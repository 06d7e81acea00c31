#pragma once
// Measurements of the interface (METHOD.md section 7), taken on the 0.5 level of the smoothed
// colour cbar, interpolated from the fluid particles by a linear least-squares fit.
// Meniscus (tank): rise_left, rise_right, level_centre, relative to Params::meniscus_level. The
//   level is found along the first and second fluid layers at each wall and extrapolated
//   linearly to the wall plane, where the analytic answer is stated (the first layer alone
//   lies half a spacing off the wall, where a steep meniscus is already lower).
// Drop (resting on the wall Params::diagnostics_wall; "left" and "right" as seen with the picture
//   turned so that this wall is the floor: along +x on the bottom, -x on the top, -y on the left
//   wall, +y on the right): contact_length from the main phase's extent along the first two fluid
//   layers, extrapolated to the wall the same way; contact_left, contact_right, the ends of that
//   extent (coordinates along the wall's axis, x or y); contact_speed, the mean over the two
//   ends of |the fluid's velocity along the wall| (Shepard mean within the kernel support of
//   the end, on the first layer; the particles carry the contact line); angle_left,
//   angle_right from circles fitted to the interface points more than 2h from the wall on each
//   side of the centroid; height of the interface point farthest from the wall; centroid_x,
//   centroid_y of the main phase; wall_fraction, the main-phase particles within dx of the
//   wall over their number when the solver started (0: detached; NaN if none touched then).
// Free drop (main phase away from every wall, METHOD.md section 6's Laplace case): pressure_jump,
//   the mean pressure of the fluid within R / 2 of the main phase's centroid less the mean beyond
//   R + 2h (R = sqrt(N_main dx^2 / pi), the radius of the drop's area); deformation,
//   (I_xx - I_yy) / (I_xx + I_yy) of the main phase's second moments about the centroid (0 for a
//   disc, (a^2 - b^2) / (a^2 + b^2) for an ellipse with semi-axes a along x and b along y, so
//   its sign follows an n = 2 oscillation); centroid_x, centroid_y; mean_speed of the fluid
//   (with max_speed, the spurious currents).
// Under the contact-line force (Params::contact_model = kForce), drops and menisci add
//   line_angle_left, line_angle_right, the dynamic angle of each contact line as the force reads
//   it (contact_lines.h), line_speed_left, line_speed_right, its speed along the wall
//   (positive advancing; contact_line_force.h), and line_force_left, line_force_right, the
//   force per unit length the wall puts on it along the wall (N/m, positive advancing).
// Every case: kinetic_energy (J per metre of depth), max_speed, max_density_error.
// A quantity that cannot be measured (no interface crossing found) is NaN.
#include <string>
#include <vector>

#include "circle_fit.h"
#include "solver.h"

namespace droplab {

struct Diagnostics {
  std::vector<std::string> names;
  std::vector<double> values;
  double Get(const std::string& name) const;  // NaN when absent
};

std::vector<std::string> DiagnosticNames(const Params& params);

// How tables and panels show a diagnostic: lengths in mm, angles in degrees (the units of the
// paper and METHOD.md), pressures in Pa, speeds in m/s, ratios bare. Shown value = value * scale.
struct DiagnosticUnit {
  const char* unit;
  double scale;
};
DiagnosticUnit UnitOf(const std::string& name);
Diagnostics Measure(const Solver& solver);

// cbar at p from a kernel-weighted linear fit to the fluid particles around it (exact for a linear
// field, so unbiased next to a wall); NaN where no fluid is near.
// With `nonzero_cells` (CellGrid::MarkCells of the fluid particles with cbar != 0), points far
// from the interface skip the fit (colour_fit.h).
double SampleColour(const Solver& solver, const Vec2& p,
                    const std::vector<std::uint8_t>* nonzero_cells = nullptr);

// Points where the 0.5 level of cbar crosses the edges of a grid of spacing `step` over the box.
std::vector<Vec2> InterfacePoints(const Solver& solver, const Vec2& lo, const Vec2& hi,
                                  double step);

}  // namespace droplab
