#include "oscillation.h"

#include <cmath>
#include <limits>

namespace droplab {
namespace {

struct Extremum {
  double t, y;
  bool max;
};

}  // namespace

Oscillation MeasureOscillation(const std::vector<double>& t, const std::vector<double>& y,
                               double from, int half_window) {
  const int n = static_cast<int>(std::min(t.size(), y.size()));
  std::vector<Extremum> found;
  for (int k = half_window; k + half_window < n; ++k) {
    if (t[k - half_window] < from || !std::isfinite(y[k])) continue;
    bool is_max = true, is_min = true;
    for (int d = 1; d <= half_window; ++d) {
      is_max = is_max && y[k] > y[k - d] && y[k] >= y[k + d];
      is_min = is_min && y[k] < y[k - d] && y[k] <= y[k + d];
    }
    if (!is_max && !is_min) continue;
    // The parabola through (k-1, k, k+1), for samples equally spaced in time.
    const double a = y[k - 1], b = y[k], c = y[k + 1], h = 0.5 * (t[k + 1] - t[k - 1]);
    const double curve = a - 2 * b + c;
    const double shift = curve != 0 ? 0.5 * (a - c) / curve : 0.0;
    const Extremum e{t[k] + shift * h, b - 0.25 * (a - c) * shift, is_max};
    if (!found.empty() && found.back().max == e.max) {
      const bool stronger = e.max ? e.y > found.back().y : e.y < found.back().y;
      if (stronger) found.back() = e;
      continue;
    }
    found.push_back(e);
  }
  Oscillation o;
  o.extrema = static_cast<int>(found.size());
  if (o.extrema < 3) {
    o.period = o.decay_rate = std::numeric_limits<double>::quiet_NaN();
    return o;
  }
  const Extremum &first = found.front(), &last = found.back();
  o.period = 2 * (last.t - first.t) / (o.extrema - 1);
  const double a0 = std::abs(found[1].y - found[0].y);
  const double a1 = std::abs(last.y - found[o.extrema - 2].y);
  o.decay_rate = std::log(a0 / a1) / (found[o.extrema - 2].t - first.t);
  return o;
}

}  // namespace droplab
