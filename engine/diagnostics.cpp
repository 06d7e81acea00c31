#include "diagnostics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "colour_fit.h"
#include "reference.h"
#include "wall_frame.h"

namespace droplab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// First height at which cbar crosses 0.5 going up the vertical line at x, interpolated.
double LevelAt(const Solver& s, double x) {
  const Params& p = s.params();
  const double step = 0.25 * p.dx;
  const double y_lo = p.domain_min.y() + 0.5 * p.dx, y_hi = p.domain_max.y() - 0.5 * p.dx;
  double y_prev = y_lo, c_prev = SampleColour(s, Vec2(x, y_lo));
  for (double y = y_lo + step; y <= y_hi + 1e-12 * step; y += step) {
    const double c = SampleColour(s, Vec2(x, y));
    if (std::isfinite(c) && std::isfinite(c_prev) && (c - 0.5) * (c_prev - 0.5) <= 0 && c != c_prev)
      return y_prev + (0.5 - c_prev) / (c - c_prev) * (y - y_prev);
    y_prev = y;
    c_prev = c;
  }
  return kNaN;
}

struct Extent {
  double lo = kNaN, hi = kNaN;
};

// The longest run of cbar >= 0.5 along the line parallel to the wall at `across_coord`, ends
// interpolated, as coordinates along the wall's axis (lo < hi).
Extent MainExtentAt(const Solver& s, const WallFrame& f, double across_coord) {
  const Params& p = s.params();
  const int a = f.along();
  const double step = 0.25 * p.dx;
  const double x_lo = p.domain_min[a] + 0.5 * p.dx, x_hi = p.domain_max[a] - 0.5 * p.dx;
  Extent best, run;
  double x_prev = x_lo, c_prev = SampleColour(s, f.At(x_lo, across_coord));
  bool inside = c_prev >= 0.5;
  if (inside) run.lo = x_lo;
  const auto close_run = [&](double end) {
    run.hi = end;
    if (!std::isfinite(best.lo) || run.hi - run.lo > best.hi - best.lo) best = run;
  };
  for (double x = x_lo + step; x <= x_hi + 1e-12 * step; x += step) {
    const double c = SampleColour(s, f.At(x, across_coord));
    if (!std::isfinite(c)) continue;
    const bool now = c >= 0.5;
    if (now != inside) {
      const double xc = x_prev + (0.5 - c_prev) / (c - c_prev) * (x - x_prev);
      if (now)
        run.lo = xc;
      else
        close_run(xc);
      inside = now;
    }
    x_prev = x;
    c_prev = c;
  }
  if (inside) close_run(x_hi);
  return best;
}

// The Shepard mean of the fluid's velocity along the wall within the kernel support of q: the
// speed of a contact line there, which the particles carry.
double SpeedAlongWall(const Solver& solver, const WallFrame& f, const Vec2& q) {
  if (!q.allFinite()) return kNaN;
  const State& s = solver.state();
  double sum = 0, weight = 0;
  solver.grid().ForEachWithin(s.pos, q, solver.kernel().support(),
                              [&](int j, const Vec2&, double r2) {
                                if (s.is_wall(j)) return;
                                const double w = solver.kernel().W(std::sqrt(r2));
                                sum += w * s.vel[j][f.along()];
                                weight += w;
                              });
  return weight > 0 ? std::abs(sum / weight) : kNaN;
}

double AngleWithWall(const Circle& c, const WallFrame& f) {
  if (!std::isfinite(c.radius)) return kNaN;
  const double arg = std::clamp(-f.Distance(c.centre) / c.radius, -1.0, 1.0);
  return std::acos(arg) * 180.0 / std::numbers::pi;
}

// Periodic boxes: positions are taken relative to one main-phase particle, so a drop that drifts
// across an edge keeps its shape.
std::vector<double> FreeDrop(const Solver& solver) {
  const Params& p = solver.params();
  const State& s = solver.state();
  const CellGrid& grid = solver.grid();
  int origin = -1, n_main = 0;
  Vec2 sum = Vec2::Zero();
  for (int i = 0; i < s.n_fluid; ++i) {
    if (s.phase[i] != p.main_phase) continue;
    if (origin < 0) origin = i;
    sum += grid.Separation(s.pos[i], s.pos[origin]);
    ++n_main;
  }
  if (n_main == 0) return {kNaN, kNaN, kNaN, kNaN, kNaN};
  const Vec2 centre = s.pos[origin] + sum / n_main;
  const double R = AreaRadius(p, n_main);
  double p_in = 0, p_out = 0, ixx = 0, iyy = 0, speed = 0;
  int n_in = 0, n_out = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    const Vec2 d = grid.Separation(s.pos[i], centre);
    const double r = d.norm();
    if (r < 0.5 * R) p_in += s.pressure[i], ++n_in;
    if (r > R + 2 * p.h()) p_out += s.pressure[i], ++n_out;
    if (s.phase[i] == p.main_phase) ixx += d.x() * d.x(), iyy += d.y() * d.y();
    speed += s.vel[i].norm();
  }
  const double jump = n_in && n_out ? p_in / n_in - p_out / n_out : kNaN;
  return {jump, (ixx - iyy) / (ixx + iyy), centre.x(), centre.y(), speed / s.n_fluid};
}

