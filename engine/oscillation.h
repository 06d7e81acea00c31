#pragma once
// The period and decay rate of a damped oscillation y(t) = c + A e^(-gamma t) cos(omega t + phi)
// sampled in time (a drop's deformation). The extrema of such a signal are exactly pi / omega
// apart whatever c and gamma, and the differences of successive extrema shrink by
// e^(-gamma pi / omega) each, so both come from the extrema alone, without fitting c:
//   period = 2 (t_last - t_first) / (extrema - 1),
//   decay_rate = ln(|y_1 - y_0| / |y_(n-1) - y_(n-2)|) / (t_(n-2) - t_0)
// for extrema y_0 ... y_(n-1) at t_0 ... t_(n-1).
// An extremum is a sample that is the largest (smallest) within `half_window` samples on each
// side, refined by the parabola through it and its two neighbours; maxima and minima must
// alternate (of two in a row the stronger is kept). Samples before `from` are ignored.
#include <vector>

namespace droplab {

struct Oscillation {
  int extrema = 0;
  double period = 0, decay_rate = 0;  // NaN with fewer than three extrema
};

Oscillation MeasureOscillation(const std::vector<double>& t, const std::vector<double>& y,
                               double from, int half_window = 3);

}  // namespace droplab
