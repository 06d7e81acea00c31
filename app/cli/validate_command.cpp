#include "app/cli/validate_command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/case/input_error.h"
#include "app/case/validation_runs.h"

namespace droplab {

namespace {

std::string Joined(const std::vector<std::string>& words, const char* between) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : between) + w;
  return s;
}

void PrintList(const std::vector<const ValidationRun*>& runs) {
  std::printf("| run | case | starts from | --set | compared | why |\n");
  std::printf("| --- | --- | --- | --- | --- | --- |\n");
  for (const ValidationRun* r : runs)
    std::printf("| %s | %s | %s | %s | %s | %s |\n", r->name.c_str(), r->case_name.c_str(),
                r->restart_from.c_str(), Joined(r->overrides, " ").c_str(),
                Joined(r->compared, ", ").c_str(), r->why.c_str());
}

}  // namespace

int Validate(const ValidateOptions& o) {
  const std::string& cases = o.cases;
  const std::string& out = o.out;
  const int threads = o.threads;
  std::vector<const ValidationRun*> chosen;
  try {
    for (const std::string& name : o.names) chosen.push_back(&FindValidationRun(cases, name));
    if (chosen.empty())
      for (const ValidationRun& r : ValidationRuns(cases)) chosen.push_back(&r);
  } catch (const InputError& e) {
    std::fprintf(stderr, "droplab validate: %s\n", e.what());
    return 1;
  }
  if (o.list) {
    PrintList(chosen);
    return 0;
  }

  std::string accuracy =
      "| run | quantity | measured | reference | error |\n| --- | --- | --- | --- | --- |\n";
  std::string timing =
      "| run | particles | steps | wall time (s) | particle-steps/s | threads |\n"
      "| --- | --- | --- | --- | --- | --- |\n";
  int worst = 0;
  for (const ValidationRun* run : chosen) {
    std::fprintf(stderr, "validate: %s ...\n", run->name.c_str());
    RunSummary s;
    ValidationRun changed = *run;
    changed.overrides.insert(changed.overrides.end(), o.overrides.begin(), o.overrides.end());
    const int code = RunValidation(changed, cases, out + "/" + run->name, threads, s);
    if (code == ExitCode(RunStatus::kInterrupted)) {
      // Ctrl-C stops the whole validation, not only the run in hand.
      accuracy += "| " + run->name + " | (" + s.message + ") | | | |\n";
      worst = code;
      break;
    }
    if (code != 0) {
      worst = code;
      accuracy += "| " + run->name + " | (run failed: " + s.message + ") | | | |\n";
      continue;
    }
    char row[256];
    for (const std::string& q : run->compared) {
      const double m = Measured(s, q), ref = s.reference.Get(q);
      const DiagnosticUnit unit = UnitOf(q);
      // A level that left the field of view (water at the lid) must not pass unseen.
      const double undefined = s.equilibrium.undefined.Get(q);
      char note[64] = "";
      if (undefined > 0)
        std::snprintf(note, sizeof note, " (undefined in %.0f of %d rows)", undefined,
                      s.equilibrium.rows);
      // Against a reference of 0 (a drop at rest has no speed) the error is the value itself.
      // Angles as a difference in degrees, the unit their targets are stated in.
      char error[64];
      if (std::isnan(ref))  // measured for the record, with nothing to compare it with
        std::snprintf(error, sizeof error, "(no reference)");
      else if (ref == 0)
        std::snprintf(error, sizeof error, "%+.3g %s", (m - ref) * unit.scale, unit.unit);
      else if (std::string(unit.unit) == "deg")
        std::snprintf(error, sizeof error, "%+.2f deg", (m - ref) * unit.scale);
      else
        std::snprintf(error, sizeof error, "%+.1f %%", 100 * (m - ref) / std::abs(ref));
      char shown_ref[32] = "";
      if (!std::isnan(ref)) std::snprintf(shown_ref, sizeof shown_ref, "%.4g", ref * unit.scale);
      std::snprintf(row, sizeof row, "| %s | %s (%s) | %.4g%s | %s | %s |\n", run->name.c_str(),
                    q.c_str(), unit.unit, m * unit.scale, note, shown_ref, error);
      accuracy += row;
    }
    int particles = 0;
    for (const auto& [name, n] : s.particles) particles += n;
    std::snprintf(row, sizeof row, "| %s | %d | %lld | %.1f | %.3g | %d |\n", run->name.c_str(),
                  particles, s.steps, s.wall_time, s.particle_steps_per_second, s.threads);
    timing += row;
  }
  std::printf("%s\n%s", accuracy.c_str(), timing.c_str());
  return worst;
}

}  // namespace droplab
