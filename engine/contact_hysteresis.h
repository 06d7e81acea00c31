#pragma once
// Contact-angle hysteresis (README, "Contact-angle hysteresis", gives the reasoning). On a wall
// whose window [theta_R, theta_A] is open (WallSpec::HasWindow), every step:
// 1. Contact lines are found and their angles measured on the walls with a window
//    (contact_lines.h).
// 2. The line imposes theta clamped to the window: inside it, its own angle, so the adhesion
//    neither pushes nor pulls it; outside, the end it passed, which drives it back as a static
//    angle would. The wall particles of that wall within 3h of the line's particles take the
//    imposed angle (their colour continues the interface at it, wall_adhesion.h, and the
//    contact-line normals are turned to it); the others keep the wall's static angle.
// 3. A line inside the window is pinned: the velocity and acceleration along the wall of the
//    fluid in the first two layers across it are held at the wall's (zero), so the particles
//    that carry the contact line stay where they are while the drop deforms above them.
//    Outside it they move freely.
// With every window closed none of this runs: the results are the static angle's to the bit.
// This is the angle model's hysteresis (Params::contact_model = kAngle); under the contact-line
// force the window is a static friction instead (contact_line_force.h).
#include <vector>

#include "contact_lines.h"
#include "neighbours.h"
#include "params.h"
#include "state.h"

namespace droplab {

struct Held {
  int particle;
  int side;  // the wall it is held along
};

// `contact` (size n_fluid): each fluid particle's nearest wall particle within the turned depth,
// or -1 (FindContactParticles). Rewrites wall_cos, wall_sin of the wall particles on walls with
// a window; lists the particles pinned lines hold in `held`, ascending.
std::vector<ContactLine> ApplyHysteresis(const Params& params, const std::vector<int>& contact,
                                         State& state, std::vector<Held>& held);

// Holds the velocity and acceleration of the `held` particles along their wall at zero.
void HoldAlongWalls(const std::vector<Held>& held, State& state);

}  // namespace droplab
