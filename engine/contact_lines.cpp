#include "contact_lines.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>

#include "wall_frame.h"

namespace droplab {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// The angle, through the main phase, at which the interface beyond the wall's reach meets the
// wall: the angle a drop's diagnostics fit (diagnostics.h), read near the line. Each particle
// near the 0.5 level of cbar between 2h + 2 dx and 2h + 14 dx from the wall and within 16 dx
// along it of `at`, whose normal lies within 60 degrees of the line's `direction` (so that the
// other side of a small drop is left out), is followed down to the wall on the circle of its
// own curvature: on an arc, nhat . nhat_w falls by kappa v over a height v, so cos(theta) =
// nhat . nhat_w - kappa v. The estimates are averaged, weighted by |n|. The band starts 2 dx
// above the kernel's reach from the wall because the interface bends towards the imposed angle
// over more than that reach, and reads the angle the drop's shape has above it (README,
// Contact-angle hysteresis). NaN where no particle qualifies.
double ArcAngle(const Params& p, const State& s, int side, double at, const Vec2& direction,
                const Vec2& wall_normal) {
  const double h = p.h(), dx = p.dx;
  const WallFrame f = FrameOf(p, side);
  const int a = f.along();
  double sum = 0, weight = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    if (!s.reliable[i] || std::abs(s.cbar[i] - 0.5) > 0.25) continue;
    const Vec2& x = s.pos[i];
    const double v = f.Distance(x);
    if (v < 2 * h + 2 * dx || v > 2 * h + 14 * dx || std::abs(x[a] - at) > 16 * dx) continue;
    const Vec2& n = s.normal[i];
    const double mag = n.norm();
    if (!(mag > 0) || n.dot(direction) < 0.5 * mag) continue;
    const Vec2 on_level = x + (0.5 - s.cbar[i]) / (mag * mag) * n;
    const double cos_theta = n.dot(wall_normal) / mag - s.curvature[i] * f.Distance(on_level);
    sum += mag * cos_theta;
    weight += mag;
  }
  if (!(weight > 0)) return std::numeric_limits<double>::quiet_NaN();
  return std::acos(std::clamp(sum / weight, -1.0, 1.0)) / kDegToRad;
}

}  // namespace

std::vector<ContactLine> FindContactLinesOn(const Params& p, const std::vector<int>& contact,
                                            const State& s, const std::array<bool, 4>& walls) {
  const int nf = s.n_fluid;
  // The contact-line particles on those walls, by wall and position along it (index on a tie,
  // so that the grouping does not depend on threads or on the order they were found in).
  std::vector<std::tuple<int, double, int>> on_wall;
  for (int i = 0; i < nf; ++i) {
    if (contact[i] < 0) continue;
    const int side = s.wall_side[contact[i] - nf];
    if (side < 0 || !walls[side]) continue;
    on_wall.emplace_back(side, s.pos[i][1 - AcrossAxis(side)], i);
  }
  std::sort(on_wall.begin(), on_wall.end());

  std::vector<ContactLine> lines;
  std::vector<std::pair<size_t, size_t>> members;  // [first, last) in on_wall
  const double gap = 2 * p.h();
  // Which way along the wall the normals of the line being gathered point (into the main
  // phase): two lines closer than the gap face each other (a narrow drop's two ends), so a
  // particle whose normal clearly points the other way starts the next line.
  double facing = 0;
  const auto along = [&](int i, int side) {
    const Vec2& n = s.normal[i];
    const double t = n[1 - AcrossAxis(side)];
    return std::abs(t) > 0.25 * n.norm() ? (t > 0 ? 1.0 : -1.0) : 0.0;
  };
  for (size_t k = 0; k < on_wall.size(); ++k) {
    const auto& [side, x, i] = on_wall[k];
    const double way = along(i, side);
    if (lines.empty() || lines.back().side != side || x - lines.back().hi > gap ||
        way * facing < 0) {
      facing = 0;
      ContactLine line;
      line.side = side;
      line.lo = line.hi = x;
      lines.push_back(line);
      members.emplace_back(k, k);
    }
    if (facing == 0) facing = way;
    lines.back().hi = x;
    members.back().second = k + 1;
  }
  for (size_t l = 0; l < lines.size(); ++l) {
    ContactLine& line = lines[l];
    Vec2 n = Vec2::Zero();
    line.cbar_lo = line.cbar_hi = s.cbar[std::get<2>(on_wall[members[l].first])];
    for (size_t k = members[l].first; k < members[l].second; ++k) {
      const int i = std::get<2>(on_wall[k]);
      n += s.normal[i];
      line.cbar_lo = std::min(line.cbar_lo, s.cbar[i]);
      line.cbar_hi = std::max(line.cbar_hi, s.cbar[i]);
    }
    const Vec2& nw = s.wall_normal[contact[std::get<2>(on_wall[members[l].first])] - nf];
    const double cos_m = n.norm() > 0 ? std::clamp(n.normalized().dot(nw), -1.0, 1.0) : 0.0;
    const double arc = ArcAngle(p, s, line.side, 0.5 * (line.lo + line.hi), n.normalized(), nw);
    line.measured_deg = std::isfinite(arc) ? arc : std::acos(cos_m) / kDegToRad;
    if (n.norm() > 0) line.normal = n.normalized();
    // n points into the main phase: its part along the wall points back from the line.
    const Vec2 along = n - n.dot(nw) * nw;
    if (along.norm() > 1e-12 * n.norm()) line.advancing = -along.normalized();
  }
  return lines;
}

void SetWallAnglesNearLines(const Params& p, const std::vector<ContactLine>& lines,
                            const std::array<bool, 4>& walls, State& s) {
  const int nf = s.n_fluid;
  const double reach = 3 * p.h();
  for (int k = 0; k < s.n_wall(); ++k) {
    const int side = s.wall_side[k];
    if (side < 0 || !walls[side]) continue;
    double deg = p.walls[side].contact_angle_deg;
    const double x = s.pos[nf + k][1 - AcrossAxis(side)];
    for (const ContactLine& line : lines)
      if (line.side == side && x > line.lo - reach && x < line.hi + reach) deg = line.imposed_deg;
    s.wall_cos[k] = std::cos(deg * kDegToRad);
    s.wall_sin[k] = std::sin(deg * kDegToRad);
  }
}

}  // namespace droplab