// Every length along and across the wall of Params::diagnostics_wall (WallFrame).
std::vector<double> Drop(const Solver& solver) {
  const Params& p = solver.params();
  const State& s = solver.state();
  const double dx = p.dx;
  const WallFrame f = FrameOf(p, p.diagnostics_wall);
  const auto to_wall = [](double first, double second) { return first + 0.5 * (first - second); };
  const double first_row = f.surface + f.inward * 0.5 * dx;
  const Extent e1 = MainExtentAt(solver, f, first_row);
  const Extent e2 = MainExtentAt(solver, f, f.surface + f.inward * 1.5 * dx);
  const double lo = to_wall(e1.lo, e2.lo), hi = to_wall(e1.hi, e2.hi);
  const double length = hi - lo;
  Vec2 centroid = Vec2::Zero();
  int count = 0, on_wall = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    if (s.phase[i] != p.main_phase) continue;
    centroid += s.pos[i];
    ++count;
    if (f.Within(s.pos[i], dx)) ++on_wall;
  }
  centroid /= std::max(count, 1);
  const std::vector<Vec2> pts = InterfacePoints(solver, p.domain_min, p.domain_max, 0.5 * dx);
  std::vector<Vec2> left, right;
  double top = kNaN;
  for (const Vec2& q : pts) {
    const double d = f.Distance(q);
    if (!(d <= top)) top = d;
    if (f.Within(q, 2.0 * p.h())) continue;
    (f.U(q) < f.U(centroid) ? left : right).push_back(q);
  }
  // Left and right as seen with the wall turned to the floor.
  const double contact_left = f.rightward > 0 ? lo : hi;
  const double contact_right = f.rightward > 0 ? hi : lo;
  const double speed_left = SpeedAlongWall(solver, f, f.At(contact_left, first_row));
  const double speed_right = SpeedAlongWall(solver, f, f.At(contact_right, first_row));
  const int at_start = solver.first_layer_main_at_start();
  return {length,
          AngleWithWall(FitCircle(left), f),
          AngleWithWall(FitCircle(right), f),
          top,
          centroid.x(),
          centroid.y(),
          contact_left,
          contact_right,
          0.5 * (speed_left + speed_right),
          at_start > 0 ? static_cast<double>(on_wall) / at_start : kNaN};
}

}  // namespace

double Diagnostics::Get(const std::string& name) const {
  for (size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return values[k];
  return kNaN;
}

double SampleColour(const Solver& solver, const Vec2& p,
                    const std::vector<std::uint8_t>* nonzero_cells) {
  // A linear fit, not a weighted mean: where the neighbourhood is one-sided (at a wall) and the
  // colour steep, a mean is biased towards the side with more particles; the fit reads an exact
  // arc without bias (tests/engine/diagnostics_test.cpp).
  const std::optional<ColourFit> fit = FitColour(solver.state(), solver.grid(), solver.kernel(),
                                                 solver.params().h(), p, nonzero_cells);
  return fit ? fit->value : kNaN;
}

std::vector<Vec2> InterfacePoints(const Solver& solver, const Vec2& lo, const Vec2& hi,
                                  double step) {
  const int nx = static_cast<int>(std::floor((hi.x() - lo.x()) / step)) + 1;
  const int ny = static_cast<int>(std::floor((hi.y() - lo.y()) / step)) + 1;
  std::vector<double> c(static_cast<size_t>(nx) * ny);
  // Tens of thousands of samples, most far from the interface: the cell marks spare them the fit
  // (colour_fit.h), and each is its own, so they are shared out among the threads.
  const State& s = solver.state();
  const CellGrid& grid = solver.grid();
  const std::vector<std::uint8_t> nonzero_cells =
      grid.MarkCells([&](int j) { return !s.is_wall(j) && s.cbar[j] != 0; });
#pragma omp parallel for schedule(dynamic, 4)
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      c[j * nx + i] = SampleColour(solver, lo + step * Vec2(i, j), &nonzero_cells);
  std::vector<Vec2> pts;
  const auto edge = [&](int a, int b, const Vec2& pa, const Vec2& pb) {
    const double ca = c[a], cb = c[b];
    if (!std::isfinite(ca) || !std::isfinite(cb) || (ca - 0.5) * (cb - 0.5) > 0 || ca == cb) return;
    pts.push_back(pa + (0.5 - ca) / (cb - ca) * (pb - pa));
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vec2 p = lo + step * Vec2(i, j);
      if (i + 1 < nx) edge(j * nx + i, j * nx + i + 1, p, p + Vec2(step, 0));
      if (j + 1 < ny) edge(j * nx + i, (j + 1) * nx + i, p, p + Vec2(0, step));
    }
  }
  return pts;
}

