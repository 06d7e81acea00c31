#include "app/cli/sweep_local.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

#include "app/case/run_driver.h"
#include "app/cli/sweep_collect.h"

extern char** environ;

namespace droplab {

std::string DroplabProgram() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the droplab program: " + ec.message());
  return self.string();
}

std::vector<std::string> SweepRunArgs(const std::string& self, const std::string& case_path,
                                      const SweepRun& r, const std::string& run_dir,
                                      const std::string& threads) {
  std::vector<std::string> args = {self, "run", case_path};
  for (const std::string& o : r.overrides) args.insert(args.end(), {"--set", o});
  args.insert(args.end(), {"--out", run_dir, "--quiet", "--threads", threads});
  return args;
}

namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_stop = 0;
void OnStop(int) { g_stop = 1; }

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

}  // namespace

int RunSweepHere(const SweepOptions& o, const std::string& case_path, const std::string& dir,
                 const std::vector<SweepRun>& runs) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = o.threads > 0 ? o.threads : std::max(1, cores / o.jobs);
  const std::string self = DroplabProgram();
  const std::vector<size_t> todo = RunsNotDone(dir, runs);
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
      running[Spawn(SweepRunArgs(self, case_path, r, run_dir, std::to_string(threads)),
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
  const SweepTally tally = WriteSweepCsv(dir);
  std::fprintf(stderr, "sweep: %d of %zu runs done\n", tally.done, runs.size());
  std::printf("%s/sweep.csv\n", dir.c_str());
  if (g_stop) return ExitCode(RunStatus::kInterrupted);
  return failed ? ExitCode(RunStatus::kBlewUp) : 0;
}

}  // namespace droplab
