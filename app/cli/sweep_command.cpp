#include "app/cli/sweep_command.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "app/case/case_file.h"
#include "app/case/input_error.h"
#include "app/case/outputs.h"
#include "app/case/run_driver.h"
#include "app/case/summary_file.h"
#include "app/case/sweep_plan.h"

extern char** environ;

namespace droplab {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_stop = 0;
void OnStop(int) { g_stop = 1; }

// The plan of a sweep, DIR/sweep_runs.csv: a header of the swept keys, then one row of values a
// run. `--collect` rebuilds the runs' folder names from it (sweep_plan.h).
constexpr const char* kPlanFile = "sweep_runs.csv";

std::string Absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

std::string SelfPath() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the droplab program: " + ec.message());
  return self.string();
}

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / program;
    if (access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

bool Done(const std::string& run_dir) {
  const std::string summary = run_dir + "/summary.json";
  if (!fs::exists(summary)) return false;
  try {
    return ReadSummaryFile(summary).status == "done";
  } catch (const InputError&) {
    return false;
  }
}

// The runs (by index) whose summary does not say done: what a sweep started again still runs.
std::vector<size_t> NotDone(const std::string& dir, const std::vector<SweepRun>& runs) {
  std::vector<size_t> todo;
  for (size_t k = 0; k < runs.size(); ++k)
    if (!Done(dir + "/" + runs[k].name)) todo.push_back(k);
  return todo;
}

void WritePlan(const std::string& dir, const std::vector<SweepAxis>& axes,
               const std::vector<SweepRun>& runs) {
  std::string text;
  for (size_t a = 0; a < axes.size(); ++a) text += (a ? "," : "") + axes[a].key;
  text += "\n";
  for (const SweepRun& r : runs) {
    for (size_t a = 0; a < r.values.size(); ++a) text += (a ? "," : "") + r.values[a];
    text += "\n";
  }
  WriteFileAtomically(dir + "/" + kPlanFile, text);
}

std::vector<SweepAxis> ReadPlan(const std::string& dir, std::vector<SweepRun>& runs) {
  const std::string path = dir + "/" + kPlanFile;
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the sweep's plan (is " + dir + " a sweep?)");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> keys = SplitCsvLine(line);
  std::vector<SweepAxis> axes;
  for (const std::string& key : keys) axes.push_back({key, {}});
  if (axes.empty()) throw InputError(path + ":1: expected the swept keys");
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    const std::vector<std::string> values = SplitCsvLine(line);
    if (values.size() != axes.size())
      throw InputError(path + ":" + std::to_string(row) + ": expected " +
                       std::to_string(axes.size()) + " values");
    runs.push_back(RunOf(keys, values));
  }
  return axes;
}

