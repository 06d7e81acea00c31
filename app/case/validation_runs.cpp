#include "app/case/validation_runs.h"

#include <toml++/toml.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/case/input_error.h"
#include "app/case/run_case.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

// Reads one file of cases/validation/ into `runs`, after the families before it.
class FamilyReader {
 public:
  FamilyReader(std::string cases_dir, std::vector<ValidationRun>& runs)
      : cases_dir_(std::move(cases_dir)), runs_(runs) {}

  void Read(const std::string& path) {
    file_ = path;
    const toml::table root = Parse(path);
    for (const auto& [key, node] : root)
      if (key.str() != "run") Fail(&node, std::string(key.str()), "unknown key (expected [[run]])");
    const toml::node* list = root.get("run");
    if (list == nullptr || !list->is_array_of_tables())
      Fail(list, "run", "expected one or more [[run]] tables");
    for (const toml::node& entry : *list->as_array()) {
      const toml::table& t = *entry.as_table();
      if (t.contains("variant"))
        ReadVariant(t);
      else
        ReadRun(t);
    }
  }

  static toml::table Parse(const std::string& path) {
    try {
      return toml::parse_file(path);
    } catch (const toml::parse_error& e) {
      std::ostringstream o;
      o << path << ":" << e.source().begin.line << ":" << e.source().begin.column
        << ": not valid TOML: " << e.description();
      throw InputError(o.str());
    }
  }

 private:
  [[noreturn]] void Fail(const toml::node* n, const std::string& key, const std::string& what) {
    std::ostringstream o;
    o << file_;
    if (n != nullptr && n->source().begin.line > 0) o << ":" << n->source().begin.line;
    throw InputError(o.str() + ": " + key + ": " + what);
  }

  void CheckKeys(const toml::table& t, const std::set<std::string>& allowed, const char* what) {
    for (const auto& [key, node] : t)
      if (!allowed.count(std::string(key.str())))
        Fail(&node, std::string(key.str()), std::string("unknown key of ") + what);
  }

  std::string String(const toml::table& t, const char* key, bool required) {
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      if (required) Fail(&t, key, "missing (expected a string)");
      return {};
    }
    if (!n->is_string() || n->as_string()->get().empty())
      Fail(n, key, "expected a non-empty string");
    return n->as_string()->get();
  }

  std::vector<std::string> Strings(const toml::table& t, const char* key, bool required) {
    const toml::node* n = t.get(key);
    std::vector<std::string> out;
    if (n == nullptr) {
      if (required) Fail(&t, key, "missing (expected an array of strings)");
      return out;
    }
    if (!n->is_array()) Fail(n, key, "expected an array of strings");
    for (const toml::node& e : *n->as_array()) {
      if (!e.is_string() || e.as_string()->get().empty())
        Fail(&e, key, "expected an array of non-empty strings");
      out.push_back(e.as_string()->get());
    }
    if (required && out.empty()) Fail(n, key, "expected at least one string");
    return out;
  }

  // quantity = error, each a quantity the run compares.
  std::vector<Pin> Pins(const toml::node& n, const std::string& key,
                        const std::vector<std::string>& compared) {
    if (!n.is_table()) Fail(&n, key, "expected a table of quantity = measured error");
    std::vector<Pin> pins;
    for (const auto& [q, v] : *n.as_table()) {
      const std::string quantity(q.str());
      if (!v.is_number()) Fail(&v, key + "." + quantity, "expected a number (the measured error)");
      bool known = false;
      for (const std::string& c : compared) known = known || c == quantity;
      if (!known) Fail(&v, key + "." + quantity, "not among the quantities the run compares");
      pins.push_back({quantity, v.value<double>().value()});
    }
    return pins;
  }

  const ValidationRun* Find(const std::string& name) const {
    for (const ValidationRun& r : runs_)
      if (r.name == name) return &r;
    return nullptr;
  }

  void Add(const toml::table& t, ValidationRun run) {
    if (run.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                   "0123456789_.-") != std::string::npos)
      Fail(&t, "name",
           "\"" + run.name + "\": expected letters, digits, '_', '.' or '-' (it names a folder)");
    if (Find(run.name) != nullptr) Fail(&t, "name", "\"" + run.name + "\" is declared twice");
    if (!run.restart_from.empty() && Find(run.restart_from) == nullptr)
      Fail(&t, "start",
           run.name + " starts from \"" + run.restart_from +
               "\", which is not a run declared before it");
    runs_.push_back(std::move(run));
  }

  void ReadRun(const toml::table& t) {
    CheckKeys(t, {"name", "case", "start", "set", "compare", "why", "pins"}, "a [[run]]");
    ValidationRun run;
    run.name = String(t, "name", true);
    run.case_name = String(t, "case", true);
    if (!fs::is_regular_file(cases_dir_ + "/" + run.case_name + ".toml"))
      Fail(t.get("case"), "case", "no case file " + cases_dir_ + "/" + run.case_name + ".toml");
    run.restart_from = String(t, "start", false);
    run.overrides = Strings(t, "set", false);
    run.compared = Strings(t, "compare", true);
    run.why = String(t, "why", true);
    if (const toml::node* p = t.get("pins")) run.pins = Pins(*p, "pins", run.compared);
    Add(t, std::move(run));
  }

  // A variant of runs declared before: each with `set` added, named with the suffix (or `name`,
  // for a variant of one run), starting from its start's own variant.
  void ReadVariant(const toml::table& t) {
    CheckKeys(t, {"variant", "of", "name", "set", "why", "pins"}, "a variant [[run]]");
    const std::string suffix = String(t, "variant", true);
    const std::vector<std::string> of = Strings(t, "of", true);
    const std::string name = String(t, "name", false);
    if (!name.empty() && of.size() != 1)
      Fail(t.get("name"), "name", "only a variant of one run can be named");
    const std::vector<std::string> set = Strings(t, "set", true);
    const std::string why = String(t, "why", true);
    const toml::node* pins = t.get("pins");
    if (pins != nullptr && !pins->is_table())
      Fail(pins, "pins", "expected a table of run name = { quantity = measured error }");
    std::set<std::string> made;
    for (const std::string& base_name : of) {
      const ValidationRun* base = Find(base_name);
      if (base == nullptr)
        Fail(t.get("of"), "of", "\"" + base_name + "\" is not a run declared before it");
      ValidationRun run = *base;
      run.name = name.empty() ? run.name + suffix : name;
      run.overrides.insert(run.overrides.end(), set.begin(), set.end());
      run.why += "; " + why;
      if (!run.restart_from.empty()) run.restart_from += suffix;
      run.pins.clear();
      if (pins != nullptr)
        if (const toml::node* p = pins->as_table()->get(run.name))
          run.pins = Pins(*p, "pins." + run.name, run.compared);
      made.insert(run.name);
      Add(t, std::move(run));
    }
    if (pins != nullptr)
      for (const auto& [key, node] : *pins->as_table())
        if (!made.count(std::string(key.str())))
          Fail(&node, "pins." + std::string(key.str()), "not a run this variant makes");
  }

  std::string cases_dir_, file_;
  std::vector<ValidationRun>& runs_;
};

