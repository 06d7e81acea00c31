#include "app/case/case_file.h"

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "app/case/case_estimate.h"
#include "app/case/parameter_table.h"
#include "engine/kernel.h"

namespace droplab {
namespace {

// Values that came from --set, by node, so messages name the option instead of a file line.
thread_local std::map<const toml::node*, std::string> g_set_sources;

std::string Where(const std::string& file, const toml::node* n) {
  if (const auto it = g_set_sources.find(n); n != nullptr && it != g_set_sources.end())
    return it->second;
  std::ostringstream o;
  o << file;
  if (n != nullptr && n->source().begin.line > 0) o << ":" << n->source().begin.line;
  return o.str();
}

[[noreturn]] void Fail(const std::string& file, const toml::node* n, const std::string& key,
                       const std::string& what) {
  throw CaseError(Where(file, n) + ": " + key + ": " + what);
}

std::string Show(const toml::node& n) {
  std::ostringstream o;
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  n.visit([&](const auto& v) {
    if constexpr (toml::is_string<decltype(v)>)
      o << '"' << v.get() << '"';
    else if constexpr (toml::is_value<decltype(v)>)
      o << v.get();
  });
  return o.str();
}

// Reads keys of one table, knowing its dotted path for messages.
class TableReader {
 public:
  TableReader(const std::string& file, const toml::table* t, std::string path)
      : file_(file), t_(t), path_(std::move(path)) {}

