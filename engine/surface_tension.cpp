#include "surface_tension.h"

#include "cspm.h"

namespace droplab {

void SmoothColour(const Kernel2D& kernel, const PairList& pairs, const Kinematics& kin,
                  InterfaceFields& itf) {
  const int n = kin.size();
  const double w0 = kernel.W(0.0);
  ForEachParticle(pairs, 0, n, [&](int i) {
    double c = kin.volume[i] * itf.colour[i] * w0;
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      c += kin.volume[j] * itf.colour[j] * pairs.w[k];
    }
    itf.cbar[i] = c;
  });
}

void ColourNormals(const Params& p, const PairList& pairs, const Kinematics& kin,
                   InterfaceFields& itf) {
  // Wall particles' normals are read by a curvature that sums them and by the stress force.
  const bool walls = p.curvature_from_walls || p.surface_force == SurfaceForceKind::kStress;
  const int n = walls ? kin.size() : kin.n_fluid;
  const double threshold = 0.01 / p.h();
  ForEachParticle(pairs, 0, n, [&](int i) {
    // Where every neighbour has this particle's cbar (most of the fluid, away from the
    // interface), b is exactly zero and so is the gradient: M is not needed.
    const double c_i = itf.cbar[i];
    int k = pairs.begin(i);
    while (k < pairs.end(i) && itf.cbar[pairs.j[k]] == c_i) ++k;
    if (k == pairs.end(i)) {
      itf.normal[i] = Vec2::Zero();
      itf.reliable[i] = false;
      itf.unit_normal[i] = Vec2::Zero();
      return;
    }
    Mat2 M = Mat2::Zero();
    Vec2 b = Vec2::Zero();
    for (k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      const double v = kin.volume[j];
      const Vec2 x = pairs.xij(kin, i, k);
      const Vec2 g = pairs.f[k] * x;
      M.noalias() -= v * x * g.transpose();
      b += v * (itf.cbar[j] - c_i) * g;
    }
    const Vec2 g = CspmGradient(M, b);
    const double mag = g.norm();
    itf.normal[i] = g;
    itf.reliable[i] = mag > threshold;
    itf.unit_normal[i] = itf.reliable[i] ? Vec2(g / mag) : Vec2::Zero();
  });
}

void Curvature(const PairList& pairs, bool from_walls, const Kinematics& kin,
               InterfaceFields& itf) {
#pragma omp parallel for schedule(static)
  for (int i = 0; i < kin.n_fluid; ++i) {
    if (!itf.reliable[i]) {
      itf.curvature[i] = 0;
      continue;
    }
    Mat2 M = Mat2::Zero(), B = Mat2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      if (!itf.reliable[j] || (!from_walls && kin.is_wall(j))) continue;
      const double v = kin.volume[j];
      const Vec2 x = pairs.xij(kin, i, k);
      const Vec2 g = pairs.f[k] * x;
      M.noalias() -= v * x * g.transpose();
      B.noalias() += v * (itf.unit_normal[j] - itf.unit_normal[i]) * g.transpose();
    }
    itf.curvature[i] = -CspmJacobian(M, B).trace();
  }
}

void SurfaceStressForce(const Params& p, const PairList& pairs, const Kinematics& kin,
                        const InterfaceFields& itf, Forces& out, std::vector<Mat2>& stress) {
  const int n = kin.size();
  stress.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const Vec2 g = itf.normal[i];
    const double m = g.norm();
    stress[i] = m > 0 ? Mat2(p.sigma * (0.5 * m * Mat2::Identity() - g * g.transpose() / m))
                      : Mat2(Mat2::Zero());
  }
  ForEachParticle(pairs, 0, kin.n_fluid, [&](int i) {
    Vec2 f = Vec2::Zero();
    for (int k = pairs.begin(i); k < pairs.end(i); ++k) {
      const int j = pairs.j[k];
      const Vec2 g = pairs.f[k] * pairs.xij(kin, i, k);
      f += kin.volume[j] * ((stress[i] + stress[j]) * g);
    }
    out.accel_surface[i] = f / kin.rho[i];
  });
}

void SurfaceForce(const Params& p, const Kinematics& kin, const InterfaceFields& itf, Forces& out) {
  const double scale = p.sigma / p.MeanRestDensity();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < kin.n_fluid; ++i)
    out.accel_surface[i] =
        itf.reliable[i] ? Vec2(scale * itf.curvature[i] * itf.normal[i]) : Vec2::Zero();
}

}  // namespace droplab
