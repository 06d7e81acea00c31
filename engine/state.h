#pragma once
// The evolving particle state, stored as structure of arrays. Fluid particles come first,
// [0, n_fluid), wall (dummy) particles after them, [n_fluid, size()). Wall particles never move.
// The arrays are grouped by what the step's stages read and write (solver.h): a stage takes the
// groups it reads as const and writes the ones it changes, so its signature says which.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "vec.h"

namespace droplab {

// Where the particles are, how they move, and their matter: what the integrator advances, the
// equation of state and the walls' extrapolation fill in, and every sum over pairs weighs by.
struct Kinematics {
  int n_fluid = 0;
  std::vector<Vec2> pos;
  std::vector<Vec2> vel;    // walls: the extrapolated no-slip velocity (Adami 2012)
  std::vector<double> rho;  // walls: rho/rho0 factor from the inverse EOS (see wall_boundary.h)
  std::vector<double> pressure;
  std::vector<double> mass;    // walls: unused
  std::vector<double> volume;  // m / rho for fluid, dx^2 for walls
  std::vector<int> phase;      // -1 for walls
  std::vector<double> drho;    // d rho / dt

  int size() const { return static_cast<int>(pos.size()); }
  int n_wall() const { return size() - n_fluid; }
  bool is_wall(int i) const { return i >= n_fluid; }
  // The fluid particles of phase `ph` (the main phase's give the drop's area).
  int ParticlesOfPhase(int ph) const {
    return static_cast<int>(std::count(phase.begin(), phase.begin() + n_fluid, ph));
  }
};

// The interface: the colour, smoothed, its normals and curvature.
struct InterfaceFields {
  std::vector<double> colour;     // c: 1 main phase, 0 other; walls: copied from the fluid in front
  std::vector<double> cbar;       // smoothed colour
  std::vector<Vec2> normal;       // n = grad cbar (CSPM-corrected, then turned at contact lines)
  std::vector<Vec2> unit_normal;  // nhat, zero where the normal is not reliable
  std::vector<std::uint8_t> reliable;  // N_i
  std::vector<double> curvature;
};

// What the evaluation's forces give each particle.
struct Forces {
  std::vector<Vec2> accel;          // total dv/dt of the last evaluation
  std::vector<Vec2> accel_surface;  // surface-tension part of accel
};

// The walls' own fields, indexed by (i - n_fluid), set up with the walls' angles.
struct WallFields {
  std::vector<Vec2> wall_normal;           // unit, pointing into the wall (nhat_w)
  std::vector<double> wall_cos, wall_sin;  // of the wall's contact angle
  std::vector<Vec2> wall_probe;            // the first-fluid-layer point in front of the particle
  std::vector<int> wall_side;              // Side, or -1 for corner particles
};

struct State : Kinematics, InterfaceFields, Forces, WallFields {
  double time = 0;
  std::int64_t step = 0;

  void Resize(int n, int n_fluid_particles);
};

}  // namespace droplab
