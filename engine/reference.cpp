#include "reference.h"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "drop_mode.h"
#include "sessile_drop.h"
#include "wall_frame.h"

namespace droplab {

double AreaRadius(const Params& p, int n_main) {
  return std::sqrt(n_main * p.dx * p.dx / std::numbers::pi);
}

bool StartsAsEllipse(const Params& p) {
  for (const FillRegion& f : p.fills)
    if (f.phase == p.main_phase && f.shape == Shape::kEllipse && f.radii.x() != f.radii.y())
      return true;
  return false;
}

double PressingCurvature(const Params& p) {
  const WallFrame f = FrameOf(p, p.diagnostics_wall);
  const double towards_wall =
      -f.inward * p.GravityAt(std::numeric_limits<double>::infinity())[f.across];
  if (towards_wall == 0 || p.phases.size() < 2) return 0;
  const double around = p.phases[p.SurroundingPhase()].rest_density;
  return (p.phases[p.main_phase].rest_density - around) * towards_wall / p.sigma;
}

bool FollowsSpreadingLaw(const Params& p) {
  return p.diagnostics == DiagnosticsKind::kDrop && p.contact_model == ContactModel::kForce &&
         p.line_friction > 0 && !p.walls[p.diagnostics_wall].HasWindow() &&
         PressingCurvature(p) == 0;
}

Meniscus MeniscusShape(double width, double th) {
  constexpr double kPi = std::numbers::pi;
  const double c = std::cos(th), s = std::sin(th);
  // cos(90 degrees) is 6e-17 in binary, not 0: a level within that of flat is flat.
  const double sign = std::abs(c) < 1e-12 ? 0.0 : (c > 0 ? 1.0 : -1.0);
  Meniscus m;
  if (sign != 0) {
    m.radius = width / (2 * std::abs(c));
    const double R = m.radius;
    const double seg = R * R * (std::abs(kPi / 2 - th) - std::abs(c) * s);
    m.rise = sign * seg / width;
    m.centre = m.rise - sign * R * (1 - s);
  }
  return m;
}

Cap CapShape(double area, double th) {
  Cap cap;
  cap.radius = std::sqrt(area / (th - std::sin(th) * std::cos(th)));
  cap.contact_length = 2 * cap.radius * std::sin(th);
  cap.height = cap.radius * (1 - std::cos(th));
  return cap;
}

Diagnostics ReferenceAnswers(const Params& p, int n_main) {
  constexpr double kPi = std::numbers::pi;
  Diagnostics d;
  if (p.diagnostics == DiagnosticsKind::kMeniscus) {
    const double th = p.walls[kLeft].contact_angle_deg * kPi / 180.0;
    const Meniscus m = MeniscusShape(p.domain_max.x() - p.domain_min.x(), th);
    d.names = {"rise_left", "rise_right", "level_centre"};
    d.values = {m.rise, m.rise, m.centre};
  }
  if (p.diagnostics == DiagnosticsKind::kDrop) {
    const double deg = p.walls[p.diagnostics_wall].contact_angle_deg;
    const double th = deg * kPi / 180.0;
    const double area = n_main * p.dx * p.dx;
    const double b = PressingCurvature(p);
    if (b != 0) {
      // The fitted angles read a circle through the interface near the wall, which a drop
      // flattened by a body force is not: only its extent has a reference.
      const SessileDrop drop = SessileDropShape(area, th, b);
      d.names = {"contact_length", "height"};
      d.values = {drop.contact_length, drop.height};
    } else {
      const Cap cap = CapShape(area, th);
      d.names = {"contact_length", "angle_left", "angle_right", "height"};
      d.values = {cap.contact_length, deg, deg, cap.height};
    }
    // A drop on a wall with a hysteresis window is there to stay put (contact_hysteresis.h).
    if (p.walls[p.diagnostics_wall].HasWindow()) {
      d.names.push_back("contact_drift");
      d.values.push_back(0.0);
    }
    if (FollowsSpreadingLaw(p)) {
      d.names.push_back("law_deviation");
      d.values.push_back(0.0);
    }
  }
  if (p.diagnostics == DiagnosticsKind::kFreeDrop) {
    const double R = AreaRadius(p, n_main);
    d.names = {"pressure_jump", "deformation", "max_speed", "mean_speed"};
    d.values = {p.sigma / R, 0.0, 0.0, 0.0};
    if (StartsAsEllipse(p)) {
      const Phase& in = p.phases[p.main_phase];
      const Phase& out = p.phases[p.SurroundingPhase()];
      const DropFluids fluids{
          R, in.rest_density, in.viscosity, out.rest_density, out.viscosity, p.sigma, 2};
      const std::complex<double> mode = NormalMode(fluids);
      const Vec2 box = p.domain_max - p.domain_min;
      const bool square_periodic = p.periodic[0] && p.periodic[1] && box.x() == box.y();
      const double confinement = square_periodic ? PeriodicBoxPeriodFactor(fluids, box.x()) : 1.0;
      d.names.insert(d.names.end(), {"period", "decay_rate"});
      d.values.insert(d.values.end(), {confinement * 2 * kPi / mode.imag(), -mode.real()});
    }
  }
  return d;
}

}  // namespace droplab
