#include "momentum.h"

#include <cmath>

namespace droplab {
namespace {
constexpr double kArtificialStressEps = 0.2;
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

void Continuity(const PairList& pairs, State& s) {
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n_fluid; ++i) {
    const Vec2 v_i = s.vel[i];
    double drho = 0;
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      const Vec2 v_ij = s.is_wall(j) ? v_i : Vec2(v_i - s.vel[j]);
      drho += v_ij.dot(pairs.grad[k]);
    }
    s.drho[i] = s.mass[i] * drho;
  }
}

void EquationOfState(const Params& p, State& s) {
  const double B = p.TaitB();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n_fluid; ++i) {
    const double rho0 = p.phases[s.phase[i]].rest_density;
    s.pressure[i] = B * (Pow7(s.rho[i] / rho0) - 1.0) + p.background_pressure;
    s.volume[i] = s.mass[i] / s.rho[i];
  }
}

void Momentum(const Params& p, const CubicSpline2D& kernel, const PairList& pairs,
              double damping, State& s) {
  const double inv_w_dx = 1.0 / kernel.W(p.dx);
  const double eta2 = kEta2OverH2 * p.h() * p.h();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n_fluid; ++i) {
    const Phase& ph = p.phases[s.phase[i]];
    const double rho_i = s.rho[i], P_i = s.pressure[i], mu_i = ph.viscosity;
    const double R_i = kArtificialStressEps * std::abs(P_i) / (rho_i * rho_i);
    const Vec2 v_i = s.vel[i];
    Vec2 a = Vec2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      const Vec2& g = pairs.grad[k];
      double rho_j, m_j, mu_j;
      if (s.is_wall(j)) {
        rho_j = ph.rest_density * s.rho[j];
        m_j = rho_j * s.volume[j];
        mu_j = mu_i;
      } else {
        rho_j = s.rho[j];
        m_j = s.mass[j];
        mu_j = p.phases[s.phase[j]].viscosity;
      }
      const double P_j = s.pressure[j];
      const double R_j = kArtificialStressEps * std::abs(P_j) / (rho_j * rho_j);
      const double inv_rr = 1.0 / (rho_i * rho_j);
      const double f4 = Pow4(pairs.w[k] * inv_w_dx);
      a -= m_j * ((P_i + P_j) * inv_rr + f4 * (R_i + R_j)) * g;
      const Vec2& x = pairs.xij[k];
      a += (m_j * (mu_i + mu_j) * inv_rr * x.dot(g) / (x.squaredNorm() + eta2)) * (v_i - s.vel[j]);
    }
    s.accel[i] = a + s.accel_surface[i] + p.gravity - damping * v_i;
  }
}

}  // namespace droplab
