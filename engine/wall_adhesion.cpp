#include "wall_adhesion.h"

namespace droplab {

void AssignWallColour(const CellGrid& grid, State& s) {
  const int nw = s.n_wall();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nw; ++k) {
    const int f = grid.NearestFluid(s, s.wall_probe[k]);
    s.colour[s.n_fluid + k] = f >= 0 ? s.colour[f] : 0.0;
  }
}

Vec2 TurnToContactAngle(const Vec2& n, const Vec2& nw, double cos_t, double sin_t) {
  const double mag = n.norm();
  const Vec2 tangential = n - n.dot(nw) * nw;
  const double t = tangential.norm();
  if (mag == 0 || t <= 1e-12 * mag) return n;
  return mag * (cos_t * nw + sin_t * (tangential / t));
}

void ApplyContactAngle(const PairList& pairs, State& s, std::vector<int>& contact) {
  const int nf = s.n_fluid;
  contact.assign(nf, -1);
  // Each contact-line fluid particle remembers its nearest wall particle (first in list order on
  // a tie, so the choice does not depend on threads).
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nf; ++i) {
    if (!s.reliable[i]) continue;
    double best = 0;
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      if (!s.is_wall(j)) continue;
      const double r2 = pairs.xij[k].squaredNorm();
      if (contact[i] < 0 || r2 < best) {
        contact[i] = j;
        best = r2;
      }
    }
  }
  // Every particle is turned from its own computed normal, so the order of the two loops below
  // does not matter; walls first reads the contact flags before fluid normals change.
  const int n = s.size();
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
    if (contact[i] < 0) continue;
    const int w = contact[i] - nf;
    s.normal[i] = TurnToContactAngle(s.normal[i], s.wall_normal[w], s.wall_cos[w], s.wall_sin[w]);
    s.unit_normal[i] = s.normal[i].normalized();
  }
}

}  // namespace droplab
