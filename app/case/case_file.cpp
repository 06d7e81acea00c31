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
#include "app/case/key_rules.h"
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

// The rules between keys (key_rules.h) asked of a parsed file.
class TomlRules : public RuleContext {
 public:
  TomlRules(const std::string& file, const toml::table& root) : file_(file), root_(root) {}
  bool Written(const std::string& path) const override { return At(root_, path) != nullptr; }
  [[noreturn]] void Fail(const std::string& at, const std::string& key,
                         const std::string& what) const override {
    // The nearest enclosing table that is written: "fill[0].x_min", "fill[0]", "fill".
    std::string path = at;
    const toml::node* n = At(root_, path);
    while (n == nullptr && !path.empty()) {
      const size_t cut = path.find_last_of(".[");
      path = cut == std::string::npos ? "" : path.substr(0, cut);
      if (!path.empty()) n = At(root_, path);
    }
    throw InputError(Where(file_, n) + ": " + (key.empty() ? "" : key + ": ") + what);
  }

 private:
  const std::string& file_;
  const toml::table& root_;
};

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
  const TomlRules rules(path, root);
  for (const KeyRule& rule : KeyRules()) rule.check(c, rules);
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
