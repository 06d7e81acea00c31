#include "wall_boundary.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace droplab {

void ExtrapolateWalls(const Params& p, const PairList& pairs, double time, Kinematics& s) {
  const double B = p.TaitB();
  const int n = s.size();
  // The hydrostatic step from fluid particle j to the wall is rho_j g_j . (x_w - x_j), g_j its
  // body force (momentum.h): g (1 - rho_ref / rho_0) in the buoyancy form, g in the full one.
  std::vector<double> body_share(p.phases.size());
  const double rho_ref = p.HydrostaticReferenceDensity();
  const Vec2 g = p.GravityAt(time);
  for (size_t k = 0; k < body_share.size(); ++k)
    body_share[k] = 1.0 - rho_ref / p.phases[k].rest_density;
  ForEachParticle(pairs, s.n_fluid, n, [&](int i) {
    double sum_w = 0, sum_pw = 0;
    Vec2 sum_rx = Vec2::Zero(), sum_v = Vec2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      if (s.is_wall(j)) continue;
      const double w = pairs.w[k];
      sum_w += w;
      sum_pw += s.pressure[j] * w;
      sum_rx += s.rho[j] * body_share[s.phase[j]] * w * pairs.xij(s, i, k);
      sum_v += s.vel[j] * w;
    }
    if (sum_w > 0) {
      s.pressure[i] = (sum_pw + g.dot(sum_rx)) / sum_w;
      s.vel[i] = -sum_v / sum_w;
    } else {
      s.pressure[i] = 0;
      s.vel[i] = Vec2::Zero();
    }
    s.rho[i] = std::pow(std::max(1.0 + s.pressure[i] / B, 1e-3), 1.0 / 7.0);
  });
}

}  // namespace droplab