namespace {

// The dynamic angle, speed and wall force of the left and right contact lines under the
// contact-line force (contact_line_force.h), as the solver's last evaluation found them: a
// drop's outermost lines on its wall, a meniscus's lines on the left and the right wall. NaN
// where there is none.
std::vector<double> LineReadings(const Solver& solver) {
  const Params& p = solver.params();
  const ContactLine* left = nullptr;
  const ContactLine* right = nullptr;
  const auto mid = [&](const ContactLine& l) {
    return FrameOf(p, l.side).U(FrameOf(p, l.side).At(0.5 * (l.lo + l.hi), 0.0));
  };
  for (const ContactLine& line : solver.contact_lines()) {
    if (p.diagnostics == DiagnosticsKind::kMeniscus) {
      if (line.side == kLeft && !left) left = &line;
      if (line.side == kRight && !right) right = &line;
      continue;
    }
    if (line.side != p.diagnostics_wall) continue;
    if (!left || mid(line) < mid(*left)) left = &line;
    if (!right || mid(line) > mid(*right)) right = &line;
  }
  if (left == right && p.diagnostics == DiagnosticsKind::kDrop) right = nullptr;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {left ? left->measured_deg : nan, right ? right->measured_deg : nan,
          left ? left->speed : nan,        right ? right->speed : nan,
          left ? left->force : nan,        right ? right->force : nan};
}

}  // namespace

std::vector<std::string> DiagnosticNames(const Params& p) {
  std::vector<std::string> names;
  if (p.diagnostics == DiagnosticsKind::kMeniscus)
    names = {"rise_left", "rise_right", "level_centre"};
  if (p.diagnostics == DiagnosticsKind::kDrop)
    names = {"contact_length", "angle_left",   "angle_right",   "height",        "centroid_x",
             "centroid_y",     "contact_left", "contact_right", "contact_speed", "wall_fraction"};
  if (p.diagnostics == DiagnosticsKind::kFreeDrop)
    names = {"pressure_jump", "deformation", "centroid_x", "centroid_y", "mean_speed"};
  if (p.contact_model == ContactModel::kForce &&
      (p.diagnostics == DiagnosticsKind::kDrop || p.diagnostics == DiagnosticsKind::kMeniscus))
    for (const char* n : {"line_angle_left", "line_angle_right", "line_speed_left",
                          "line_speed_right", "line_force_left", "line_force_right"})
      names.push_back(n);
  for (const char* n : {"kinetic_energy", "max_speed", "max_density_error"}) names.push_back(n);
  return names;
}

DiagnosticUnit UnitOf(const std::string& name) {
  if (name.rfind("angle", 0) == 0 || name.rfind("line_angle", 0) == 0) return {"deg", 1.0};
  if (name.rfind("line_speed", 0) == 0) return {"m/s", 1.0};
  if (name.rfind("line_force", 0) == 0) return {"N/m", 1.0};
  if (name == "pressure_jump") return {"Pa", 1.0};
  if (name == "law_deviation") return {"%", 100.0};
  if (name == "deformation" || name == "max_density_error" || name == "wall_fraction")
    return {"", 1.0};
  if (name == "mean_speed" || name == "max_speed" || name == "contact_speed") return {"m/s", 1.0};
  if (name == "kinetic_energy") return {"J/m", 1.0};
  if (name == "period") return {"ms", 1e3};
  if (name == "decay_rate") return {"1/s", 1.0};
  return {"mm", 1e3};
}

Diagnostics Measure(const Solver& solver) {
  const Params& p = solver.params();
  const State& s = solver.state();
  const double dx = p.dx;
  Diagnostics d;
  d.names = DiagnosticNames(p);
  const auto to_wall = [](double first, double second) { return first + 0.5 * (first - second); };

  if (p.diagnostics == DiagnosticsKind::kMeniscus) {
    const double xl = p.domain_min.x(), xr = p.domain_max.x();
    const double left = to_wall(LevelAt(solver, xl + 0.5 * dx), LevelAt(solver, xl + 1.5 * dx));
    const double right = to_wall(LevelAt(solver, xr - 0.5 * dx), LevelAt(solver, xr - 1.5 * dx));
    const double centre = LevelAt(solver, 0.5 * (xl + xr));
    d.values = {left - p.meniscus_level, right - p.meniscus_level, centre - p.meniscus_level};
  }
  if (p.diagnostics == DiagnosticsKind::kDrop) d.values = Drop(solver);

  if (p.diagnostics == DiagnosticsKind::kFreeDrop) d.values = FreeDrop(solver);
  if (p.contact_model == ContactModel::kForce &&
      (p.diagnostics == DiagnosticsKind::kDrop || p.diagnostics == DiagnosticsKind::kMeniscus))
    for (double v : LineReadings(solver)) d.values.push_back(v);

  double ke = 0, v_max = 0, err_max = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    const double v2 = s.vel[i].squaredNorm();
    ke += 0.5 * s.mass[i] * v2;
    v_max = std::max(v_max, v2);
    err_max = std::max(err_max, std::abs(s.rho[i] / p.phases[s.phase[i]].rest_density - 1.0));
  }
  d.values.insert(d.values.end(), {ke, std::sqrt(v_max), err_max});
  return d;
}

}  // namespace droplab
