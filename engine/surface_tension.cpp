#include "surface_tension.h"

#include "cspm.h"

namespace droplab {

void SmoothColour(const CubicSpline2D& kernel, const PairList& pairs, State& s) {
  const int n = s.size();
  const double w0 = kernel.W(0.0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    double c = s.volume[i] * s.colour[i] * w0;
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      c += s.volume[j] * s.colour[j] * pairs.w[k];
    }
    s.cbar[i] = c;
  }
}

void ColourNormals(const Params& p, const PairList& pairs, State& s) {
  // Wall particles' normals are read only by a curvature that sums them.
  const int n = p.curvature_from_walls ? s.size() : s.n_fluid;
  const double threshold = 0.01 / p.h();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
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
  }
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

void SurfaceForce(const Params& p, State& s) {
  const double scale = p.sigma / p.MeanRestDensity();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n_fluid; ++i)
    s.accel_surface[i] =
        s.reliable[i] ? Vec2(scale * s.curvature[i] * s.normal[i]) : Vec2::Zero();
}

}  // namespace droplab
