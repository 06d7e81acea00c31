#include "app/case/parameter_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "engine/solver.h"

namespace droplab {

bool Range::Contains(double v) const {
  return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
}

bool Range::Bounded() const { return std::isfinite(min) || std::isfinite(max); }

std::string Range::Text(const std::string& noun) const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (!lo && !hi) return "a " + noun;
  if (lo && !hi) {
    if (min == 0 && min_open) return "a positive " + noun;
    return "a " + noun + (min_open ? " > " : " >= ") + ShowNumber(min);
  }
  if (!lo) return "a " + noun + (max_open ? " < " : " <= ") + ShowNumber(max);
  return "a " + noun + " in " + (min_open ? "(" : "[") + ShowNumber(min) + ", " + ShowNumber(max) +
         (max_open ? ")" : "]");
}

Range Positive() { return Range{0, std::numeric_limits<double>::infinity(), true, false}; }
Range AtLeast(double min) {
  return Range{min, std::numeric_limits<double>::infinity(), false, false};
}
Range Open(double min, double max) { return Range{min, max, true, true}; }
Range Closed(double min, double max) { return Range{min, max, false, false}; }

std::string Key::array() const {
  const size_t at = path.find("[]");
  return at == std::string::npos ? "" : path.substr(0, at);
}

std::string ShowNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

int ArraySize(const Params& p, const std::string& array) {
  if (array == "phases") return static_cast<int>(p.phases.size());
  if (array == "fill") return static_cast<int>(p.fills.size());
  if (array == "events") return static_cast<int>(p.events.size());
  return 0;
}

void ResizeArray(Params& p, const std::string& array, int count) {
  if (array == "phases") p.phases.resize(count);
  if (array == "fill") p.fills.resize(count);
  if (array == "events") p.events.resize(count);
}

std::string ShowValue(const KeyValue& v) {
  if (const double* d = std::get_if<double>(&v)) return ShowNumber(*d);
  if (const long* l = std::get_if<long>(&v)) return std::to_string(*l);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return "\"" + std::get<std::string>(v) + "\"";
}

std::string Key::DefaultText() const {
  if (!default_text.empty()) return default_text;
  if (need == Need::kRequired) return "required";
  if (need == Need::kWithTable) return "required in [" + path.substr(0, path.rfind('.')) + "]";
  // What a Case holds before the key is read: Params' own defaults, declared in engine/params.h.
  Case c;
  if (!array().empty()) ResizeArray(c.params, array(), 1);
  return ShowValue(get(c, 0));
}

const Key* FindKey(const std::string& path) {
  for (const Key& k : CaseKeys())
    if (k.path == path) return &k;
  return nullptr;
}

std::optional<KeyValue> ValueAt(const Case& c, const std::string& dotted) {
  // "events.0.peak_speed" is key "events[].peak_speed", element 0.
  std::string path;
  int element = 0;
  std::istringstream in(dotted);
  for (std::string part; std::getline(in, part, '.');) {
    if (!part.empty() &&
        std::all_of(part.begin(), part.end(), [](unsigned char ch) { return std::isdigit(ch); })) {
      if (path.empty() || part.size() > 6) return std::nullopt;
      element = std::stoi(part);
      path += "[]";
      continue;
    }
    path += (path.empty() ? "" : ".") + part;
  }
  const Key* k = FindKey(path);
  if (k == nullptr) return std::nullopt;
  if (!k->array().empty() && element >= ArraySize(c.params, k->array())) return std::nullopt;
  return k->get(c, element);
}

std::optional<double> NumberAt(const Case& c, const std::string& dotted) {
  const std::optional<KeyValue> v = ValueAt(c, dotted);
  if (!v || !std::holds_alternative<double>(*v)) return std::nullopt;
  return std::get<double>(*v);
}

void ApplyLive(Solver& solver, const Key& key, double value) {
  Params next = solver.params();
  key.live(next, value);
  solver.SetParams(next);
}

const char* KeyTypeName(KeyType t) {
  static const char* kTypeNames[] = {"number", "integer", "boolean", "string"};
  return kTypeNames[static_cast<int>(t)];
}

std::string Key::AcceptsText() const {
  std::string accepts;
  if (type == KeyType::kInteger)
    accepts = range.Text("whole number");
  else if (type == KeyType::kNumber && range.Bounded())
    accepts = range.Text();
  for (const std::string& c : choices) accepts += (accepts.empty() ? "" : ", ") + ("\"" + c + "\"");
  return accepts;
}

std::string CaseKeysMarkdown() {
  std::ostringstream out;
  out << "| key | type | unit | default | accepts | meaning |\n"
         "| --- | --- | --- | --- | --- | --- |\n";
  for (const Key& k : CaseKeys())
    out << "| `" << k.path << "` | " << KeyTypeName(k.type) << " | " << k.unit << " | "
        << k.DefaultText() << " | " << k.AcceptsText() << " | " << k.meaning << " |\n";
  return out.str();
}

}  // namespace droplab
