#include "transport_velocity.h"

namespace droplab {

void TransportAcceleration(const PairList& pairs, double p_t, const Kinematics& kin,
                           std::vector<Vec2>& a) {
  a.resize(kin.n_fluid);
  ForEachParticle(pairs, 0, kin.n_fluid, [&](int i) {
    const double v_i2 = kin.volume[i] * kin.volume[i];
    Vec2 sum = Vec2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      sum += (v_i2 + kin.volume[j] * kin.volume[j]) * pairs.f[k] * pairs.xij(kin, i, k);
    }
    a[i] = (-p_t / kin.mass[i]) * sum;
  });
}

}  // namespace droplab
