#include "surface_tension.h"

#include "cspm.h"

namespace droplab {

void SmoothColour(const CubicSpline2D& kernel, const PairList& pairs, State& s) {
  const int n = s.size();
  const double w0 = kernel.W(0.0);
  ForEachParticle(pairs, 0, n, [&](int i) {
    double c = s.volume[i] * s.colour[i] * w0;
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      c += s.volume[j] * s.colour[j] * pairs.w[k];
    }
    s.cbar[i] = c;
  });
}

void ColourNormals(const Params& p, const PairList& pairs, State& s) {
  // Wall particles' normals are read by a curvature that sums them and by the stress force.
  const bool walls = p.curvature_from_walls || p.surface_force == SurfaceForceKind::kStress;
  const int n = walls ? s.size() : s.n_fluid;
  const double threshold = 0.01 / p.h();
  ForEachParticle(pairs, 0, n, [&](int i) {
    Mat2 M = Mat2::Zero();
    Vec2 b = Vec2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      const double v = s.volume[j];
      const Vec2 x = pairs.xij(s, i, k);
      const Vec2 g = pairs.f[k] * x;
      M.noalias() -= v * x * g.transpose();
      b += v * (s.cbar[j] - s.cbar[i]) * g;
    }
    const Vec2 g = CspmGradient(M, b);
    const double mag = g.norm();
    s.normal[i] = g;
    s.reliable[i] = mag > threshold;
    s.unit_normal[i] = s.reliable[i] ? Vec2(g / mag) : Vec2::Zero();
  });
}

void Curvature(const PairList& pairs, bool from_walls, State& s) {
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n_fluid; ++i) {
    if (!s.reliable[i]) {
      s.curvature[i] = 0;
      continue;
    }
    Mat2 M = Mat2::Zero(), B = Mat2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      if (!s.reliable[j] || (!from_walls && s.is_wall(j))) continue;
      const double v = s.volume[j];
      const Vec2 x = pairs.xij(s, i, k);
      const Vec2 g = pairs.f[k] * x;
      M.noalias() -= v * x * g.transpose();
      B.noalias() += v * (s.unit_normal[j] - s.unit_normal[i]) * g.transpose();
    }
    s.curvature[i] = -CspmJacobian(M, B).trace();
  }
}

void SurfaceStressForce(const Params& p, const PairList& pairs, State& s,
                        std::vector<Mat2>& stress) {
  const int n = s.size();
  stress.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const Vec2 g = s.normal[i];
    const double m = g.norm();
    stress[i] = m > 0 ? Mat2(p.sigma * (0.5 * m * Mat2::Identity() - g * g.transpose() / m))
                      : Mat2(Mat2::Zero());
  }
  ForEachParticle(pairs, 0, s.n_fluid, [&](int i) {
    Vec2 f = Vec2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      const Vec2 g = pairs.f[k] * pairs.xij(s, i, k);
      f += s.volume[j] * ((stress[i] + stress[j]) * g);
    }
    s.accel_surface[i] = f / s.rho[i];
  });
}

void SurfaceForce(const Params& p, State& s) {
  const double scale = p.sigma / p.MeanRestDensity();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n_fluid; ++i)
    s.accel_surface[i] = s.reliable[i] ? Vec2(scale * s.curvature[i] * s.normal[i]) : Vec2::Zero();
}

}  // namespace droplab
