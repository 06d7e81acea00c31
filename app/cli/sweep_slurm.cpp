#include "app/cli/sweep_slurm.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "app/case/input_error.h"
#include "app/case/outputs.h"
#include "app/case/run_driver.h"
#include "app/cli/shell_words.h"
#include "app/cli/sweep_collect.h"
#include "app/cli/sweep_local.h"

extern char** environ;

namespace droplab {

namespace fs = std::filesystem;

namespace {

// Runs `argv` (no shell between: no word of it is read as shell syntax) and returns its exit
// status (-1 when it did not exit) and the first line it wrote to stdout.
int RunForFirstLine(std::vector<std::string> argv, std::string& line) {
  int fds[2];
  if (pipe(fds) != 0)
    throw std::runtime_error(std::string("cannot start sbatch: ") + std::strerror(errno));
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_adddup2(&files, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&files, fds[0]);
  posix_spawn_file_actions_addclose(&files, fds[1]);
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, args[0], &files, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  close(fds[1]);
  if (err != 0) {
    close(fds[0]);
    throw std::runtime_error(argv[0] + ": cannot start sbatch: " + std::strerror(err));
  }
  std::string out;
  char buf[256];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    if (out.size() < 4096) out.append(buf, static_cast<size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  line = out.substr(0, out.find('\n'));
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void CheckSlurmDirectives(const SweepOptions& o, const std::string& dir) {
  const struct {
    const char* what;
    const std::string& value;
  } directives[] = {
      {"the output folder (--out)", dir}, {"--partition", o.partition}, {"--time", o.time_limit}};
  for (const auto& d : directives)
    if (const std::optional<std::string> problem = SlurmDirectiveProblem(d.value))
      throw InputError(std::string("--slurm: ") + d.what + " \"" + d.value + "\" holds " +
                       *problem + ", which the job script's #SBATCH lines cannot carry; " +
                       "choose one without it");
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

int SubmitSweepToSlurm(const SweepOptions& o, const std::string& sbatch,
                       const std::string& case_path, const std::string& dir,
                       const std::vector<SweepRun>& runs) {
  const int threads = o.threads > 0 ? o.threads : 1;
  const std::string self = DroplabProgram();
  const std::vector<size_t> todo = RunsNotDone(dir, runs);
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
    << "# Written by droplab sweep --slurm: one array task a run of " << dir << "/"
    << kSweepPlanFile << ".\n"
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
         SweepRunArgs(self, case_path, r, dir + "/" + r.name, std::to_string(threads)))
      s << " " << ShellQuote(a);
    s << " ;;\n";
  }
  s << "  *) echo \"no run $SLURM_ARRAY_TASK_ID\" >&2; exit 1 ;;\nesac\n";
  const std::string script = dir + "/sweep.sbatch";
  WriteFileAtomically(script, s.str());
  WriteSweepCsv(dir);  // every run "missing" or done, until --collect

  std::string job;
  const int status = RunForFirstLine({sbatch, "--parsable", script}, job);
  if (status != 0 || job.empty()) {
    std::fprintf(stderr, "droplab: sbatch refused %s (exit %d)\n", script.c_str(), status);
    return kExitError;
  }
  job = job.substr(0, job.find(';'));  // "id;cluster" on a federation
  std::fprintf(stderr,
               "sweep: submitted job array %s, %zu tasks of %d thread%s; when they are done, "
               "droplab sweep --collect %s builds %s/sweep.csv\n",
               job.c_str(), todo.size(), threads, threads > 1 ? "s" : "", dir.c_str(), dir.c_str());
  std::printf("%s\n", job.c_str());
  return 0;
}

}  // namespace droplab