  bool Has(const char* key) const { return t_ != nullptr && t_->contains(key); }
  std::string Key(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  const toml::node* Node(const char* key) const { return t_ ? t_->get(key) : nullptr; }
  const toml::table* table() const { return t_; }

  double Number(const char* key, std::optional<double> fallback = std::nullopt) const {
    const toml::node* n = Node(key);
    if (n == nullptr) {
      if (fallback) return *fallback;
      Fail(file_, t_, Key(key), "missing; expected a number");
    }
    if (!n->is_number()) Fail(file_, n, Key(key), "expected a number, got " + Show(*n));
    const double v = *n->value<double>();
    if (!std::isfinite(v)) Fail(file_, n, Key(key), "expected a finite number, got " + Show(*n));
    return v;
  }
  double Positive(const char* key, const char* unit) const {
    const double v = Number(key);
    if (!(v > 0))
      Fail(file_, Node(key), Key(key),
           std::string("expected a positive number (") + unit + "), got " + Show(*Node(key)));
    return v;
  }
  double Angle(const char* key, std::optional<double> fallback = std::nullopt) const {
    const double v = Number(key, fallback);
    if (Node(key) && !(v > 0 && v < 180))
      Fail(file_, Node(key), Key(key),
           "expected an angle in degrees inside (0, 180), got " + Show(*Node(key)));
    return v;
  }
  long Integer(const char* key) const {
    const toml::node* n = Node(key);
    if (n == nullptr) Fail(file_, t_, Key(key), "missing; expected a whole number");
    if (!n->is_integer()) Fail(file_, n, Key(key), "expected a whole number, got " + Show(*n));
    return static_cast<long>(*n->value<int64_t>());
  }
  bool Bool(const char* key, bool fallback) const {
    const toml::node* n = Node(key);
    if (n == nullptr) return fallback;
    if (!n->is_boolean()) Fail(file_, n, Key(key), "expected true or false, got " + Show(*n));
    return *n->value<bool>();
  }
  std::string String(const char* key, std::optional<std::string> fallback = std::nullopt) const {
    const toml::node* n = Node(key);
    if (n == nullptr) {
      if (fallback) return *fallback;
      Fail(file_, t_, Key(key), "missing; expected a string");
    }
    if (!n->is_string()) Fail(file_, n, Key(key), "expected a string, got " + Show(*n));
    return *n->value<std::string>();
  }

 private:
  const std::string& file_;
  const toml::table* t_;
  std::string path_;
};

// Known table paths and keys, derived from the parameter table.
void CheckKnownKeys(const std::string& file, const toml::table& t, const std::string& path) {
  static const std::set<std::string> known = [] {
    std::set<std::string> s;
    for (const KeySpec& k : CaseKeys()) {
      std::string p = k.path;
      s.insert(p);
      for (size_t dot = p.find('.'); dot != std::string::npos; dot = p.find('.', dot + 1))
        s.insert(p.substr(0, dot));
    }
    return s;
  }();
  for (const auto& [key, node] : t) {
    std::string p = path.empty() ? std::string(key.str()) : path + "." + std::string(key.str());
    if (node.is_array_of_tables() || (node.is_array() && known.count(p + "[]"))) {
      p += "[]";
      if (!known.count(p)) Fail(file, &node, p.substr(0, p.size() - 2), "unknown key");
      for (const toml::node& e : *node.as_array()) {
        if (!e.is_table())
          Fail(file, &e, p, "expected a table ([[" + p.substr(0, p.size() - 2) + "]])");
        CheckKnownKeys(file, *e.as_table(), p);
      }
      continue;
    }
    if (!known.count(p)) {
      std::string hint;
      const std::string prefix = path.empty() ? "" : path + ".";
      for (const KeySpec& k : CaseKeys())
        if (k.path.rfind(prefix, 0) == 0 && k.path.find('.', prefix.size()) == std::string::npos)
          hint += (hint.empty() ? "" : ", ") + k.path.substr(prefix.size());
      Fail(file, &node, p,
           "unknown key" + (hint.empty() ? std::string() : "; expected one of: " + hint));
    }
    if (node.is_table()) CheckKnownKeys(file, *node.as_table(), p);
  }
}

void ApplyOverride(toml::table& root, const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError("--set " + text + ": expected KEY=VALUE, e.g. --set surface.contact_angle=45");
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  const std::string source = "--set " + text;
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, source);
  } catch (const toml::parse_error&) {
    // A bare word such as --set surface.main_phase=oil is meant as a string.
    try {
      parsed = toml::parse("v = \"" + value + "\"", source);
    } catch (const toml::parse_error&) {
      throw CaseError(source + ": the value is neither TOML nor a plain word");
    }
  }
  std::vector<std::string> parts;
  std::istringstream in(key);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  toml::node* cur = &root;
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    if (toml::table* t = cur->as_table()) {
      if (!t->contains(parts[k])) t->insert(parts[k], toml::table{});
      cur = t->get(parts[k]);
    } else if (toml::array* a = cur->as_array()) {
      char* end = nullptr;
      const long idx = std::strtol(parts[k].c_str(), &end, 10);
      if (*end != '\0' || idx < 0 || idx >= static_cast<long>(a->size()))
        throw CaseError(source + ": " + parts[k] + " is not an element of this array (0 to " +
                        std::to_string(a->size()) + " - 1)");
      cur = a->get(static_cast<size_t>(idx));
    } else {
      throw CaseError(source + ": " + parts[k] + " is not a table");
    }
  }
  toml::table* t = cur->as_table();
  if (t == nullptr) throw CaseError(source + ": the key's parent is not a table");
  toml::node* v = parsed.get("v");
  t->insert_or_assign(parts.back(), *v);
  g_set_sources[t->get(parts.back())] = source;
}

int PhaseIndex(const std::vector<Phase>& phases, const std::string& file, const toml::node* n,
               const std::string& key, const std::string& name) {
  for (size_t k = 0; k < phases.size(); ++k)
    if (phases[k].name == name) return static_cast<int>(k);
  std::string known;
  for (const Phase& p : phases) known += (known.empty() ? "" : ", ") + p.name;
  Fail(file, n, key, "no phase named \"" + name + "\"; phases are: " + known);
}

void CheckInside(const std::string& file, const toml::node* n, const std::string& key,
                 const Params& p, const Vec2& lo, const Vec2& hi) {
  const double tol = 1e-9 * (p.domain_max - p.domain_min).norm();
  if (lo.x() < p.domain_min.x() - tol || lo.y() < p.domain_min.y() - tol ||
      hi.x() > p.domain_max.x() + tol || hi.y() > p.domain_max.y() + tol)
    Fail(file, n, key,
         "the region reaches outside the domain [" + std::to_string(p.domain_min.x()) + ", " +
             std::to_string(p.domain_max.x()) + "] x [" + std::to_string(p.domain_min.y()) + ", " +
             std::to_string(p.domain_max.y()) + "] m");
}

