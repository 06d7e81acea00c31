#include "wall_adhesion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "colour_fit.h"

namespace droplab {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The two points wall particle k reads under the contact-angle rule: the interface, continued
// straight at theta, crosses the particle's row |x - probe| cot(theta) along the wall from where
// it crosses the probe's row. NaN where the particle reads straight ahead instead.
std::pair<Vec2, Vec2> ReadingPoints(const Params& p, const State& s, int k) {
  const bool along_angle = p.wall_colour == WallColourRule::kAlongContactAngle;
  if (!along_angle || s.wall_side[k] < 0 || s.wall_cos[k] == 0)
    return {Vec2(kNaN, kNaN), Vec2(kNaN, kNaN)};
  const Vec2& probe = s.wall_probe[k];
  const double shift =
      (s.pos[s.n_fluid + k] - probe).norm() * std::abs(s.wall_cos[k]) / s.wall_sin[k];
  const Vec2 t(-s.wall_normal[k].y(), s.wall_normal[k].x());
  return {probe + shift * t, probe - shift * t};
}

// How far the reading points of wall particle k can move along the wall as its angle moves in
// its wall's hysteresis window (contact_hysteresis.h); 0 without one.
double WindowShift(const Params& p, const State& s, int k) {
  if (p.wall_colour != WallColourRule::kAlongContactAngle || s.wall_side[k] < 0) return 0;
  const WallSpec& w = p.walls[s.wall_side[k]];
  if (!w.HasWindow()) return 0;
  const auto cot = [](double deg) {
    return std::abs(1.0 / std::tan(deg * std::numbers::pi / 180));
  };
  const double D = (s.pos[s.n_fluid + k] - s.wall_probe[k]).norm();
  return D * std::max(cot(w.receding()), cot(w.advancing()));
}

void BuildReadings(const Params& p, const State& s, const NeighbourList& neighbours,
                   WallReadings& r) {
  const int nw = s.n_wall();
  r.points.resize(2 * nw);
  for (int k = 0; k < nw; ++k)
    std::tie(r.points[2 * k], r.points[2 * k + 1]) = ReadingPoints(p, s, k);
  const CellGrid& grid = neighbours.grid();
  const double reach = grid.support() + neighbours.skin();
  const int n_points = static_cast<int>(r.points.size());
  std::vector<std::vector<int>> near(n_points);
#pragma omp parallel for schedule(dynamic, 32)
  for (int q = 0; q < n_points; ++q) {
    // Under a window the points move with the angle every step: the list around the probe then
    // holds every fluid particle either point can reach.
    const double shift = WindowShift(p, s, q / 2);
    if (shift == 0 && std::isnan(r.points[q].x())) continue;
    const Vec2 centre = shift > 0 ? s.wall_probe[q / 2] : r.points[q];
    grid.ForEachWithin(s.pos, centre, reach + shift, [&](int j, const Vec2&, double) {
      if (!s.is_wall(j)) near[q].push_back(j);
    });
    std::sort(near[q].begin(), near[q].end());
  }
  r.offset.assign(n_points + 1, 0);
  for (int q = 0; q < n_points; ++q)
    r.offset[q + 1] = r.offset[q] + static_cast<int>(near[q].size());
  r.fluid.resize(r.offset[n_points]);
  for (int q = 0; q < n_points; ++q)
    std::copy(near[q].begin(), near[q].end(), r.fluid.begin() + r.offset[q]);
  r.built_at_rebuild = neighbours.rebuilds();
}

}  // namespace

