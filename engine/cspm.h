#pragma once
// Corrective SPH (CSPM, Chen & Beraun 2000) for first derivatives: with
//   M_i = sum_j V_j (x_j - x_i) (grad_i W_ij)^T,   b_i = sum_j V_j (f_j - f_i) grad_i W_ij,
// the corrected gradient g solves M^T g = b, exact for a linear f however truncated or irregular
// the neighbourhood is. Where M is close to singular (a particle with too few neighbours to span
// two directions) the uncorrected b is used instead.
#include "vec.h"

namespace droplab {

// det(M) of a full lattice neighbourhood is 1; half a neighbourhood gives about 0.5.
inline constexpr double kCspmMinDet = 0.05;

inline Vec2 CspmGradient(const Mat2& M, const Vec2& b) {
  if (std::abs(M.determinant()) < kCspmMinDet) return b;
  return M.transpose().inverse() * b;
}

// The corrected gradient of each component of a vector field, rows = components: G = B M^{-1}
// with B = sum_j V_j (u_j - u_i) (grad_i W_ij)^T.
inline Mat2 CspmJacobian(const Mat2& M, const Mat2& B) {
  if (std::abs(M.determinant()) < kCspmMinDet) return B;
  return B * M.inverse();
}

}  // namespace droplab
