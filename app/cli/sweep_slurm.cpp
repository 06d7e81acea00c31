#include "app/cli/sweep_slurm.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "app/case/outputs.h"
#include "app/case/run_driver.h"
#include "app/cli/sweep_collect.h"
#include "app/cli/sweep_local.h"

namespace droplab {

namespace fs = std::filesystem;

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

}  // namespace droplab
