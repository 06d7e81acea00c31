#include "app/case/case_file.h"

#include <toml++/toml.h>

#include <algorithm>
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
  throw InputError(Where(file, n) + ": " + key + ": " + what);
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

// Known table paths and keys, derived from the parameter table.
void CheckKnownKeys(const std::string& file, const toml::table& t, const std::string& path) {
  static const std::set<std::string> known = [] {
    std::set<std::string> s;
    for (const Key& k : CaseKeys()) {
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
      for (const Key& k : CaseKeys())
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
    throw InputError("--set " + text + ": expected KEY=VALUE, e.g. --set surface.contact_angle=45");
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
      throw InputError(source + ": the value is neither TOML nor a plain word");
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
        throw InputError(source + ": " + parts[k] + " is not an element of this array (0 to " +
                         std::to_string(a->size()) + " - 1)");
      cur = a->get(static_cast<size_t>(idx));
    } else {
      throw InputError(source + ": " + parts[k] + " is not a table");
    }
  }
  toml::table* t = cur->as_table();
  if (t == nullptr) throw InputError(source + ": the key's parent is not a table");
  toml::node* v = parsed.get("v");
  t->insert_or_assign(parts.back(), *v);
  g_set_sources[t->get(parts.back())] = source;
}

// The node at a dotted path and the table that holds (or would hold) it; `parent` is null when
// a table on the way is missing.
struct Found {
  const toml::node* node = nullptr;
  const toml::node* parent = nullptr;
};

Found Lookup(const std::string& file, const toml::node& from, const std::string& path) {
  Found f{nullptr, &from};
  size_t begin = 0;
  for (;;) {
    const size_t dot = path.find('.', begin);
    const std::string part =
        path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    const toml::table* t = f.parent->as_table();
    const toml::node* n = t->get(part);
    if (dot == std::string::npos) {
      f.node = n;
      return f;
    }
    if (n == nullptr) return Found{nullptr, nullptr};
    if (!n->is_table())
      Fail(file, n, path.substr(0, dot), "expected a table [" + path.substr(0, dot) + "]");
    f.parent = n;
    begin = dot + 1;
  }
}

std::string Expected(const Key& k) {
  const std::string unit = k.unit.empty() ? "" : " (" + k.unit + ")";
  switch (k.type) {
    case KeyType::kNumber:
      return k.range.Text() + unit;
    case KeyType::kInteger:
      return k.range.Text("whole number") + unit;
    case KeyType::kBool:
      return "true or false";
    case KeyType::kString:
      break;
  }
  if (k.choices.empty()) return "a string";
  std::string s;
  for (size_t i = 0; i < k.choices.size(); ++i)
    s += (i == 0 ? "" : i + 1 == k.choices.size() ? " or " : ", ") + ("\"" + k.choices[i] + "\"");
  return s;
}

// The node's value as the key's type, refused with the key's name unless it is what the key
// accepts.
KeyValue Convert(const std::string& file, const toml::node& n, const Key& k) {
  const auto refuse = [&]() {
    Fail(file, &n, k.path, "expected " + Expected(k) + ", got " + Show(n));
  };
  switch (k.type) {
    case KeyType::kNumber: {
      if (!n.is_number()) Fail(file, &n, k.path, "expected a number, got " + Show(n));
      const double v = *n.value<double>();
      if (!std::isfinite(v)) Fail(file, &n, k.path, "expected a finite number, got " + Show(n));
      if (!k.range.Contains(v)) refuse();
      return v;
    }
    case KeyType::kInteger: {
      if (!n.is_integer()) Fail(file, &n, k.path, "expected a whole number, got " + Show(n));
      const long v = static_cast<long>(*n.value<int64_t>());
      if (!k.range.Contains(static_cast<double>(v))) refuse();
      return v;
    }
    case KeyType::kBool:
      if (!n.is_boolean()) refuse();
      return *n.value<bool>();
    case KeyType::kString: {
      if (!n.is_string()) Fail(file, &n, k.path, "expected a string, got " + Show(n));
      const std::string v = *n.value<std::string>();
      if (!k.choices.empty() && std::find(k.choices.begin(), k.choices.end(), v) == k.choices.end())
        refuse();
      return v;
    }
  }
  return {};
}

