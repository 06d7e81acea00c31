#pragma once
// Contact lines, found and measured for the hysteresis window (contact_hysteresis.h) and the
// contact-line force (contact_line_force.h).
// 1. The contact-line particles of wall_adhesion.h (reliable normal, nearest wall particle
//    within the turned depth), on the walls asked for, grouped by wall and by position along
//    it, a gap of more than the kernel support starting a new line.
// 2. Each line's angle is measured where the wall's rules no longer shape the interface, beyond
//    2h + 2 dx from the wall, and followed down to the wall on the interface's own curvature
//    (contact_lines.cpp, ArcAngle; the curvature is the last step's): the macroscopic angle
//    that experiments call theta_A and theta_R, and that the drop diagnostics fit. Where no
//    particle is there (a film thinner than that), from the sum of the line's own computed
//    normals before they are turned, acos(nhat . nhat_w). Through the main phase, like the
//    wall's angle.
#include <array>
#include <vector>

#include "params.h"
#include "state.h"
#include "vec.h"

namespace droplab {

struct ContactLine {
  int side = 0;           // Side
  double lo = 0, hi = 0;  // its particles' extent along the wall's axis, m
  double measured_deg = 0;
  double imposed_deg = 0;  // the angle the wall particles near it continue the interface at
  bool pinned = false;     // hysteresis model: its angle lies in the window
  // The smallest and largest smoothed colour of its particles: a line has the interface's 0.5
  // level between them.
  double cbar_lo = 0, cbar_hi = 0;
  // The unit sum of its particles' computed normals (into the main phase).
  Vec2 normal = Vec2::Zero();
  // Along the wall, normal to the line, the way the main phase advances (unit; zero where the
  // line's normals have no part along the wall).
  Vec2 advancing = Vec2::Zero();
  // Contact-line force model (contact_line_force.h): the line's speed along `advancing`, m/s,
  // and the force per unit length the wall puts on it there, N/m (0 in the angle model).
  double speed = 0;
  double force = 0;
};

// `contact` (size n_fluid): each fluid particle's nearest wall particle within the turned depth,
// or -1 (FindContactParticles). The lines on the walls flagged in `walls`, ordered by wall, then
// along it. Reads the last step's curvature.
std::vector<ContactLine> FindContactLinesOn(const Params& params, const std::vector<int>& contact,
                                            const State& state, const std::array<bool, 4>& walls);

// Sets wall_cos, wall_sin of the wall particles on `walls`: a line's imposed angle within 3h
// of its particles, else their wall's static angle.
void SetWallAnglesNearLines(const Params& params, const std::vector<ContactLine>& lines,
                            const std::array<bool, 4>& walls, State& state);

}  // namespace droplab