std::string Cell(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

struct Tally {
  int done = 0, missing = 0, other = 0;
};

// DIR/sweep.csv from the plan and each run's summary.json: the swept values, status ("missing"
// for a run that has not written its summary), wall time, and for each quantity of the summaries
// the measured value (over_run, else the equilibrium mean) with, where the run has one, its
// reference and the error (measured - reference).
Tally WriteSweepCsv(const std::string& dir) {
  std::vector<SweepRun> runs;
  const std::vector<SweepAxis> axes = ReadPlan(dir, runs);
  std::vector<std::optional<SummaryFile>> summaries;
  std::vector<std::string> quantities, referenced;
  const auto add = [](std::vector<std::string>& list, const std::string& q) {
    if (std::find(list.begin(), list.end(), q) == list.end()) list.push_back(q);
  };
  for (const SweepRun& r : runs) {
    const std::string path = dir + "/" + r.name + "/summary.json";
    if (!fs::exists(path)) {
      summaries.emplace_back();
      continue;
    }
    SummaryFile s = ReadSummaryFile(path);
    for (const char* object : {"equilibrium", "over_run"})
      if (s.objects.count(object))
        for (const auto& [q, v] : s.objects.at(object)) add(quantities, q);
    if (s.objects.count("reference"))
      for (const auto& [q, v] : s.objects.at("reference")) add(referenced, q);
    summaries.push_back(std::move(s));
  }
  std::string text;
  for (const SweepAxis& a : axes) text += a.key + ",";
  text += "status,wall_time";
  for (const std::string& q : quantities) {
    text += "," + q;
    if (std::count(referenced.begin(), referenced.end(), q))
      text += "," + q + "_reference," + q + "_error";
  }
  text += "\n";
  Tally tally;
  for (size_t k = 0; k < runs.size(); ++k) {
    for (const std::string& v : runs[k].values) text += v + ",";
    const std::optional<SummaryFile>& s = summaries[k];
    if (!s) {
      ++tally.missing;
      text += "missing,";
    } else {
      (s->status == "done" ? tally.done : tally.other) += 1;
      text += s->status + "," + Cell(s->wall_time);
    }
    // An empty cell where the run has not written its summary.
    const auto cell = [&](double v) {
      text += ',';
      if (s) text += Cell(v);
    };
    for (const std::string& q : quantities) {
      const double m = s ? s->Measured(q) : NAN;
      cell(m);
      if (std::count(referenced.begin(), referenced.end(), q)) {
        const double ref = s ? s->Get("reference", q) : NAN;
        cell(ref);
        cell(m - ref);
      }
    }
    text += "\n";
  }
  WriteFileAtomically(dir + "/sweep.csv", text);
  return tally;
}

// The command line of one run, as `droplab run` takes it.
std::vector<std::string> RunArgs(const std::string& self, const std::string& case_path,
                                 const SweepRun& r, const std::string& run_dir,
                                 const std::string& threads) {
  std::vector<std::string> args = {self, "run", case_path};
  for (const std::string& o : r.overrides) args.insert(args.end(), {"--set", o});
  args.insert(args.end(), {"--out", run_dir, "--quiet", "--threads", threads});
  return args;
}

pid_t Spawn(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // A group of its own: a Ctrl-C at the terminal reaches this process alone, which passes one
  // SIGINT on to each run (a second would kill it before it writes its files).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, argv[0], &files, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&files);
  if (err != 0) throw std::runtime_error(args[0] + ": cannot start: " + std::strerror(err));
  return pid;
}

std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

int RunHere(const SweepOptions& o, const std::string& case_path, const std::string& dir,
            const std::vector<SweepRun>& runs) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = o.threads > 0 ? o.threads : std::max(1, cores / o.jobs);
  const std::string self = SelfPath();
  const std::vector<size_t> todo = NotDone(dir, runs);
  std::fprintf(stderr, "sweep: %zu runs, %zu done already; %d at a time, %d thread%s each\n",
               runs.size(), runs.size() - todo.size(), o.jobs, threads, threads > 1 ? "s" : "");

  struct sigaction stop {
  }, old_int{}, old_term{};
  stop.sa_handler = OnStop;  // no SA_RESTART: waitpid returns to look at g_stop
  sigemptyset(&stop.sa_mask);
  g_stop = 0;
  sigaction(SIGINT, &stop, &old_int);
  sigaction(SIGTERM, &stop, &old_term);

  std::map<pid_t, std::pair<size_t, std::chrono::steady_clock::time_point>> running;
  size_t next = 0, finished = 0;
  bool failed = false, forwarded = false;
  while (next < todo.size() || !running.empty()) {
    while (!g_stop && next < todo.size() && static_cast<int>(running.size()) < o.jobs) {
      const SweepRun& r = runs[todo[next++]];
      const std::string run_dir = dir + "/" + r.name;
      fs::create_directories(run_dir);
      running[Spawn(RunArgs(self, case_path, r, run_dir, std::to_string(threads)),
                    run_dir + "/log.txt")] = {&r - runs.data(), std::chrono::steady_clock::now()};
    }
    if (g_stop && !forwarded) {
      // Each run stops at its next step and writes its files (Spawn: they do not see the
      // terminal's Ctrl-C themselves).
      for (const auto& [pid, run] : running) kill(pid, SIGINT);
      forwarded = true;
      std::fprintf(stderr, "sweep: stopping; waiting for %zu running runs to write their files\n",
                   running.size());
    }
    if (running.empty()) break;
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, 0);
    if (pid < 0) continue;  // EINTR: look at g_stop
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepRun& r = runs[it->second.first];
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    running.erase(it);
    ++finished;
    const int code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    if (code == 0) {
      std::fprintf(stderr, "sweep: [%zu/%zu] %s: done in %.1f s\n", finished, todo.size(),
                   r.name.c_str(), seconds);
    } else {
      if (code != ExitCode(RunStatus::kInterrupted)) failed = true;
      std::fprintf(stderr, "sweep: [%zu/%zu] %s: %s (exit %d): %s\n", finished, todo.size(),
                   r.name.c_str(),
                   code == ExitCode(RunStatus::kInterrupted) ? "interrupted" : "failed", code,
                   LastLine(dir + "/" + r.name + "/log.txt").c_str());
    }
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  const Tally tally = WriteSweepCsv(dir);
  std::fprintf(stderr, "sweep: %d of %zu runs done\n", tally.done, runs.size());
  std::printf("%s/sweep.csv\n", dir.c_str());
  if (g_stop) return ExitCode(RunStatus::kInterrupted);
  return failed ? ExitCode(RunStatus::kBlewUp) : 0;
}

