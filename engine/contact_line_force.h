#pragma once
// The contact-line force (Params::contact_model = kForce), after Huber, Keller, Hirschler &
// Nieken (J. Comput. Phys. 310, 2016): the contact angle is not imposed but is where the force
// on the line vanishes. README, "Contact lines", gives the equations and the measured checks.
// Every step, on every wall:
// 1. The lines and their dynamic angles theta_d (contact_lines.h), those whose particles hold
//    the interface's 0.5 level. The wall particles within 3h
//    of a line continue the interface at theta_d (wall_adhesion.h), so that the wall's colour
//    neither pushes nor pulls the line; no normal is turned.
// 2. Young's balance at the line: the solid's interfaces pull it along the wall with
//    sigma_sg - sigma_sl = sigma cos theta_s, the liquid-liquid interface with sigma cos of its
//    own angle. A surface force summed over the interface down to the wall already carries the
//    second (on an arc, sigma kappa n sums to the change of the tangent, so the part of the
//    interface below a cut pulls the fluid with sigma (cos theta_wall - cos theta_cut)). So the
//    interface's pull P is measured as the surface force applies it: sigma cos theta_cut at the
//    cut 2h + 2 dx from the wall (nhat . nhat_w of the interface particles within dx of it),
//    plus the surface force along the wall on the particles of this side of the interface below
//    it. What the wall adds is the rest, F_Y = sigma cos theta_s - P, along t, the way the main
//    phase advances. Taking P as sigma cos theta_d instead (theta_d the arc angle) leaves the
//    static angles as good but lets the wall hold more than the window allows: the discrete
//    surface force near the wall is not exactly the arc's (README, Contact lines).
// 3. Hysteresis is a static friction, line friction a kinetic one: with the window
//    [theta_R, theta_A] the wall's force on the line lies in
//      [sigma cos theta_A - P, sigma cos theta_R - P] - zeta U,
//    U the line's speed along t and zeta = Params::line_friction. Inside that interval it is
//    the force that stops each of the line's particles (their other forces cancelled, their
//    speed taken out over the step; a hold on their mean alone let the phases trade places
//    under a line held still, and a drop at 0.9 times the Furmidge load slid); at an end the
//    line moves and feels that end (Coulomb). A closed window makes the interval the one point
//    F_Y - zeta U. Summed over a drop's two lines, with the interface's own pulls, the wall then
//    holds at most sigma (cos theta_R - cos theta_A) per unit length, the 2D Furmidge threshold.
// 4. The force is spread over the fluid particles of both phases within 2h of the wall along
//    the line, by the interface's delta function: weights V_i |n_i| W(d_i), d_i the distance to
//    the wall surface, summed to 1. U is the contact point's speed: the interface moves with
//    the fluid's velocity normal to it, so U = sum(w_i u_i . nhat_i) / sum(w_i nhat_i . t)
//    over the members on the interface's level (the particles' own mean velocity along t is
//    about twice that under a spreading drop: they run along the interface down onto the
//    wall, which does not move the line). The friction is taken at the step's end speed
//    (implicitly), so it is stable for any zeta.
// 5. Params::wall_support (off unless set): at a line's foot the curvature runs to several
//    times the drop's and its surface force presses the particles there into the wall faster
//    than their pressure answers; a solid carries that normal load (the part of the interface's
//    pull across the wall, sigma sin theta, that Young's balance leaves to the substrate). With
//    it, the members closer to the wall than the first layer's dx / 2 lose the surface force's
//    component into the wall.
#include <vector>

#include "contact_lines.h"
#include "kernel.h"
#include "params.h"
#include "state.h"

namespace droplab {

// Step 1: the lines on every wall, each imposing its own measured angle on the wall particles
// near it. `contact` as for FindContactLinesOn.
std::vector<ContactLine> FindForcedContactLines(const Params& params,
                                                const std::vector<int>& contact, State& state);

// Steps 2 to 4: adds the wall's force on each line to accel (and accel_surface) of its
// particles, after every other force of the step; records each line's speed and force. `dt` is
// the step being taken (0 for the evaluation before the first).
void ApplyContactLineForce(const Params& params, const Kernel2D& kernel, double dt,
                           std::vector<ContactLine>& lines, State& state);

}  // namespace droplab
