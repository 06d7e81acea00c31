#pragma once
// Small fixed-size linear algebra used everywhere in the engine.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

namespace droplab {
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
}  // namespace droplab
