#include "contact_line_force.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "wall_frame.h"

namespace droplab {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// |nhat . t| (the sine of the angle the interface meets the wall at) below which a line's
// speed is its particles' mean velocity: within 6 degrees of the wall.
constexpr double kLeastSlope = 0.1;

struct Member {
  int particle;
  double weight;
};

// The fluid particles that carry line `line` (step 4 of the header), weights summed to 1.
std::vector<Member> LineMembers(const Params& p, const Kernel2D& kernel, const ContactLine& line,
                                const State& s) {
  const WallFrame f = FrameOf(p, line.side);
  const int a = f.along();
  const double h = p.h(), reach = kernel.support();
  std::vector<Member> members;
  double total = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    if (!s.reliable[i]) continue;
    const Vec2& x = s.pos[i];
    const double d = f.Distance(x);
    if (d >= reach || x[a] < line.lo - h || x[a] > line.hi + h) continue;
    const double w = s.volume[i] * s.normal[i].norm() * kernel.W(std::max(d, 0.0));
    if (!(w > 0)) continue;
    members.push_back({i, w});
    total += w;
  }
  for (Member& m : members) m.weight /= total;
  return members;
}

// The interface's own pull on line `line` along the way it advances, N/m, as the surface force
// applies it (step 2 of the header): sigma cos(theta_cut) at the cut 2h + 2 dx from the wall,
// where the wall's rules no longer shape the normals, plus the surface force the particles below
// the cut get along the wall. NaN where no interface particle is at the cut.
double InterfacePull(const Params& p, const ContactLine& line, const State& s) {
  const WallFrame f = FrameOf(p, line.side);
  const int a = f.along();
  const double dx = p.dx, cut = 2 * p.h() + 2 * dx;
  const double mid = 0.5 * (line.lo + line.hi);
  const Vec2 into_wall = f.IntoWall();
  const double facing = line.normal.dot(line.advancing);  // its sign: which way the line faces
  double below = 0, cos_sum = 0, weight = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    if (!s.reliable[i]) continue;
    const Vec2& x = s.pos[i];
    const Vec2& n = s.normal[i];
    const double mag = n.norm();
    // This line's side of the interface only: within 60 degrees of the line's normal, and
    // facing along the wall the way it does. A small drop's other end is near, and where the
    // interface meets the wall steeply (150 degrees) its normals lie within 60 degrees of this
    // end's too; their pull along the wall is this end's mirrored, and counted here it cancelled
    // this end's (a 150 degree drop at the paper's resolution, 12 spacings wide, then stopped at
    // 166 degrees).
    if (std::abs(x[a] - mid) > 16 * dx || n.dot(line.normal) < 0.5 * mag ||
        n.dot(line.advancing) * facing <= 0)
      continue;
    const double d = f.Distance(x);
    if (d < cut) below += s.mass[i] * s.accel_surface[i].dot(line.advancing);
    // The angle at the cut's own height: read a spacing higher, it is kappa dx off, and the
    // pull sigma kappa dx (a tenth of sigma cos theta at the paper's drop) with it.
    if (std::abs(d - cut) < dx && std::abs(s.cbar[i] - 0.5) <= 0.25) {
      cos_sum += n.dot(into_wall);
      weight += mag;
    }
  }
  if (!(weight > 0)) return std::numeric_limits<double>::quiet_NaN();
  return p.sigma * cos_sum / weight + below;
}

// Params::wall_support: the solid carries the surface force's push into it on the line's
// particles that have sunk below the first layer's level (step 5 of the header). Across the
// wall only, so the pull along it is unchanged.
void SupportSunkMembers(const Params& p, const ContactLine& line,
                        const std::vector<Member>& members, State& s) {
  const WallFrame f = FrameOf(p, line.side);
  const Vec2 into_wall = f.IntoWall();
  for (const auto& [i, w] : members) {
    if (f.Distance(s.pos[i]) >= 0.5 * p.dx) continue;
    const double push = s.accel_surface[i].dot(into_wall);
    if (!(push > 0)) continue;
    s.accel[i] -= push * into_wall;
    s.accel_surface[i] -= push * into_wall;
  }
}

}  // namespace

std::vector<ContactLine> FindForcedContactLines(const Params& p, const std::vector<int>& contact,
                                                State& s) {
  std::array<bool, 4> walls{};
  for (int side = 0; side < 4; ++side) walls[side] = p.LinesOn(side);
  std::vector<ContactLine> lines = FindContactLinesOn(p, contact, s, walls);
  // Only where the interface meets the wall: particles with a reliable normal but no 0.5 level
  // among them (the colour's small ripple in a box's corner) are no line, and a Young force on
  // them (0.02 N/m on the tank's lid, a spurious 114 degrees) drove one into the wall.
  std::erase_if(lines, [](const ContactLine& l) { return !(l.cbar_lo < 0.5 && l.cbar_hi > 0.5); });
  for (ContactLine& line : lines) line.imposed_deg = line.measured_deg;
  SetWallAnglesNearLines(p, lines, walls, s);
  return lines;
}

