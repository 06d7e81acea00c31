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
}  // namespace

std::optional<ColourFit> FitColour(const State& s, const CellGrid& grid,
                                   const CubicSpline2D& kernel, double h, const Vec2& p,
                                   const std::vector<std::uint8_t>* nonzero_cells) {
  if (nonzero_cells && !grid.AnyMarkedNear(*nonzero_cells, p)) {
    if (!grid.AnyNear(s.pos, p, [&](int j) { return !s.is_wall(j); })) return std::nullopt;
    return ColourFit{};
  }
  // Summed in particle order, not in the grid's cell order: the grid is binned again only now
  // and then, and a restarted run bins it afresh, so the cell order would make the last bits of
  // the sums, and through the wall colour the whole run, depend on when it was last binned.
  struct Near {
    int j;
    Vec2 p_minus_x;
    double r2;
  };
  thread_local std::vector<Near> near;
  near.clear();
  grid.ForEachNear(s.pos, p, [&](int j, const Vec2& p_minus_x, double r2) {
    if (!s.is_wall(j)) near.push_back({j, p_minus_x, r2});
  });
  if (near.empty()) return std::nullopt;
  if (std::all_of(near.begin(), near.end(), [&](const Near& n) { return s.cbar[n.j] == 0; }))
    return ColourFit{};
  std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) { return a.j < b.j; });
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

}  // namespace droplab
