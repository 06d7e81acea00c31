#include "circle_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace droplab {

Circle FitCircle(const std::vector<Vec2>& pts) {
  if (pts.size() < 3) return {Vec2::Zero(), std::numeric_limits<double>::quiet_NaN()};
  // Centred coordinates keep the normal equations well conditioned at micrometre scales.
  Vec2 mean = Vec2::Zero();
  for (const Vec2& q : pts) mean += q;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Vec2& q : pts) {
    const Vec2 d = q - mean;
    const Eigen::Vector3d row(d.x(), d.y(), 1.0);
    const double rhs = d.squaredNorm();
    A += row * row.transpose();
    b += rhs * row;
  }
  const Eigen::Vector3d sol = A.ldlt().solve(b);
  const Vec2 centre(0.5 * sol[0], 0.5 * sol[1]);
  const double r2 = sol[2] + centre.squaredNorm();
  if (!(r2 > 0)) return {Vec2::Zero(), std::numeric_limits<double>::quiet_NaN()};
  return {centre + mean, std::sqrt(r2)};
}

}  // namespace droplab
