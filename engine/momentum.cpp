#include "momentum.h"

#include <cmath>

namespace droplab {
namespace {
constexpr double kEta2OverH2 = 0.01;

inline double Pow4(double x) {
  const double x2 = x * x;
  return x2 * x2;
}
inline double Pow7(double x) {
  const double x2 = x * x;
  return x2 * x2 * x2 * x;
}
}  // namespace

void Continuity(const PairList& pairs, const std::vector<Vec2>& vel, Kinematics& kin) {
  ForEachParticle(pairs, 0, kin.n_fluid, [&](int i) {
    const Vec2 v_i = vel[i];
    double drho = 0;
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      const Vec2 v_ij = kin.is_wall(j) ? v_i : Vec2(v_i - vel[j]);
      const Vec2 g = pairs.f[k] * pairs.xij(kin, i, k);
      drho += v_ij.dot(g);
    }
    kin.drho[i] = kin.mass[i] * drho;
  });
}

void EquationOfState(const Params& p, Kinematics& kin) {
  const double B = p.TaitB();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < kin.n_fluid; ++i) {
    const double rho0 = p.phases[kin.phase[i]].rest_density;
    kin.pressure[i] = B * (Pow7(kin.rho[i] / rho0) - 1.0) + p.background_pressure;
    kin.volume[i] = kin.mass[i] / kin.rho[i];
  }
}

double ArtificialStressGradientShare(const Kernel2D& kernel, double dx) {
  const double inv_w_dx = 1.0 / kernel.W(dx);
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  double all = 0, weighted = 0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b) {
      const double r = dx * std::hypot(a, b);
      if (r == 0 || r >= kernel.support()) continue;
      double w, f;
      kernel.WAndGradFactor(r, w, f);
      const double x_dot_grad = f * r * r;
      all += x_dot_grad;
      weighted += Pow4(w * inv_w_dx) * x_dot_grad;
    }
  return weighted / all;
}

void Momentum(const Params& p, const Kernel2D& kernel, const PairList& pairs, double damping,
              double beta, double time, const Kinematics& kin, Forces& out,
              std::vector<MomentumSide>& sides) {
  const double inv_w_dx = 1.0 / kernel.W(p.dx);
  const double eta2 = kEta2OverH2 * p.h() * p.h();
  const int n = kin.size();
  const int n_phases = static_cast<int>(p.phases.size());
  sides.resize(static_cast<size_t>(n_phases) * n);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < n; ++j) {
    for (int q = 0; q < n_phases; ++q) {
      MomentumSide& side = sides[static_cast<size_t>(q) * n + j];
      if (kin.is_wall(j)) {
        side.rho = p.phases[q].rest_density * kin.rho[j];
        side.mass = side.rho * kin.volume[j];
        side.viscosity = p.phases[q].viscosity;
      } else {
        side.rho = kin.rho[j];
        side.mass = kin.mass[j];
        side.viscosity = p.phases[kin.phase[j]].viscosity;
      }
      side.stress = p.artificial_stress * std::abs(kin.pressure[j] - p.background_pressure) /
                    (side.rho * side.rho);
    }
  }
  std::vector<Vec2> body(p.phases.size());
  for (size_t k = 0; k < body.size(); ++k) body[k] = p.BodyAcceleration(static_cast<int>(k), time);
  ForEachParticle(pairs, 0, kin.n_fluid, [&](int i) {
    const MomentumSide* side = sides.data() + static_cast<size_t>(kin.phase[i]) * n;
    const double rho_i = kin.rho[i], P_i = kin.pressure[i], mu_i = side[i].viscosity;
    const double R_i = side[i].stress;
    const Vec2 v_i = kin.vel[i];
    Vec2 a = Vec2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      const MomentumSide& sj = side[j];
      const Vec2 x = pairs.xij(kin, i, k);
      const Vec2 g = pairs.f[k] * x;
      const double P_j = kin.pressure[j];
      const double inv_rr = 1.0 / (rho_i * sj.rho);
      const double f4 = Pow4(pairs.w[k] * inv_w_dx) - beta;
      a -= sj.mass * ((P_i + P_j) * inv_rr + f4 * (R_i + sj.stress)) * g;
      a += (sj.mass * (mu_i + sj.viscosity) * inv_rr * x.dot(g) / (x.squaredNorm() + eta2)) *
           (v_i - kin.vel[j]);
    }
    out.accel[i] = a + out.accel_surface[i] + body[kin.phase[i]] - damping * v_i;
  });
}

}  // namespace droplab
