#include "colour_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace droplab {
namespace {
// det of the fit's moment matrix over the weight sum cubed: 0.10 for a full lattice
// neighbourhood, 0.046 for the half of one in front of a wall.
constexpr double kMinFitDet = 1e-4;

struct Near {
  int j;
  Vec2 p_minus_x;
  double r2;
};

// The fit to `near`, in ascending particle order.
std::optional<ColourFit> FitNear(const State& s, const Kernel2D& kernel, double h,
                                 const std::vector<Near>& near) {
  if (near.empty()) return std::nullopt;
  if (std::all_of(near.begin(), near.end(), [&](const Near& n) { return s.cbar[n.j] == 0; }))
    return ColourFit{};
  // Unknowns (value, h gradient), so that the moment matrix is dimensionless.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Near& n : near) {
    const double w = s.volume[n.j] * kernel.W(std::sqrt(n.r2));
    const Eigen::Vector3d row(1.0, -n.p_minus_x.x() / h, -n.p_minus_x.y() / h);
    A.noalias() += w * row * row.transpose();
    b.noalias() += w * s.cbar[n.j] * row;
  }
  if (!(A(0, 0) > 0)) return std::nullopt;
  ColourFit fit;
  if (std::abs(A.determinant()) < kMinFitDet * A(0, 0) * A(0, 0) * A(0, 0)) {
    fit.value = b[0] / A(0, 0);
    return fit;
  }
  const Eigen::Vector3d x = A.ldlt().solve(b);
  fit.value = x[0];
  fit.gradient = Vec2(x[1], x[2]) / h;
  fit.linear = true;
  return fit;
}

}  // namespace

std::optional<ColourFit> FitColour(const State& s, const CellGrid& grid, const Kernel2D& kernel,
                                   double h, const Vec2& p,
                                   const std::vector<std::uint8_t>* nonzero_cells) {
  if (nonzero_cells && !grid.AnyMarkedNear(*nonzero_cells, p)) {
    if (!grid.AnyNear(s.pos, p, [&](int j) { return !s.is_wall(j); })) return std::nullopt;
    return ColourFit{};
  }
  // Summed in particle order, not in the grid's cell order: the grid is binned again only now
  // and then, and a restarted run bins it afresh, so the cell order would make the last bits of
  // the sums, and through the wall colour the whole run, depend on when it was last binned.
  thread_local std::vector<Near> near;
  near.clear();
  grid.ForEachNear(s.pos, p, [&](int j, const Vec2& p_minus_x, double r2) {
    if (!s.is_wall(j)) near.push_back({j, p_minus_x, r2});
  });
  std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) { return a.j < b.j; });
  return FitNear(s, kernel, h, near);
}

std::optional<ColourFit> FitColourAmong(const State& s, const CellGrid& grid,
                                        const Kernel2D& kernel, double h, const Vec2& p,
                                        const int* candidates, int count,
                                        const std::vector<std::uint8_t>* nonzero_cells) {
  const double support2 = grid.support() * grid.support();
  if (nonzero_cells && !grid.AnyMarkedNear(*nonzero_cells, p)) {
    const bool any = std::any_of(candidates, candidates + count, [&](int j) {
      return grid.Separation(p, s.pos[j]).squaredNorm() < support2;
    });
    if (!any) return std::nullopt;
    return ColourFit{};
  }
  thread_local std::vector<Near> near;
  near.clear();
  for (int c = 0; c < count; ++c) {
    const int j = candidates[c];
    const Vec2 d = grid.Separation(p, s.pos[j]);
    const double r2 = d.squaredNorm();
    if (r2 < support2) near.push_back({j, d, r2});
  }
  return FitNear(s, kernel, h, near);
}

}  // namespace droplab
