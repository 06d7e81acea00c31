#pragma once
// The times a run stops at for its outputs (series.csv rows of `run`, frames of `record`).
// Output k is at k * interval, computed from k and never by adding intervals up, so rounding
// can neither add an output nor drop one; a time within `tolerance` of an output time (a
// fraction of the time step) is that output time. Example: 50 * 2e-6 is
// 9.999999999999999e-05 in binary, which is the frame at time.end = 1e-4, not one before it.
namespace droplab {

class OutputTimes {
 public:
  // interval > 0; tolerance >= 0, much smaller than the interval.
  OutputTimes(double interval, double t_end, double tolerance);

  // The first output time after t (further than the tolerance), or t_end if that comes first
  // or lies within the tolerance of it.
  double NextAfter(double t) const;

 private:
  double interval_, t_end_, tolerance_;
};

}  // namespace droplab