Params ReadParams(const std::string& file, const toml::table& root) {
  Params p;
  const auto section = [&](const char* name) {
    const toml::node* n = root.get(name);
    if (n != nullptr && !n->is_table())
      Fail(file, n, name, "expected a table [" + std::string(name) + "]");
    return TableReader(file, n ? n->as_table() : nullptr, name);
  };
  const auto require_section = [&](const char* name) {
    if (!root.contains(name)) throw CaseError(file + ": missing table [" + std::string(name) + "]");
    return section(name);
  };

  const TableReader domain = require_section("domain");
  p.domain_min = Vec2(domain.Number("x_min"), domain.Number("y_min"));
  p.domain_max = Vec2(domain.Number("x_max"), domain.Number("y_max"));
  if (!(p.domain_max.x() > p.domain_min.x()))
    Fail(file, domain.Node("x_max"), "domain.x_max", "expected a value above domain.x_min");
  if (!(p.domain_max.y() > p.domain_min.y()))
    Fail(file, domain.Node("y_max"), "domain.y_max", "expected a value above domain.y_min");
  p.periodic = {domain.Bool("periodic_x", false), domain.Bool("periodic_y", false)};

  const TableReader particles = require_section("particles");
  p.dx = particles.Positive("dx", "m");
  p.h_over_dx = particles.Number("h_over_dx", 1.5);
  if (!(p.h_over_dx >= 1 && p.h_over_dx <= 3))
    Fail(file, particles.Node("h_over_dx"), "particles.h_over_dx", "expected a number in [1, 3]");

  // Phases.
  const toml::node* phases = root.get("phases");
  if (phases == nullptr || !phases->is_array_of_tables() || phases->as_array()->empty())
    Fail(file, phases, "phases", "expected one or more [[phases]] tables");
  for (const toml::node& e : *phases->as_array()) {
    const TableReader t(file, e.as_table(), "phases[]");
    Phase ph{t.String("name"), t.Positive("density", "kg/m^3"), t.Positive("viscosity", "Pa s")};
    for (const Phase& other : p.phases)
      if (other.name == ph.name)
        Fail(file, t.Node("name"), "phases[].name", "\"" + ph.name + "\" is defined twice");
    p.phases.push_back(ph);
  }

  const TableReader surface = require_section("surface");
  p.sigma = surface.Positive("sigma", "N/m");
  const double angle = surface.Angle("contact_angle");
  const std::string rule = surface.String("wall_colour", std::string("contact_angle"));
  if (rule == "normal")
    p.wall_colour = WallColourRule::kAlongNormal;
  else if (rule != "contact_angle")
    Fail(file, surface.Node("wall_colour"), "surface.wall_colour",
         "expected \"normal\" or \"contact_angle\", got \"" + rule + "\"");
  p.turned_depth_dx = surface.Number("turned_depth", 1.0);
  if (!(p.turned_depth_dx >= 0))
    Fail(file, surface.Node("turned_depth"), "surface.turned_depth",
         "expected a number >= 0 (in dx)");
  p.curvature_from_walls = surface.Bool("curvature_from_walls", false);
  p.main_phase = PhaseIndex(p.phases, file, surface.Node("main_phase"), "surface.main_phase",
                            surface.String("main_phase"));

  // Walls.
  const TableReader walls = section("walls");
  const double support = 2 * p.h();
  for (int s = 0; s < 4; ++s) {
    const char* name = kSideNames[s];
    WallSpec& w = p.walls[s];
    w.contact_angle_deg = angle;
    if (!walls.Has(name)) continue;
    const toml::node* n = walls.Node(name);
    if (!n->is_table()) Fail(file, n, "walls." + std::string(name), "expected a table");
    const TableReader t(file, n->as_table(), "walls." + std::string(name));
    w.present = true;
    w.layers = static_cast<int>(t.Integer("layers"));
    w.contact_angle_deg = t.Angle("contact_angle", angle);
    if (w.layers * p.dx < support * (1 - 1e-9)) {
      std::ostringstream o;
      o << w.layers << " layers are " << w.layers * p.dx
        << " m thick, thinner than the kernel support 2h = " << support << " m; expected at least "
        << static_cast<int>(std::ceil(support / p.dx - 1e-9));
      Fail(file, t.Node("layers"), t.Key("layers"), o.str());
    }
    const int axis = (s == kLeft || s == kRight) ? 0 : 1;
    if (p.periodic[axis])
      Fail(file, n, "walls." + std::string(name),
           std::string("a wall on a periodic axis (domain.periodic_") + (axis ? "y" : "x") +
               " = true)");
  }
  for (int axis = 0; axis < 2; ++axis) {
    const double length = p.domain_max[axis] - p.domain_min[axis];
    if (p.periodic[axis] && length < 3 * support)
      Fail(file, domain.Node(axis ? "periodic_y" : "periodic_x"),
           axis ? "domain.periodic_y" : "domain.periodic_x",
           "a periodic axis must be at least three kernel supports (" +
               std::to_string(3 * support) + " m) long");
  }
  for (int axis = 0; axis < 2; ++axis) {
    const double cells = (p.domain_max[axis] - p.domain_min[axis]) / p.dx;
    if (std::abs(cells - std::round(cells)) > 1e-6)
      Fail(file, domain.Node(axis ? "y_max" : "x_max"), axis ? "domain.y_max" : "domain.x_max",
           "the box must hold a whole number of particles.dx; it holds " + std::to_string(cells));
  }

  // Fill regions.
  const toml::node* fills = root.get("fill");
  if (fills == nullptr || !fills->is_array_of_tables())
    Fail(file, fills, "fill", "expected one or more [[fill]] tables");
  for (const toml::node& e : *fills->as_array()) {
    const TableReader t(file, e.as_table(), "fill[]");
    FillRegion r;
    r.phase = PhaseIndex(p.phases, file, t.Node("phase"), "fill[].phase", t.String("phase"));
    const std::string shape = t.String("shape");
    if (shape == "rectangle") {
      r.shape = Shape::kRectangle;
      r.min = Vec2(t.Number("x_min"), t.Number("y_min"));
      r.max = Vec2(t.Number("x_max"), t.Number("y_max"));
      if (!(r.max.x() > r.min.x() && r.max.y() > r.min.y()))
        Fail(file, &e, "fill[]", "expected x_max > x_min and y_max > y_min");
      CheckInside(file, &e, "fill[]", p, r.min, r.max);
    } else if (shape == "circle" || shape == "ellipse") {
      r.shape = shape == "circle" ? Shape::kCircle : Shape::kEllipse;
      r.centre = Vec2(t.Number("centre_x"), t.Number("centre_y"));
      r.radii = shape == "circle" ? Vec2::Constant(t.Positive("radius", "m"))
                                  : Vec2(t.Positive("radius_x", "m"), t.Positive("radius_y", "m"));
      CheckInside(file, &e, "fill[]", p, r.centre - r.radii, r.centre + r.radii);
    } else {
      Fail(file, t.Node("shape"), "fill[].shape",
           "expected \"rectangle\", \"circle\" or \"ellipse\", got \"" + shape + "\"");
    }
    p.fills.push_back(r);
  }

  const TableReader time = require_section("time");
  p.t_end = time.Positive("end", "s");
  p.output_interval = time.Positive("output_interval", "s");

  // Events.
  if (const toml::node* events = root.get("events")) {
    if (!events->is_array_of_tables()) Fail(file, events, "events", "expected [[events]] tables");
    for (const toml::node& e : *events->as_array()) {
      const TableReader t(file, e.as_table(), "events[]");
      const std::string kind = t.String("kind");
      if (kind != "shear_flow")
        Fail(file, t.Node("kind"), "events[].kind",
             "expected \"shear_flow\", got \"" + kind + "\"");
      ShearEvent ev;
      ev.time = t.Number("time");
      if (ev.time < 0) Fail(file, t.Node("time"), "events[].time", "expected a time >= 0");
      ev.phase = PhaseIndex(p.phases, file, t.Node("phase"), "events[].phase", t.String("phase"));
      ev.peak_speed = t.Number("peak_speed");
      ev.height = t.Positive("height", "m");
      p.events.push_back(ev);
    }
  }

  // Sound speed: 10 v_max, the paper's rule for about 1 % density variation.
  const TableReader eos = section("eos");
  if (eos.Has("sound_speed")) {
    p.sound_speed = eos.Positive("sound_speed", "m/s");
  } else {
    double length = p.domain_max.x() - p.domain_min.x();
    for (const FillRegion& r : p.fills)
      if (r.shape != Shape::kRectangle) length = std::min(length, r.radii.minCoeff());
    double v_max = std::sqrt(p.sigma / (p.MinRestDensity() * length));
    for (const ShearEvent& e : p.events) v_max = std::max(v_max, std::abs(e.peak_speed));
    p.sound_speed = 10 * v_max;
  }

  p.background_pressure = eos.Number("background_pressure", 0.0);
  if (!(p.background_pressure >= 0))
    Fail(file, eos.Node("background_pressure"), "eos.background_pressure",
         "expected a pressure >= 0 (Pa)");

  const TableReader gravity = section("gravity");
  p.gravity = Vec2(gravity.Number("x", 0.0), gravity.Number("y", 0.0));
  const TableReader damping = section("damping");
  p.damping_rate = damping.Number("rate", 0.0);
  if (p.damping_rate < 0)
    Fail(file, damping.Node("rate"), "damping.rate", "expected a rate >= 0 (1/s)");
  p.damping_until = damping.Number("until", p.t_end);

  const TableReader diag = section("diagnostics");
  const std::string kind = diag.String("kind", std::string("none"));
  if (kind == "meniscus") {
    p.diagnostics = DiagnosticsKind::kMeniscus;
    p.meniscus_level = diag.Number("level");
  } else if (kind == "drop") {
    p.diagnostics = DiagnosticsKind::kDrop;
  } else if (kind != "none") {
    Fail(file, diag.Node("kind"), "diagnostics.kind",
         "expected \"meniscus\", \"drop\" or \"none\", got \"" + kind + "\"");
  }
  p.equilibrium_fraction = diag.Number("equilibrium_fraction", 0.2);
  if (!(p.equilibrium_fraction > 0 && p.equilibrium_fraction <= 1))
    Fail(file, diag.Node("equilibrium_fraction"), "diagnostics.equilibrium_fraction",
         "expected a number in (0, 1]");
  return p;
}