void AssignWallColour(const Params& p, const Kernel2D& kernel, const NeighbourList& neighbours,
                      const State& s, std::vector<double>& colour, WallReadings& readings) {
  const CellGrid& grid = neighbours.grid();
  const int nw = s.n_wall();
  if (readings.built_at_rebuild != neighbours.rebuilds()) BuildReadings(p, s, neighbours, readings);
  // Under a hysteresis window the angles, and with them the points, change every step.
  if (p.AnyWindow())
    for (int k = 0; k < nw; ++k)
      std::tie(readings.points[2 * k], readings.points[2 * k + 1]) = ReadingPoints(p, s, k);
  const auto colour_at = [&](const Vec2& x) {
    const int f = grid.NearestFluid(s, x);
    return f >= 0 ? s.colour[f] : -1.0;  // -1: no fluid there
  };
  // The main-phase fraction of a wall particle's cell, from the interface read off the first
  // fluid layer: the fitted cbar at x gives the signed distance to its 0.5 level,
  // (cbar - 0.5) / |grad cbar|, and a cell one spacing wide on that line is that much plus one
  // half main phase. So the wall's colour follows the contact line continuously, not in whole
  // particles, which a cut at 0.5 would move it by (README, Where the method differs: Wall
  // colour). Far from the interface, and where a stray particle lifts cbar a little, the
  // fraction is 0 or 1, so a lone main-phase particle on the wall is not widened into it.
  const std::vector<std::uint8_t> nonzero_cells =
      grid.MarkCells([&](int j) { return !s.is_wall(j) && s.cbar[j] != 0; });
  const auto main_fraction_at = [&](int q) {
    const std::optional<ColourFit> fit = FitColourAmong(
        s, grid, kernel, p.h(), readings.points[q], readings.fluid.data() + readings.offset[q],
        readings.offset[q + 1] - readings.offset[q], &nonzero_cells);
    if (!fit) return -1.0;
    const double change_per_spacing = fit->gradient.norm() * p.dx;
    if (!fit->linear || change_per_spacing < 1e-3) return fit->value >= 0.5 ? 1.0 : 0.0;
    return std::clamp(0.5 + (fit->value - 0.5) / change_per_spacing, 0.0, 1.0);
  };
  // Dynamic: the walls near the drop need fits, the others not, and the walls come side by side.
#pragma omp parallel for schedule(dynamic, 32)
  for (int k = 0; k < nw; ++k) {
    // The colour straight in front, looked up only where it is used: most wall particles under
    // the default rule read the shifted points instead.
    const auto straight = [&] { return colour_at(s.wall_probe[k]); };
    double c;
    if (!std::isnan(readings.points[2 * k].x())) {
      const double a = main_fraction_at(2 * k);
      const double known_a = a >= 0 ? a : straight();
      // The more main of the two readings under theta < 90, the less main over it: a first
      // reading of 1 (of 0) is the answer whatever the second, which then is not fitted (the
      // tank's walls read pure water below its level). Readings lie in [0, 1], and -1 (no
      // fluid) becomes 0 below.
      if (known_a == (s.wall_cos[k] > 0 ? 1.0 : 0.0)) {
        c = known_a;
      } else {
        const double b = main_fraction_at(2 * k + 1);
        const double known_b = b >= 0 ? b : straight();
        c = s.wall_cos[k] > 0 ? std::max(known_a, known_b) : std::min(known_a, known_b);
      }
    } else {
      c = straight();
    }
    colour[s.n_fluid + k] = c >= 0 ? c : 0.0;
  }
}

Vec2 TurnToContactAngle(const Vec2& n, const Vec2& nw, double cos_t, double sin_t) {
  const double mag = n.norm();
  const Vec2 tangential = n - n.dot(nw) * nw;
  const double t = tangential.norm();
  if (mag == 0 || t <= 1e-12 * mag) return n;
  return mag * (cos_t * nw + sin_t * (tangential / t));
}

void FindContactParticles(const PairList& pairs, double turned_depth, double dx, const State& s,
                          std::vector<int>& contact, std::vector<int>& turned,
                          std::vector<double>& contact_r2) {
  const int nf = s.n_fluid;
  contact.assign(nf, -1);
  contact_r2.assign(nf, 0.0);
  // Each contact-line fluid particle remembers its nearest wall particle (first in list order on
  // a tie, so the choice does not depend on threads).
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nf; ++i) {
    if (!s.reliable[i]) continue;
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      if (!s.is_wall(j)) continue;
      const double r2 = pairs.xij(s, i, k).squaredNorm();
      if (contact[i] < 0 || r2 < contact_r2[i]) {
        contact[i] = j;
        contact_r2[i] = r2;
      }
    }
  }
  // The nearest wall particle lies half a spacing behind the wall surface.
  const double reach = turned_depth + 0.5 * dx;
  turned.assign(nf, -1);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nf; ++i)
    if (contact[i] >= 0 && contact_r2[i] < reach * reach) turned[i] = contact[i];
}

void ApplyContactAngle(const PairList& pairs, bool turn_walls, const std::vector<int>& contact,
                       const std::vector<int>& turned, State& s) {
  const int nf = s.n_fluid;
  // Every particle is turned from its own computed normal, so the order of the two loops below
  // does not matter; walls first reads the contact flags before fluid normals change.
  const int n = turn_walls ? s.size() : nf;
#pragma omp parallel for schedule(static)
  for (int i = nf; i < n; ++i) {
    if (!s.reliable[i]) continue;
    bool near_contact = false;
    for (int k = pairs.begin(i); k < pairs.end(i) && !near_contact; ++k) {
      const int j = pairs.j[k];
      near_contact = !s.is_wall(j) && contact[j] >= 0;
    }
    if (!near_contact) continue;
    const int w = i - nf;
    s.normal[i] = TurnToContactAngle(s.normal[i], s.wall_normal[w], s.wall_cos[w], s.wall_sin[w]);
    s.unit_normal[i] = s.normal[i].normalized();
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nf; ++i) {
    if (turned[i] < 0) continue;
    const int w = turned[i] - nf;
    s.normal[i] = TurnToContactAngle(s.normal[i], s.wall_normal[w], s.wall_cos[w], s.wall_sin[w]);
    s.unit_normal[i] = s.normal[i].normalized();
  }
}

}  // namespace droplab
