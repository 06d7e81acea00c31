#include "output_times.h"

#include <cmath>

namespace droplab {

OutputTimes::OutputTimes(double interval, double t_end, double tolerance)
    : interval_(interval), t_end_(t_end), tolerance_(tolerance) {}

double OutputTimes::NextAfter(double t) const {
  const double k = std::floor((t + tolerance_) / interval_) + 1;
  const double next = k * interval_;
  return next < t_end_ - tolerance_ ? next : t_end_;
}

}  // namespace droplab
