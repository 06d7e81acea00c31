#include "field_sampler.h"

#include <algorithm>
#include <cmath>

#include "engine/kernel.h"

namespace droplab {

FieldSampler::FieldSampler(const Snapshot& s) : snap_(s), kernel_(s.h), cell_(2 * s.h) {
  Vec2 lo = s.pos.empty() ? Vec2::Zero() : s.pos[0], hi = lo;
  for (int i = 0; i < s.n_fluid; ++i) {
    lo = lo.cwiseMin(s.pos[i]);
    hi = hi.cwiseMax(s.pos[i]);
  }
  origin_ = lo;
  nx_ = std::max(1, static_cast<int>((hi.x() - lo.x()) / cell_) + 1);
  ny_ = std::max(1, static_cast<int>((hi.y() - lo.y()) / cell_) + 1);
  start_.assign(nx_ * ny_ + 1, 0);
  std::vector<int> cell(s.n_fluid);
  for (int i = 0; i < s.n_fluid; ++i) {
    const int cx = std::clamp(static_cast<int>((s.pos[i].x() - lo.x()) / cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>((s.pos[i].y() - lo.y()) / cell_), 0, ny_ - 1);
    cell[i] = cy * nx_ + cx;
    ++start_[cell[i] + 1];
  }
  for (int c = 0; c < nx_ * ny_; ++c) start_[c + 1] += start_[c];
  items_.resize(s.n_fluid);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int i = 0; i < s.n_fluid; ++i) items_[fill[cell[i]]++] = i;
}

template <class F>
void FieldSampler::ForNear(const Vec2& p, F&& f) const {
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
  for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y)
    for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, nx_ - 1); ++x)
      for (int k = start_[y * nx_ + x]; k < start_[y * nx_ + x + 1]; ++k) {
        const int j = items_[k];
        const double r = (p - snap_.pos[j]).norm();
        if (r < cell_) f(j, kernel_.W(r));
      }
}

bool FieldSampler::Colour(const Vec2& p, double& cbar) const {
  double num = 0, den = 0;
  ForNear(p, [&](int j, double w) {
    num += w * snap_.cbar[j];
    den += w;
  });
  if (den <= 0) return false;
  cbar = num / den;
  return true;
}

bool FieldSampler::Velocity(const Vec2& p, Vec2& v) const {
  Vec2 num = Vec2::Zero();
  double den = 0;
  ForNear(p, [&](int j, double w) {
    num += w * snap_.vel[j];
    den += w;
  });
  if (den <= 0) return false;
  v = num / den;
  return true;
}

std::vector<std::pair<Vec2, Vec2>> InterfaceSegments(const FieldSampler& f, const Vec2& lo,
                                                     const Vec2& hi, double step) {
  const int nx = static_cast<int>((hi.x() - lo.x()) / step) + 1;
  const int ny = static_cast<int>((hi.y() - lo.y()) / step) + 1;
  std::vector<double> c(static_cast<size_t>(nx) * ny);
  std::vector<char> ok(c.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      ok[j * nx + i] = f.Colour(lo + step * Vec2(i, j), c[j * nx + i]);
  std::vector<std::pair<Vec2, Vec2>> segs;
  const auto cross = [&](const Vec2& a, double ca, const Vec2& b, double cb) {
    return Vec2(a + (0.5 - ca) / (cb - ca) * (b - a));
  };
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const int k[4] = {j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i};
      if (!ok[k[0]] || !ok[k[1]] || !ok[k[2]] || !ok[k[3]]) continue;
      const Vec2 p[4] = {lo + step * Vec2(i, j), lo + step * Vec2(i + 1, j),
                         lo + step * Vec2(i + 1, j + 1), lo + step * Vec2(i, j + 1)};
      std::vector<Vec2> pts;
      for (int e = 0; e < 4; ++e) {
        const double ca = c[k[e]], cb = c[k[(e + 1) % 4]];
        if ((ca >= 0.5) != (cb >= 0.5)) pts.push_back(cross(p[e], ca, p[(e + 1) % 4], cb));
      }
      // Two crossings: one segment; four (a saddle): pair them around the cell.
      if (pts.size() == 2) segs.emplace_back(pts[0], pts[1]);
      if (pts.size() == 4) {
        segs.emplace_back(pts[0], pts[1]);
        segs.emplace_back(pts[2], pts[3]);
      }
    }
  }
  return segs;
}

}  // namespace droplab