// Reads one key from `table` (the element of an array of tables, or the root) into the case.
void ReadKey(const std::string& file, const toml::node& table, const Key& k,
             const std::string& path, Case& c, int element) {
  const Found f = Lookup(file, table, path);
  if (f.node == nullptr) {
    if (k.need == Need::kRequired || (k.need == Need::kWithTable && f.parent != nullptr))
      Fail(file, f.parent, k.path, "missing; expected " + Expected(k));
    return;
  }
  const KeyValue v = Convert(file, *f.node, k);
  try {
    k.set(c, element, v);
  } catch (const std::invalid_argument& e) {
    Fail(file, f.node, k.path, e.what());
  }
}

// Arrays of tables a case must have at least one of.
bool RequiredArray(const std::string& name) { return name == "phases" || name == "fill"; }

// Reads every key of the table, in its order: an array's keys element by element.
void ReadKeys(const std::string& file, const toml::table& root, Case& c) {
  const std::vector<Key>& keys = CaseKeys();
  for (size_t i = 0; i < keys.size();) {
    const std::string array = keys[i].array();
    if (array.empty()) {
      ReadKey(file, root, keys[i], keys[i].path, c, 0);
      ++i;
      continue;
    }
    size_t end = i;
    while (end < keys.size() && keys[end].array() == array) ++end;
    const toml::node* n = root.get(array);
    if (n == nullptr && RequiredArray(array))
      Fail(file, nullptr, array, "expected one or more [[" + array + "]] tables");
    if (n != nullptr) {
      if (!n->is_array_of_tables() || n->as_array()->empty())
        Fail(file, n, array, "expected one or more [[" + array + "]] tables");
      const toml::array& elements = *n->as_array();
      const int count = static_cast<int>(elements.size());
      ResizeArray(c.params, array, count);
      for (int e = 0; e < count; ++e)
        for (size_t k = i; k < end; ++k)
          ReadKey(file, *elements.get(e), keys[k], keys[k].path.substr(array.size() + 3), c, e);
    }
    i = end;
  }
}