// Refuses, before anything is allocated, a case that would not fit the memory limit.
void CheckResources(const std::string& file, const toml::node* limit_node, const Case& c) {
  const CaseEstimate e = EstimateCase(c.params);
  if (e.bytes <= c.memory_limit_bytes) return;
  std::ostringstream o;
  o.precision(3);
  o << "particles.dx = " << c.params.dx << " m gives up to " << e.fluid_sites << " fluid and "
    << e.wall << " wall particles, about " << e.bytes / 1e9 << " GB, over the limit of "
    << c.memory_limit_bytes / 1e9 << " GB" << (limit_node ? "" : " (half this machine's memory)")
    << "; raise limits.memory_gb if that is meant";
  throw CaseError(Where(file, limit_node ? limit_node : nullptr) + ": " + o.str());
}

}  // namespace

Case LoadCase(const std::string& path, const std::vector<std::string>& overrides) {
  if (!std::filesystem::exists(path)) throw CaseError(path + ": no such case file");
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path))
    throw CaseError(path + ": cannot read the case file");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  return LoadCaseText(text, path, overrides);
}

Case LoadCaseText(const std::string& text, const std::string& path,
                  const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << path << ":" << e.source().begin.line << ":" << e.source().begin.column
      << ": not valid TOML: " << e.description();
    throw CaseError(o.str());
  }
  g_set_sources.clear();
  for (const std::string& o : overrides) ApplyOverride(root, o);
  CheckKnownKeys(path, root, "");
  Case c;
  c.path = path;
  c.name = std::filesystem::path(path).stem().string();
  c.params = ReadParams(path, root);
  const TableReader limits(path, root.get("limits") ? root.get("limits")->as_table() : nullptr,
                           "limits");
  if (limits.Has("memory_gb"))
    c.memory_limit_bytes = limits.Positive("memory_gb", "GB") * 1e9;
  else
    c.memory_limit_bytes = DefaultMemoryLimit();
  CheckResources(path, limits.Node("memory_gb"), c);
  return c;
}

void CheckOutputInterval(const std::string& what, double interval, const StepLimits& first) {
  if (interval >= first.Min()) return;
  std::ostringstream o;
  o.precision(3);
  o << what << ": " << interval << " s is shorter than the first time step, " << first.Min()
    << " s (the " << first.Limiting() << " limit): every step would be cut to land on an output; "
    << "expected at least " << first.Min() << " s";
  throw CaseError(o.str());
}

}  // namespace droplab
