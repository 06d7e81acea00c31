#include "app/case/key_rules.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/case/case_estimate.h"

namespace droplab {
namespace {

std::string Wall(int side) { return std::string("walls.") + kSideNames[side]; }

void BoxHasSize(Case& c, const RuleContext& f) {
  const Params& p = c.params;
  if (!(p.domain_max.x() > p.domain_min.x()))
    f.Fail("domain.x_max", "domain.x_max", "expected a value above domain.x_min");
  if (!(p.domain_max.y() > p.domain_min.y()))
    f.Fail("domain.y_max", "domain.y_max", "expected a value above domain.y_min");
}

void WallsCoverTheSupport(Case& c, const RuleContext& f) {
  const Params& p = c.params;
  const double support = 2 * p.h();
  for (int s = 0; s < 4; ++s) {
    const WallSpec& w = p.walls[s];
    if (!w.present || w.layers * p.dx >= support * (1 - 1e-9)) continue;
    std::ostringstream o;
    o << w.layers << " layers are " << w.layers * p.dx
      << " m thick, thinner than the kernel support 2h = " << support << " m; expected at least "
      << static_cast<int>(std::ceil(support / p.dx - 1e-9));
    f.Fail(Wall(s) + ".layers", Wall(s) + ".layers", o.str());
  }
}

void NoWallOnAPeriodicAxis(Case& c, const RuleContext& f) {
  const Params& p = c.params;
  for (int s = 0; s < 4; ++s) {
    const int axis = (s == kLeft || s == kRight) ? 0 : 1;
    if (p.walls[s].present && p.periodic[axis])
      f.Fail(Wall(s), Wall(s),
             std::string("a wall on a periodic axis (domain.periodic_") + (axis ? "y" : "x") +
                 " = true)");
  }
}

void AxesHoldTheLattice(Case& c, const RuleContext& f) {
  const Params& p = c.params;
  const double support = 2 * p.h();
  for (int axis = 0; axis < 2; ++axis) {
    const std::string periodic = axis ? "domain.periodic_y" : "domain.periodic_x";
    const double length = p.domain_max[axis] - p.domain_min[axis];
    if (p.periodic[axis] && length < 3 * support)
      f.Fail(periodic, periodic,
             "a periodic axis must be at least three kernel supports (" +
                 std::to_string(3 * support) + " m) long");
    const double cells = length / p.dx;
    const std::string max = axis ? "domain.y_max" : "domain.x_max";
    if (std::abs(cells - std::round(cells)) > 1e-6)
      f.Fail(max, max,
             "the box must hold a whole number of particles.dx; it holds " + std::to_string(cells));
  }
}

void RampRunsForward(Case& c, const RuleContext& f) {
  const Params& p = c.params;
  if (p.GravityRamps() && p.gravity_ramp_end < p.gravity_ramp_start)
    f.Fail("gravity.ramp_end", "gravity.ramp_end",
           "expected a time at or after gravity.ramp_start (" + ShowNumber(p.gravity_ramp_start) +
               " s)");
}

// A key of the contact-line force model set under another model.
void ForceModelOnly(const Case& c, const RuleContext& f, bool set, const char* key) {
  if (set && c.params.contact_model != ContactModel::kForce)
    f.Fail(key, key,
           "acts on contact lines moved by forces only: set surface.contact_model = \"force\" "
           "too");
}

void FrictionNeedsTheForceModel(Case& c, const RuleContext& f) {
  ForceModelOnly(c, f, c.params.line_friction > 0, "surface.line_friction");
}

void WallSupportNeedsTheForceModel(Case& c, const RuleContext& f) {
  ForceModelOnly(c, f, c.params.wall_support, "surface.wall_support");
}

void BuoyancyNeedsAClosedBox(Case& c, const RuleContext& f) {
  const Params& p = c.params;
  if (p.gravity_form != GravityForm::kBuoyancy) return;
  for (int s = 0; s < 4; ++s)
    if (p.SideOpen(s))
      f.Fail("gravity.form", "gravity.form",
             std::string("\"buoyancy\" needs a closed box, but the ") + kSideNames[s] +
                 " side is open (no wall, not periodic): a free surface needs \"full\"");
}

void RegionsHaveTheirShapeAndLieInTheBox(Case& c, const RuleContext& f) {
  const Params& p = c.params;
  const double tol = 1e-9 * (p.domain_max - p.domain_min).norm();
  for (size_t e = 0; e < p.fills.size(); ++e) {
    const std::string at = "fill[" + std::to_string(e) + "]";
    const FillRegion& r = p.fills[e];
    const auto require = [&](std::initializer_list<const char*> names, const char* shape) {
      for (const char* name : names)
        if (!f.Written(at + "." + name))
          f.Fail(at, std::string("fill[].") + name,
                 std::string("missing; expected a number (m) for a ") + shape);
    };
    const auto inside = [&](const Vec2& lo, const Vec2& hi) {
      if (lo.x() < p.domain_min.x() - tol || lo.y() < p.domain_min.y() - tol ||
          hi.x() > p.domain_max.x() + tol || hi.y() > p.domain_max.y() + tol)
        f.Fail(at, "fill[]",
               "the region reaches outside the domain [" + std::to_string(p.domain_min.x()) + ", " +
                   std::to_string(p.domain_max.x()) + "] x [" + std::to_string(p.domain_min.y()) +
                   ", " + std::to_string(p.domain_max.y()) + "] m");
    };
    if (r.shape == Shape::kRectangle) {
      require({"x_min", "x_max", "y_min", "y_max"}, "rectangle");
      if (!(r.max.x() > r.min.x() && r.max.y() > r.min.y()))
        f.Fail(at, "fill[]", "expected x_max > x_min and y_max > y_min");
      inside(r.min, r.max);
    } else {
      require({"centre_x", "centre_y"}, r.shape == Shape::kCircle ? "circle" : "ellipse");
      if (r.shape == Shape::kCircle)
        require({"radius"}, "circle");
      else
        require({"radius_x", "radius_y"}, "ellipse");
      inside(r.centre - r.radii, r.centre + r.radii);
    }
  }
}

// 10 v_max, the paper's rule for about 1 % density variation.
void SoundSpeedFollowsTheFastestFlow(Case& c, const RuleContext&) {
  Params& p = c.params;
  if (p.sound_speed != 0) return;
  double length = p.domain_max.x() - p.domain_min.x();
  for (const FillRegion& r : p.fills)
    if (r.shape != Shape::kRectangle) length = std::min(length, r.radii.minCoeff());
  double v_max = std::sqrt(p.sigma / (p.MinRestDensity() * length));
  for (const ShearEvent& e : p.events) v_max = std::max(v_max, std::abs(e.peak_speed));
  p.sound_speed = 10 * v_max;
}

void DiagnosticsHaveWhatTheyMeasure(Case& c, const RuleContext& f) {
  const Params& p = c.params;
  if (p.diagnostics == DiagnosticsKind::kDrop && !p.walls[p.diagnostics_wall].present)
    f.Fail("diagnostics.wall", "diagnostics.wall",
           std::string("the drop's wall \"") + kSideNames[p.diagnostics_wall] +
               "\" is not in the case; expected a side with a [walls." +
               kSideNames[p.diagnostics_wall] + "] table");
  if (p.diagnostics == DiagnosticsKind::kMeniscus && !f.Written("diagnostics.level"))
    f.Fail("diagnostics", "diagnostics.level", "missing; expected a number (m) for a meniscus");
}

// Each wall's window: its own ends, else the surface's, else its static angle. Messages name
// the key that was given.
void WindowsHoldTheirAngle(Case& c, const RuleContext& f) {
  for (int s = 0; s < 4; ++s) {
    WallSpec& w = c.params.walls[s];
    const std::string wall = Wall(s);
    const auto key_of = [&](const std::string& name) {
      return f.Written(wall + "." + name) ? wall + "." + name : "surface." + name;
    };
    if (std::isnan(w.advancing_angle_deg)) w.advancing_angle_deg = c.advancing_angle_deg;
    if (std::isnan(w.receding_angle_deg)) w.receding_angle_deg = c.receding_angle_deg;
    if (!w.present) continue;
    const std::string adv = key_of("advancing_angle"), rec = key_of("receding_angle"),
                      angle = key_of("contact_angle");
    const auto show = [](double v) { return ShowNumber(v) + " deg"; };
    const std::string window = "the hysteresis window [" + show(w.receding()) + ", " +
                               show(w.advancing()) + "] of " + wall;
    const std::string expected = "; expected receding <= contact angle <= advancing";
    if (!std::isnan(w.receding_angle_deg) && !std::isnan(w.advancing_angle_deg) &&
        w.receding_angle_deg > w.advancing_angle_deg)
      f.Fail(rec, rec,
             show(w.receding()) + " is above the advancing angle (" + adv + " = " +
                 show(w.advancing()) + ")" + expected);
    const bool below = w.contact_angle_deg < w.receding();
    if (below || w.contact_angle_deg > w.advancing()) {
      // Blame the end that was given; with neither given the window is the angle itself.
      const std::string key = below ? rec : adv;
      f.Fail(key, key,
             "the contact angle (" + angle + " = " + show(w.contact_angle_deg) + ") lies outside " +
                 window + expected);
    }
  }
}

// Before anything is allocated.
void CaseFitsTheMemory(Case& c, const RuleContext& f) {
  const CaseEstimate e = EstimateCase(c);
  if (e.bytes <= c.memory_limit_bytes) return;
  std::ostringstream o;
  o.precision(3);
  o << "particles.dx = " << c.params.dx << " m gives up to " << e.fluid_sites << " fluid and "
    << e.wall << " wall particles, about " << e.bytes / 1e9 << " GB, over the limit of "
    << c.memory_limit_bytes / 1e9 << " GB"
    << (f.Written("limits.memory_gb") ? "" : " (half this machine's memory)")
    << "; raise limits.memory_gb if that is meant";
  f.Fail("limits.memory_gb", "", o.str());
}

}  // namespace

const std::vector<KeyRule>& KeyRules() {
  static const std::vector<KeyRule> rules = {
      {"`domain.x_min`, `domain.x_max`, `domain.y_min`, `domain.y_max`",
       "the box has a positive width and height", BoxHasSize},
      {"`walls.*.layers`, `particles.dx`, `particles.h_over_dx`",
       "each wall is at least as thick as the kernel support 2h", WallsCoverTheSupport},
      {"`walls.*`, `domain.periodic_x`, `domain.periodic_y`", "no wall on a periodic axis",
       NoWallOnAPeriodicAxis},
      {"`domain.*`, `particles.dx`",
       "the box holds a whole number of particles.dx on each axis, and a periodic axis at least "
       "three kernel supports",
       AxesHoldTheLattice},
      {"`gravity.ramp_start`, `gravity.ramp_end`", "a ramp ends at or after it starts",
       RampRunsForward},
      {"`surface.line_friction`, `surface.contact_model`",
       "line friction acts under the contact-line force model only", FrictionNeedsTheForceModel},
      {"`surface.wall_support`, `surface.contact_model`",
       "the wall's support of a line's sunk particles acts under the contact-line force model "
       "only",
       WallSupportNeedsTheForceModel},
      {"`gravity.form`, `walls.*`, `domain.periodic_*`",
       "the buoyancy form needs a closed box (every side a wall or periodic)",
       BuoyancyNeedsAClosedBox},
      {"`fill[].*`, `domain.*`",
       "each region has the keys of its shape, a rectangle's ends in order, and lies in the box",
       RegionsHaveTheirShapeAndLieInTheBox},
      {"`eos.sound_speed`, `surface.sigma`, `fill[]`, `events[].peak_speed`",
       "left out, the sound speed is 10 v_max (its key's default)",
       SoundSpeedFollowsTheFastestFlow},
      {"`diagnostics.kind`, `diagnostics.wall`, `diagnostics.level`, `walls.*`",
       "a drop's diagnostics wall is in the case; a meniscus has its level",
       DiagnosticsHaveWhatTheyMeasure},
      {"`surface.*_angle`, `walls.*.*_angle`",
       "each wall's window (its own ends, else the surface's) holds its static angle: receding "
       "<= contact angle <= advancing",
       WindowsHoldTheirAngle},
      {"`particles.dx`, `limits.memory_gb`",
       "the case's estimated memory is within the limit (default half the machine's)",
       CaseFitsTheMemory},
  };
  return rules;
}

std::string KeyRulesMarkdown() {
  std::ostringstream out;
  out << "| rule between keys | keys |\n| --- | --- |\n";
  for (const KeyRule& r : KeyRules()) out << "| " << r.text << " | " << r.keys << " |\n";
  return out.str();
}

}  // namespace droplab