std::vector<ValidationRun> LoadValidationRuns(const std::string& cases_dir) {
  const std::string folder = cases_dir + "/validation", index = folder + "/index.toml";
  if (!fs::is_regular_file(index))
    throw InputError(index + ": cannot read the validation runs' index");
  const toml::table root = FamilyReader::Parse(index);
  const toml::node* families = root.get("families");
  if (families == nullptr || !families->is_array() || families->as_array()->empty())
    throw InputError(index + ": families: expected an array of file names (without .toml)");
  std::vector<ValidationRun> runs;
  std::set<std::string> listed = {"index"};
  FamilyReader reader(cases_dir, runs);
  for (const toml::node& f : *families->as_array()) {
    if (!f.is_string())
      throw InputError(index + ":" + std::to_string(f.source().begin.line) +
                       ": families: expected an array of file names (without .toml)");
    const std::string family = f.as_string()->get();
    listed.insert(family);
    const std::string path = folder + "/" + family + ".toml";
    if (!fs::is_regular_file(path))
      throw InputError(index + ":" + std::to_string(f.source().begin.line) +
                       ": families: no file " + path);
    reader.Read(path);
  }
  // A file left out of the index would be silently ignored.
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".toml" && !listed.count(e.path().stem().string()))
      throw InputError(e.path().string() + ": not listed in " + index + " (families)");
  return runs;
}

}  // namespace

const std::vector<ValidationRun>& ValidationRuns(const std::string& cases_dir) {
  static std::mutex mutex;
  static std::map<std::string, std::vector<ValidationRun>> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto it = loaded.find(cases_dir);
  if (it != loaded.end()) return it->second;
  return loaded.emplace(cases_dir, LoadValidationRuns(cases_dir)).first->second;
}

const ValidationRun& FindValidationRun(const std::string& cases_dir, const std::string& name) {
  for (const ValidationRun& r : ValidationRuns(cases_dir))
    if (r.name == name) return r;
  throw InputError("no validation run named " + name + " in " + cases_dir +
                   "/validation (droplab validate --list lists them)");
}

int RunValidation(const ValidationRun& run, const std::string& cases_dir,
                  const std::string& out_dir, int threads, RunSummary& summary, Series* series) {
  RunOptions opt;
  if (!run.restart_from.empty()) {
    RunSummary start;
    const std::string start_dir = out_dir + "/start";
    const int code = RunValidation(FindValidationRun(cases_dir, run.restart_from), cases_dir,
                                   start_dir, threads, start);
    if (code != 0) {
      summary = start;
      return code;
    }
    opt.restart = start_dir + "/state.csv";
  }
  opt.case_path = cases_dir + "/" + run.case_name + ".toml";
  opt.overrides = run.overrides;
  opt.out_dir = out_dir;
  opt.threads = threads;
  opt.progress = false;
  return RunCase(opt, &summary, series);
}

}  // namespace droplab
