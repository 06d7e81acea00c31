#include "transport_velocity.h"

namespace droplab {

void TransportAcceleration(const PairList& pairs, double p_t, const State& s,
                           std::vector<Vec2>& a) {
  a.resize(s.n_fluid);
  ForEachParticle(pairs, 0, s.n_fluid, [&](int i) {
    const double v_i2 = s.volume[i] * s.volume[i];
    Vec2 sum = Vec2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      sum += (v_i2 + s.volume[j] * s.volume[j]) * pairs.f[k] * pairs.xij(s, i, k);
    }
    a[i] = (-p_t / s.mass[i]) * sum;
  });
}

}  // namespace droplab