void ApplyContactLineForce(const Params& p, const Kernel2D& kernel, double dt,
                           std::vector<ContactLine>& lines, State& s) {
  const double zeta = p.line_friction;
  // Every line's pull from the surface force alone, before any line's force is added to it.
  std::vector<double> pulls(lines.size());
  for (size_t l = 0; l < lines.size(); ++l) {
    pulls[l] = InterfacePull(p, lines[l], s);
    if (std::isnan(pulls[l])) pulls[l] = p.sigma * std::cos(lines[l].measured_deg * kDegToRad);
  }
  for (size_t l = 0; l < lines.size(); ++l) {
    ContactLine& line = lines[l];
    line.speed = line.force = 0;
    const Vec2 t = line.advancing;
    if (t.isZero()) continue;
    const std::vector<Member> members = LineMembers(p, kernel, line, s);
    if (members.empty()) continue;
    if (p.wall_support) SupportSunkMembers(p, line, members, s);
    // The contact point's speed along t: the interface moves with the fluid's velocity normal
    // to it, so the point where it meets the wall moves at (u . nhat) / (nhat . t). The line's
    // particles themselves run faster (the interface rolls down onto the wall), and a friction
    // on their speed brakes the line harder than -zeta U. Weighted means over the members on the
    // interface's level (|cbar - 0.5| <= 0.25): beside it, the flow the surface force drives in
    // the corner crosses the members' normals at 4 to 8 mm/s at rest, which held a drop 3
    // degrees short of its angle. `mobility` is how the speed answers a force spread over all
    // the members by their weights.
    double normal_speed = 0, normal_accel = 0, slope = 0, mobility = 0, on_level = 0;
    for (const auto& [i, w] : members) {
      if (std::abs(s.cbar[i] - 0.5) > 0.25) continue;
      on_level += w;
      const Vec2 nhat = s.normal[i].normalized();
      normal_speed += w * s.vel[i].dot(nhat);
      normal_accel += w * s.accel[i].dot(nhat);
      slope += w * nhat.dot(t);
      mobility += w * w / s.mass[i] * nhat.dot(t);
    }
    double speed = 0, accel = 0, inv_mass = 0;
    if (on_level > 0 && std::abs(slope) >= kLeastSlope * on_level) {
      speed = normal_speed / slope;
      accel = normal_accel / slope;
      inv_mass = mobility / slope;
    } else {
      // An interface nearly along the wall: the ratio is ill-posed, the particles' own mean
      // velocity is the speed.
      for (const auto& [i, w] : members) {
        speed += w * s.vel[i].dot(t);
        accel += w * s.accel[i].dot(t);
        inv_mass += w * w / s.mass[i];
      }
    }
    // The wall's force on the line, bounded by the window: sigma cos(theta_bound) less what the
    // interface already pulls with (where the cut finds no interface, sigma cos(theta_d)).
    const WallSpec& wall = p.walls[line.side];
    const double pull = pulls[l];
    // The end velocity with a force F: speed + dt / 2 (accel + F inv_mass) (the step's second
    // half kick). At an end b of the window the force is b - zeta U_end, solved for F.
    const auto with_friction = [&](double bound_deg) {
      const double young = p.sigma * std::cos(bound_deg * kDegToRad) - pull;
      return (young - zeta * (speed + 0.5 * dt * accel)) / (1.0 + 0.5 * dt * zeta * inv_mass);
    };
    const double lo = with_friction(wall.advancing()), hi = with_friction(wall.receding());
    // The force that stops the line: each particle's acceleration -u / dt halves its speed by
    // the step's end and takes the rest out in the next step's first half kick. Stopped
    // particle by particle, so that the phases cannot trade places under a line whose mean
    // speed is held at zero.
    double stop = 0;
    for (const auto& [i, w] : members)
      stop += s.mass[i] * ((dt > 0 ? -s.vel[i].dot(t) / dt : 0.0) - s.accel[i].dot(t));
    const double force = std::clamp(stop, lo, hi);
    const bool held = force == stop;
    for (const auto& [i, w] : members) {
      const double f =
          held ? s.mass[i] * ((dt > 0 ? -s.vel[i].dot(t) / dt : 0.0) - s.accel[i].dot(t))
               : force * w;
      const Vec2 a = (f / s.mass[i]) * t;
      s.accel[i] += a;
      s.accel_surface[i] += a;
    }
    line.speed = speed;
    line.force = force;
  }
}

}  // namespace droplab