// Writes DIR/sweep.sbatch, a job array of the runs not done yet, and submits it.
int SubmitToSlurm(const SweepOptions& o, const std::string& sbatch, const std::string& case_path,
                  const std::string& dir, const std::vector<SweepRun>& runs) {
  const int threads = o.threads > 0 ? o.threads : 1;
  const std::string self = SelfPath();
  const std::vector<size_t> todo = NotDone(dir, runs);
  if (todo.empty()) {
    WriteSweepCsv(dir);
    std::fprintf(stderr, "sweep: all %zu runs are done already; nothing submitted\n", runs.size());
    std::printf("%s/sweep.csv\n", dir.c_str());
    return 0;
  }
  fs::create_directories(dir + "/slurm");
  std::string indices;
  for (size_t k : todo) {
    if (!indices.empty()) indices += ',';
    indices += std::to_string(k);
  }
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by droplab sweep --slurm: one array task a run of " << dir << "/" << kPlanFile
    << ".\n"
    << "#SBATCH --job-name=droplab-sweep\n"
    << "#SBATCH --array=" << indices << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << threads << "\n"
    << "#SBATCH --output=" << dir << "/slurm/%a.out\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.time_limit.empty()) s << "#SBATCH --time=" << o.time_limit << "\n";
  s << "set -e\ncase \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (size_t k : todo) {
    const SweepRun& r = runs[k];
    s << "  " << k << ")";
    for (const std::string& a :
         RunArgs(self, case_path, r, dir + "/" + r.name, std::to_string(threads)))
      s << " '" << a << "'";
    s << " ;;\n";
  }
  s << "  *) echo \"no run $SLURM_ARRAY_TASK_ID\" >&2; exit 1 ;;\nesac\n";
  const std::string script = dir + "/sweep.sbatch";
  WriteFileAtomically(script, s.str());
  WriteSweepCsv(dir);  // every run "missing" or done, until --collect

  const std::string command = "'" + sbatch + "' --parsable '" + script + "'";
  std::FILE* p = popen(command.c_str(), "r");
  if (!p) throw std::runtime_error("cannot start sbatch");
  char buf[256] = {0};
  const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
  const int status = pclose(p);
  if (!got || status != 0) {
    std::fprintf(stderr, "droplab: sbatch refused %s (exit %d)\n", script.c_str(),
                 WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    return kExitError;
  }
  std::string job = buf;
  job = job.substr(0, job.find_first_of(";\n"));
  std::fprintf(stderr,
               "sweep: submitted job array %s, %zu tasks of %d thread%s; when they are done, "
               "droplab sweep --collect %s builds %s/sweep.csv\n",
               job.c_str(), todo.size(), threads, threads > 1 ? "s" : "", dir.c_str(), dir.c_str());
  std::printf("%s\n", job.c_str());
  return 0;
}

}  // namespace

int Sweep(const SweepOptions& o) {
  try {
    if (!o.collect.empty()) {
      if (!o.case_path.empty() || !o.sets.empty())
        throw InputError("--collect DIR takes no CASE or --set: the sweep's plan is in DIR");
      const std::string dir = Absolute(o.collect);
      const Tally t = WriteSweepCsv(dir);
      std::fprintf(stderr, "sweep: %d done, %d other, %d missing\n", t.done, t.other, t.missing);
      std::printf("%s/sweep.csv\n", dir.c_str());
      return t.missing + t.other == 0 ? 0 : ExitCode(RunStatus::kBlewUp);
    }
    if (o.case_path.empty()) throw InputError("expected a CASE (or --collect DIR)");
    if (o.sets.empty()) throw InputError("expected at least one --set KEY=LIST to sweep");
    std::string sbatch;
    if (o.slurm) {
      sbatch = FindOnPath("sbatch");
      if (sbatch.empty())
        throw InputError(
            "--slurm: no sbatch on PATH (is Slurm installed here? without it, "
            "drop --slurm to run the sweep on this machine)");
    }
    std::vector<SweepAxis> axes;
    for (const std::string& s : o.sets) axes.push_back(ParseSweepSet(s));
    for (size_t a = 0; a < axes.size(); ++a)
      for (size_t b = 0; b < a; ++b)
        if (axes[a].key == axes[b].key)
          throw InputError("--set " + axes[a].key + ": given twice; put its values in one list");
    const std::vector<SweepRun> runs = ExpandSweep(axes);
    // Every run's case is loaded before the first starts: a bad key or value stops it here.
    std::string name;
    for (const SweepRun& r : runs) {
      try {
        name = LoadCase(o.case_path, r.overrides).name;
      } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + " (in the run " + r.name + ")");
      }
    }
    const std::string dir = Absolute(o.out.empty() ? "out/sweep-" + name : o.out);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir + ": cannot create the sweep's folder: " + ec.message());
    if (access(dir.c_str(), W_OK) != 0)
      throw InputError(dir + ": cannot write in the sweep's folder: " + std::strerror(errno));
    WritePlan(dir, axes, runs);
    const std::string case_path = Absolute(o.case_path);
    return o.slurm ? SubmitToSlurm(o, sbatch, case_path, dir, runs)
                   : RunHere(o, case_path, dir, runs);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    return kExitError;
  }
}

}  // namespace droplab
