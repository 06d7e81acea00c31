#include "wall_adhesion.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "colour_fit.h"

namespace droplab {

void AssignWallColour(const Params& p, const CubicSpline2D& kernel, const CellGrid& grid,
                      State& s) {
  const int nw = s.n_wall();
  const bool along_angle = p.wall_colour == WallColourRule::kAlongContactAngle;
  const auto colour_at = [&](const Vec2& x) {
    const int f = grid.NearestFluid(s, x);
    return f >= 0 ? s.colour[f] : -1.0;  // -1: no fluid there
  };
  // The main-phase fraction of a wall particle's cell, from the interface read off the first
  // fluid layer: the fitted cbar at x gives the signed distance to its 0.5 level,
  // (cbar - 0.5) / |grad cbar|, and a cell one spacing wide on that line is that much plus one
  // half main phase. So the wall's colour follows the contact line continuously, not in whole
  // particles (cut at 0.5 instead, with the wall particles summed into the curvature, the 120
  // degree drop spreads to +5.9 % rather than +5.2 %, and the 30 degree tank stops at -0.9 %
  // rather than +0.4 %). Far from the interface, and where a stray particle lifts cbar a little,
  // the fraction is 0 or 1, so a lone main-phase particle on the wall is not widened into it.
  const std::vector<std::uint8_t> nonzero_cells =
      grid.MarkCells([&](int j) { return !s.is_wall(j) && s.cbar[j] != 0; });
  const auto main_fraction_at = [&](const Vec2& x) {
    const std::optional<ColourFit> fit = FitColour(s, grid, kernel, p.h(), x, &nonzero_cells);
    if (!fit) return -1.0;
    const double change_per_spacing = fit->gradient.norm() * p.dx;
    if (!fit->linear || change_per_spacing < 1e-3) return fit->value >= 0.5 ? 1.0 : 0.0;
    return std::clamp(0.5 + (fit->value - 0.5) / change_per_spacing, 0.0, 1.0);
  };
  // Dynamic: the walls near the drop need fits, the others not, and the walls come side by side.
#pragma omp parallel for schedule(dynamic, 32)
  for (int k = 0; k < nw; ++k) {
    const Vec2& probe = s.wall_probe[k];
    // The colour straight in front, looked up only where it is used: most wall particles under
    // the default rule read the shifted probes instead.
    const auto straight = [&] { return colour_at(probe); };
    double c;
    if (along_angle && s.wall_side[k] >= 0 && s.wall_cos[k] != 0) {
      // The interface, continued straight at theta, crosses the wall particle's row
      // |x - probe| cot(theta) along the wall from where it crosses the probe's row.
      const double shift = (s.pos[s.n_fluid + k] - probe).norm() * std::abs(s.wall_cos[k]) /
                           s.wall_sin[k];
      const Vec2 t(-s.wall_normal[k].y(), s.wall_normal[k].x());
      const double a = main_fraction_at(probe + shift * t);
      const double b = main_fraction_at(probe - shift * t);
      const double known_a = a >= 0 ? a : straight(), known_b = b >= 0 ? b : straight();
      c = s.wall_cos[k] > 0 ? std::max(known_a, known_b) : std::min(known_a, known_b);
    } else {
      c = straight();
    }
    s.colour[s.n_fluid + k] = c >= 0 ? c : 0.0;
  }
}

Vec2 TurnToContactAngle(const Vec2& n, const Vec2& nw, double cos_t, double sin_t) {
  const double mag = n.norm();
  const Vec2 tangential = n - n.dot(nw) * nw;
  const double t = tangential.norm();
  if (mag == 0 || t <= 1e-12 * mag) return n;
  return mag * (cos_t * nw + sin_t * (tangential / t));
}

void ApplyContactAngle(const PairList& pairs, double turned_depth, double dx, bool turn_walls,
                       State& s, std::vector<int>& contact, std::vector<double>& contact_r2) {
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
      const double r2 = pairs.xij[k].squaredNorm();
      if (contact[i] < 0 || r2 < contact_r2[i]) {
        contact[i] = j;
        contact_r2[i] = r2;
      }
    }
  }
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
  // The nearest wall particle lies half a spacing behind the wall surface.
  const double reach = turned_depth + 0.5 * dx;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nf; ++i) {
    if (contact[i] < 0 || contact_r2[i] >= reach * reach) continue;
    const int w = contact[i] - nf;
    s.normal[i] = TurnToContactAngle(s.normal[i], s.wall_normal[w], s.wall_cos[w], s.wall_sin[w]);
    s.unit_normal[i] = s.normal[i].normalized();
  }
}

}  // namespace droplab