const toml::node* At(const toml::table& root, const std::string& path) {
  return root.at_path(path).node();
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

// The box and its walls: sizes, layers, periodic axes.
void CheckBox(const std::string& file, const toml::table& root, const Params& p) {
  if (!(p.domain_max.x() > p.domain_min.x()))
    Fail(file, At(root, "domain.x_max"), "domain.x_max", "expected a value above domain.x_min");
  if (!(p.domain_max.y() > p.domain_min.y()))
    Fail(file, At(root, "domain.y_max"), "domain.y_max", "expected a value above domain.y_min");

  const double support = 2 * p.h();
  for (int s = 0; s < 4; ++s) {
    const WallSpec& w = p.walls[s];
    const std::string wall = std::string("walls.") + kSideNames[s];
    if (!w.present) continue;
    if (w.layers * p.dx < support * (1 - 1e-9)) {
      std::ostringstream o;
      o << w.layers << " layers are " << w.layers * p.dx
        << " m thick, thinner than the kernel support 2h = " << support << " m; expected at least "
        << static_cast<int>(std::ceil(support / p.dx - 1e-9));
      Fail(file, At(root, wall + ".layers"), wall + ".layers", o.str());
    }
    const int axis = (s == kLeft || s == kRight) ? 0 : 1;
    if (p.periodic[axis])
      Fail(file, At(root, wall), wall,
           std::string("a wall on a periodic axis (domain.periodic_") + (axis ? "y" : "x") +
               " = true)");
  }
  for (int axis = 0; axis < 2; ++axis) {
    const std::string periodic = axis ? "domain.periodic_y" : "domain.periodic_x";
    const double length = p.domain_max[axis] - p.domain_min[axis];
    if (p.periodic[axis] && length < 3 * support)
      Fail(file, At(root, periodic), periodic,
           "a periodic axis must be at least three kernel supports (" +
               std::to_string(3 * support) + " m) long");
    const double cells = length / p.dx;
    const std::string max = axis ? "domain.y_max" : "domain.x_max";
    if (std::abs(cells - std::round(cells)) > 1e-6)
      Fail(file, At(root, max), max,
           "the box must hold a whole number of particles.dx; it holds " + std::to_string(cells));
  }
}

// Keys that need others: a ramp's order, the force model's friction, buoyancy's closed box.
void CheckKeyPairs(const std::string& file, const toml::table& root, const Params& p) {
  if (p.GravityRamps() && p.gravity_ramp_end < p.gravity_ramp_start)
    Fail(file, At(root, "gravity.ramp_end"), "gravity.ramp_end",
         "expected a time at or after gravity.ramp_start (" + ShowNumber(p.gravity_ramp_start) +
             " s)");
  if (p.line_friction > 0 && p.contact_model != ContactModel::kForce)
    Fail(file, At(root, "surface.line_friction"), "surface.line_friction",
         "acts on contact lines moved by forces only: set surface.contact_model = \"force\" "
         "too");
  if (p.gravity_form == GravityForm::kBuoyancy)
    for (int s = 0; s < 4; ++s)
      if (p.SideOpen(s))
        Fail(file, At(root, "gravity.form"), "gravity.form",
             std::string("\"buoyancy\" needs a closed box, but the ") + kSideNames[s] +
                 " side is open (no wall, not periodic): a free surface needs \"full\"");
}

// Each fill region has the keys of its shape and lies in the box.
void CheckFills(const std::string& file, const toml::table& root, const Params& p) {
  const toml::array& fills = *root.get("fill")->as_array();
  for (size_t e = 0; e < p.fills.size(); ++e) {
    const toml::node& t = *fills.get(e);
    const FillRegion& r = p.fills[e];
    const auto require = [&](std::initializer_list<const char*> names, const char* shape) {
      for (const char* name : names)
        if (!t.as_table()->contains(name))
          Fail(file, &t, std::string("fill[].") + name,
               std::string("missing; expected a number (m) for a ") + shape);
    };
    if (r.shape == Shape::kRectangle) {
      require({"x_min", "x_max", "y_min", "y_max"}, "rectangle");
      if (!(r.max.x() > r.min.x() && r.max.y() > r.min.y()))
        Fail(file, &t, "fill[]", "expected x_max > x_min and y_max > y_min");
      CheckInside(file, &t, "fill[]", p, r.min, r.max);
    } else {
      require({"centre_x", "centre_y"}, r.shape == Shape::kCircle ? "circle" : "ellipse");
      if (r.shape == Shape::kCircle)
        require({"radius"}, "circle");
      else
        require({"radius_x", "radius_y"}, "ellipse");
      CheckInside(file, &t, "fill[]", p, r.centre - r.radii, r.centre + r.radii);
    }
  }
}

// What the diagnostics need of the case.
void CheckDiagnostics(const std::string& file, const toml::table& root, const Params& p) {
  if (p.diagnostics == DiagnosticsKind::kDrop && !p.walls[p.diagnostics_wall].present)
    Fail(file,
         At(root, "diagnostics.wall") ? At(root, "diagnostics.wall") : At(root, "diagnostics"),
         "diagnostics.wall",
         std::string("the drop's wall \"") + kSideNames[p.diagnostics_wall] +
             "\" is not in the case; expected a side with a [walls." +
             kSideNames[p.diagnostics_wall] + "] table");
  if (p.diagnostics == DiagnosticsKind::kMeniscus && At(root, "diagnostics.level") == nullptr)
    Fail(file, At(root, "diagnostics"), "diagnostics.level",
         "missing; expected a number (m) for a meniscus");
}

// The sound speed the case leaves out: 10 v_max, the paper's rule for about 1 % density
// variation.
void DefaultSoundSpeed(Params& p) {
  if (p.sound_speed == 0) {
    double length = p.domain_max.x() - p.domain_min.x();
    for (const FillRegion& r : p.fills)
      if (r.shape != Shape::kRectangle) length = std::min(length, r.radii.minCoeff());
    double v_max = std::sqrt(p.sigma / (p.MinRestDensity() * length));
    for (const ShearEvent& e : p.events) v_max = std::max(v_max, std::abs(e.peak_speed));
    p.sound_speed = 10 * v_max;
  }
}

// What one key cannot say alone: the box and its walls, the regions for their shapes, the
// defaults that follow from other keys.
void CheckTogether(const std::string& file, const toml::table& root, Params& p) {
  CheckBox(file, root, p);
  CheckKeyPairs(file, root, p);
  CheckFills(file, root, p);
  DefaultSoundSpeed(p);
  CheckDiagnostics(file, root, p);
}

// Each wall's hysteresis window: its own ends, else the surface's, else its static angle; refused
// unless receding <= contact angle <= advancing. Messages name the key that was given.
void CheckWindows(const std::string& file, const toml::table& root, Case& c) {
  for (int s = 0; s < 4; ++s) {
    WallSpec& w = c.params.walls[s];
    const std::string wall = std::string("walls.") + kSideNames[s];
    const auto key_of = [&](const std::string& name) {
      return At(root, wall + "." + name) ? wall + "." + name : "surface." + name;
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
      Fail(file, At(root, rec), rec,
           show(w.receding()) + " is above the advancing angle (" + adv + " = " +
               show(w.advancing()) + ")" + expected);
    const bool below = w.contact_angle_deg < w.receding();
    if (below || w.contact_angle_deg > w.advancing()) {
      // Blame the end that was given; with neither given the window is the angle itself.
      const std::string key = below ? rec : adv;
      Fail(file, At(root, key), key,
           "the contact angle (" + angle + " = " + show(w.contact_angle_deg) + ") lies outside " +
               window + expected);
    }
  }
}

// Refuses, before anything is allocated, a case that would not fit the memory limit.
void CheckResources(const std::string& file, const toml::node* limit_node, const Case& c) {
  const CaseEstimate e = EstimateCase(c);
  if (e.bytes <= c.memory_limit_bytes) return;
  std::ostringstream o;
  o.precision(3);
  o << "particles.dx = " << c.params.dx << " m gives up to " << e.fluid_sites << " fluid and "
    << e.wall << " wall particles, about " << e.bytes / 1e9 << " GB, over the limit of "
    << c.memory_limit_bytes / 1e9 << " GB" << (limit_node ? "" : " (half this machine's memory)")
    << "; raise limits.memory_gb if that is meant";
  throw InputError(Where(file, limit_node) + ": " + o.str());
}

}  // namespace

Case LoadCase(const std::string& path, const std::vector<std::string>& overrides) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such case file");
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path))
    throw InputError(path + ": cannot read the case file");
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
    throw InputError(o.str());
  }
  g_set_sources.clear();
  for (const std::string& o : overrides) ApplyOverride(root, o);
  CheckKnownKeys(path, root, "");
  Case c;
  c.path = path;
  c.name = std::filesystem::path(path).stem().string();
  c.memory_limit_bytes = DefaultMemoryLimit();
  ReadKeys(path, root, c);
  CheckTogether(path, root, c.params);
  CheckWindows(path, root, c);
  CheckResources(path, At(root, "limits.memory_gb"), c);
  return c;
}

void CheckOutputInterval(const std::string& what, double interval, const StepLimits& first) {
  if (interval >= first.Min()) return;
  std::ostringstream o;
  o.precision(3);
  o << what << ": " << interval << " s is shorter than the first time step, " << first.Min()
    << " s (the " << first.Limiting() << " limit): every step would be cut to land on an output; "
    << "expected at least " << first.Min() << " s";
  throw InputError(o.str());
}

}  // namespace droplab
