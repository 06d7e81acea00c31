#pragma once
// A read-only copy of what a renderer or a file writer needs of the state: taking one costs a
// copy of a few arrays, so the solver stops only for that long. Nothing here refers back to
// the solver.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "vec.h"

namespace droplab {

struct Snapshot {
  double time = 0;
  std::int64_t step = 0;
  int n_fluid = 0;
  double dx = 0, h = 0;
  Vec2 domain_min = Vec2::Zero(), domain_max = Vec2::Zero();
  std::vector<std::string> phase_names;
  int main_phase = 0;                // the phase with colour 1 (Params::main_phase)
  std::vector<double> rest_density;  // by phase
  std::vector<Vec2> pos, vel, normal, accel_surface;
  std::vector<double> pressure, rho, cbar, curvature;
  std::vector<int> phase;          // -1 for wall particles
  std::vector<std::uint8_t> wall;  // 1 for wall particles
  std::vector<std::uint8_t>
      reliable;  // walls: 0 unless their normals are computed (curvature_from_walls, stress force)

  int size() const { return static_cast<int>(pos.size()); }
  // The fluid particles of phase `ph` (the main phase's give the drop's area).
  int ParticlesOfPhase(int ph) const {
    return static_cast<int>(std::count(phase.begin(), phase.begin() + n_fluid, ph));
  }
};

class Solver;
Snapshot TakeSnapshot(const Solver& solver);

}  // namespace droplab
