#include "params.h"

#include <algorithm>

namespace droplab {

bool FillRegion::Contains(const Vec2& p) const {
  switch (shape) {
    case Shape::kRectangle:
      return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
    case Shape::kCircle:
    case Shape::kEllipse: {
      const Vec2 d = (p - centre).cwiseQuotient(radii);
      return d.squaredNorm() <= 1.0;
    }
  }
  return false;
}

double Params::TaitB() const {
  double rho_max = 0;
  for (const Phase& ph : phases) rho_max = std::max(rho_max, ph.rest_density);
  return rho_max * sound_speed * sound_speed / 7.0;
}

double Params::MeanRestDensity() const {
  double s = 0;
  for (const Phase& ph : phases) s += ph.rest_density;
  return phases.empty() ? 0 : s / phases.size();
}

double Params::MinRestDensity() const {
  double r = phases.empty() ? 0 : phases[0].rest_density;
  for (const Phase& ph : phases) r = std::min(r, ph.rest_density);
  return r;
}

}  // namespace droplab
