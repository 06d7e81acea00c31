#pragma once
// Contact-angle hysteresis (README, "Contact-angle hysteresis", gives the reasoning). On a wall
// whose window [theta_R, theta_A] is open (WallSpec::HasWindow), every step:
// 1. Contact lines are found: the contact-line particles of wall_adhesion.h (reliable normal,
//    nearest wall particle within the turned depth), grouped by wall and by position along it,
//    a gap of more than the kernel support starting a new line.
// 2. Each line's angle is measured where the wall's rules no longer shape the interface, beyond
//    2h + 2 dx from the wall, and followed down to the wall on the interface's own curvature
//    (contact_hysteresis.cpp, ArcAngle; the curvature is the last step's): the macroscopic angle
//    that experiments call theta_A and theta_R, and that the drop diagnostics fit. Where no
//    particle is there (a film thinner than that), from the sum of the line's own computed
//    normals before they are turned, acos(nhat . nhat_w). Through the main phase, like the
//    wall's angle.
// 3. The line imposes theta clamped to the window: inside it, its own angle, so the adhesion
//    neither pushes nor pulls it; outside, the end it passed, which drives it back as a static
//    angle would. The wall particles of that wall within 3h of the line's particles take the
//    imposed angle (their colour continues the interface at it, wall_adhesion.h, and the
//    contact-line normals are turned to it); the others keep the wall's static angle.
// 4. A line inside the window is pinned: the velocity and acceleration along the wall of the
//    fluid in the first two layers across it are held at the wall's (zero), so the particles
//    that carry the contact line stay where they are while the drop deforms above them.
//    Outside it they move freely.
// With every window closed none of this runs: the results are the static angle's to the bit.
#include <vector>

#include "neighbours.h"
#include "params.h"
#include "state.h"

namespace droplab {

struct ContactLine {
  int side = 0;           // Side
  double lo = 0, hi = 0;  // its particles' extent along the wall's axis, m
  double measured_deg = 0;
  double imposed_deg = 0;
  bool pinned = false;
};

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
