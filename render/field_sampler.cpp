#include "field_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  // An empty cell's range is empty (+inf, -inf); a colour that is not a number makes its
  // cell's range everything, so that only sampling decides there.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  cell_min_.assign(nx_ * ny_, kInf);
  cell_max_.assign(nx_ * ny_, -kInf);
  for (int i = 0; i < s.n_fluid; ++i) {
    const double c = s.cbar[i];
    const bool finite = std::isfinite(c);
    cell_min_[cell[i]] = std::min(cell_min_[cell[i]], finite ? c : -kInf);
    cell_max_[cell[i]] = std::max(cell_max_[cell[i]], finite ? c : kInf);
  }
}

FieldSampler::Block FieldSampler::CellsNear(const Vec2& p) const {
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
  return {std::max(cx - 1, 0), std::min(cx + 1, nx_ - 1), std::max(cy - 1, 0),
          std::min(cy + 1, ny_ - 1)};
}

FieldSampler::Side FieldSampler::SideOf(const Vec2& p, double level) const {
  constexpr double kMargin = 1e-9;
  const Block b = CellsNear(p);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int y = b.y0; y <= b.y1; ++y)
    for (int x = b.x0; x <= b.x1; ++x) {
      lo = std::min(lo, cell_min_[y * nx_ + x]);
      hi = std::max(hi, cell_max_[y * nx_ + x]);
    }
  if (lo > hi) return Side::kEmpty;
  if (lo >= level + kMargin) return Side::kAbove;
  if (hi <= level - kMargin) return Side::kBelow;
  return Side::kUnknown;
}

template <class F>
void FieldSampler::ForNear(const Vec2& p, F&& f) const {
  const Block b = CellsNear(p);
  for (int y = b.y0; y <= b.y1; ++y)
    for (int x = b.x0; x <= b.x1; ++x)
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
  // Each grid point's side of the 0.5 level from the colour's range near it; a point is sampled
  // only where a square it corners may be crossed (most of the grid lies well inside one
  // phase), so the segments are those of sampling every point, at a fraction of the cost.
  using Side = FieldSampler::Side;
  std::vector<double> c(static_cast<size_t>(nx) * ny);
  std::vector<Side> side(c.size());
  std::vector<char> sampled(c.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) side[j * nx + i] = f.SideOf(lo + step * Vec2(i, j), 0.5);
  const auto sample = [&](int k, int i, int j) {
    if (sampled[k] || side[k] == Side::kEmpty) return;
    sampled[k] = 1;
    side[k] = !f.Colour(lo + step * Vec2(i, j), c[k]) ? Side::kEmpty
              : c[k] >= 0.5                           ? Side::kAbove
                                                      : Side::kBelow;
  };
  std::vector<std::pair<Vec2, Vec2>> segs;
  const auto cross = [&](const Vec2& a, double ca, const Vec2& b, double cb) {
    return Vec2(a + (0.5 - ca) / (cb - ca) * (b - a));
  };
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const int k[4] = {j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i};
      const Side s0 = side[k[0]];
      if ((s0 == Side::kAbove || s0 == Side::kBelow) && side[k[1]] == s0 && side[k[2]] == s0 &&
          side[k[3]] == s0)
        continue;  // all four on one side: no crossing
      sample(k[0], i, j);
      sample(k[1], i + 1, j);
      sample(k[2], i + 1, j + 1);
      sample(k[3], i, j + 1);
      if (side[k[0]] == Side::kEmpty || side[k[1]] == Side::kEmpty || side[k[2]] == Side::kEmpty ||
          side[k[3]] == Side::kEmpty)
        continue;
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
