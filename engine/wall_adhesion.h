#pragma once
// Wall adhesion: the contact-angle boundary condition of Qiang, Liu & Chen 2012, built on
// Brackbill, Kothe & Zemach 1992 (METHOD.md section 3).
// 1. Wall colour, every step. The paper's rule (WallColourRule::kAlongNormal): each wall
//    particle copies the colour of the fluid particle nearest to the point of the first fluid
//    layer in front of it (its probe), so that at the contact line grad cbar lies along the wall
//    instead of pointing into it. That continues the interface into the wall at 90 degrees, and
//    within 2h of the wall the computed normals then lean towards 90 whatever theta is.
//    kAlongContactAngle (the default) continues the interface into the wall straight at theta
//    instead. The interface crosses a wall particle's row D cot(theta) along the wall from where
//    it crosses the probe's row, D the distance from the particle to its probe; so the particle
//    reads the interface at its probe shifted by +-D cot(theta) along the wall, and takes the
//    more main (theta < 90) or less main (theta > 90) of the two readings. A reading is the
//    main-phase fraction of a cell one spacing wide at that place: from a linear fit to the
//    smoothed colour of the last step (colour_fit.h), 1/2 + (signed distance to the 0.5 level)
//    / dx, clamped to [0, 1]. tests/engine/wall_colour_test.cpp checks that a straight interface
//    comes out continued exactly.
//    What it changes in the validation runs is in the README, "Where the method differs".
// 2. Contact-line particles are fluid particles with a reliable normal and a wall particle within
//    the kernel support. Where the curvature sums wall particles (Params::curvature_from_walls,
//    off by default: surface_tension.h), those that take part in it are exactly the ones with a
//    reliable normal within the support of a contact-line particle. Both get
//      nhat = nhat_w cos(theta) + nhat_t sin(theta),  nhat_t = unit(n - (n . nhat_w) nhat_w),
//    nhat_w pointing into the wall, theta measured through the main phase, and keep |n|.
//    A fluid particle takes nhat_w and theta from its nearest wall particle.
//    Only the contact-line particles closer than Params::turned_depth_dx to the wall surface are
//    turned (default: the first fluid layer). METHOD.md turns all within 2h; that leaves the
//    interface within 2h of the wall without curvature of its own (every normal there is the
//    same), and it lies there as if the angle were 90 degrees.
#include <vector>

#include "kernel.h"
#include "neighbours.h"
#include "params.h"
#include "state.h"

namespace droplab {

// The fluid particles near the points each wall particle reads its colour at (its probe shifted
// both ways along the wall), kept between steps like the pair candidates: every fluid particle
// within the support plus the neighbour skin, ascending. Rebuilt, points and lists, when the
// neighbour list rebuilds its candidates; whoever changes the walls' angles, which move the
// points, clears it (Solver::SetParams). A step's fits then filter a short list instead of
// searching the grid and sorting: the tank's walls read water nearly everywhere, so their fits
// are a large part of its step (README, Speed).
struct WallReadings {
  long long built_at_rebuild = -1;  // NeighbourList::rebuilds() when built
  std::vector<Vec2> points;         // 2 per wall particle; NaN where it reads straight ahead
  std::vector<int> offset, fluid;   // fluid[offset[q], offset[q + 1]) near points[q]
};

// The wall particles' entries of `colour` (the state's), from `lagged`: the state with the
// fluid's colour and the previous evaluation's cbar, since this evaluation's cbar needs the
// walls' colour first (the solver's constructor evaluates twice so that the first step has one).
void AssignWallColour(const Params& params, const Kernel2D& kernel, const NeighbourList& neighbours,
                      const State& lagged, std::vector<double>& colour, WallReadings& readings);

// Turns the normal n to the contact angle; returns n unchanged where n is parallel to nhat_w
// (no in-wall direction to turn towards) or zero.
Vec2 TurnToContactAngle(const Vec2& n, const Vec2& wall_normal, double cos_theta, double sin_theta);

// The contact-line particles: for each fluid particle with a reliable normal and a wall
// particle within the support, the nearest such wall particle in `all` (else -1); in `turned`
// the same for those closer than `turned_depth` to the wall surface (METHOD.md: 2h, all of
// them), else -1. `r2` (size n_fluid) is scratch, kept by the caller.
void FindContactParticles(const PairList& pairs, double turned_depth, double dx, const State& state,
                          std::vector<int>& all, std::vector<int>& turned, std::vector<double>& r2);

// Rewrites normal and unit_normal of the wall particles that contact-line particles (`all`)
// reach (if turn_walls: only the curvature reads them, and only when it sums wall particles),
// and of the `turned` contact-line particles.
void ApplyContactAngle(const PairList& pairs, bool turn_walls, const std::vector<int>& all,
                       const std::vector<int>& turned, State& state);

}  // namespace droplab
