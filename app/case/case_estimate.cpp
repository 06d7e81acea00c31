#include "app/case/case_estimate.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "engine/state.h"

namespace droplab {
namespace {

// Every particle's arrays in State; wall particles have five more.
constexpr double kStateBytes =
    6 * sizeof(Vec2) + 8 * sizeof(double) + sizeof(int) + sizeof(std::uint8_t);
constexpr double kWallBytes = 2 * sizeof(Vec2) + 2 * sizeof(double) + sizeof(int);
// One slot of the per-step pair list (j, W, dW/dr / r), which has a slot for every candidate,
// and the candidate index itself.
constexpr double kPairBytes = sizeof(int) + 2 * sizeof(double);
constexpr double kCandidateBytes = sizeof(int);
// Per particle and phase, what it brings to the momentum sum (MomentumSide).
constexpr double kMomentumSideBytes = 4 * sizeof(double);
// Per wall particle, its two reading points, their offsets and the fluid candidates near them
// (WallReadings; at most all the candidates of a particle each).
constexpr double kReadingBytes = 2 * (sizeof(Vec2) + sizeof(int));
// Per particle in the neighbour search: pair offsets and counts, the candidates' offsets, the
// positions at the last rebuild, the cell of each particle and the cell lists.
constexpr double kSearchBytes = 4 * sizeof(int) + sizeof(Vec2) + sizeof(int);

}  // namespace

CaseEstimate EstimateCase(const Case& c) {
  const Params& p = c.params;
  const RunSettings& run = c.run;
  CaseEstimate e;
  const double nx = std::round((p.domain_max.x() - p.domain_min.x()) / p.dx);
  const double ny = std::round((p.domain_max.y() - p.domain_min.y()) / p.dx);
  const auto layers = [&](Side s) { return p.walls[s].present ? double(p.walls[s].layers) : 0.0; };
  e.fluid_sites = nx * ny;
  e.wall = (nx + layers(kLeft) + layers(kRight)) * (ny + layers(kBottom) + layers(kTop)) - nx * ny;
  const double outputs = std::floor(run.t_end / run.output_interval + 1e-9);
  const bool end_on_an_output =
      std::abs(run.t_end - outputs * run.output_interval) < 1e-9 * run.output_interval;
  e.rows = 1 + outputs + (end_on_an_output ? 0 : 1);
  // Neighbours within 2h plus the half-h skin (the candidates), on the initial lattice.
  const double candidates = std::numbers::pi * std::pow(2.5 * p.h_over_dx, 2);
  const double per_particle = kStateBytes + candidates * (kPairBytes + kCandidateBytes) +
                              kSearchBytes + p.phases.size() * kMomentumSideBytes;
  const double per_wall = kWallBytes + kReadingBytes + 2 * candidates * kCandidateBytes;
  e.bytes = (e.fluid_sites + e.wall) * per_particle + e.wall * per_wall;
  return e;
}

double DefaultMemoryLimit() {
  return 0.5 * static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
         static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace droplab
