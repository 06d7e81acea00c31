#include "wall_boundary.h"

#include <algorithm>
#include <cmath>

namespace droplab {

void ExtrapolateWalls(const Params& p, const PairList& pairs, State& s) {
  const double B = p.TaitB();
  const int n = s.size();
#pragma omp parallel for schedule(static)
  for (int i = s.n_fluid; i < n; ++i) {
    double sum_w = 0, sum_pw = 0;
    Vec2 sum_rx = Vec2::Zero(), sum_v = Vec2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      if (s.is_wall(j)) continue;
      const double w = pairs.w[k];
      sum_w += w;
      sum_pw += s.pressure[j] * w;
      sum_rx += s.rho[j] * w * pairs.xij(s, i, k);
      sum_v += s.vel[j] * w;
    }
    if (sum_w > 0) {
      s.pressure[i] = (sum_pw + p.gravity.dot(sum_rx)) / sum_w;
      s.vel[i] = -sum_v / sum_w;
    } else {
      s.pressure[i] = 0;
      s.vel[i] = Vec2::Zero();
    }
    s.rho[i] = std::pow(std::max(1.0 + s.pressure[i] / B, 1e-3), 1.0 / 7.0);
  }
}

}  // namespace droplab
