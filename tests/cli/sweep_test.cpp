// droplab sweep on this machine, as the real program in a child process: three short runs two
// at a time, each the same bytes as the same `droplab run`; started again, it skips them;
// stopped by SIGINT it keeps what is done; bad input is refused before any run; and
// `droplab plot DIR` draws the sweep's figures.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/test_paths.h"
#include "video/png_image.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;
using test::Slurp;

struct Ran {
  int code = -1;
  std::string err;
};

pid_t Start(std::vector<std::string> args, const fs::path& err, const char* path_env = nullptr) {
  args.insert(args.begin(), DROPLAB_BIN);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(null, 1);
    dup2(e, 2);
    if (path_env) setenv("PATH", path_env, 1);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

Ran RunDroplab(const std::vector<std::string>& args, const char* path_env = nullptr) {
  const fs::path err =
      fs::temp_directory_path() / ("droplab_sweep_err_" + std::to_string(getpid()));
  Ran r;
  r.code = Wait(Start(args, err, path_env));
  r.err = Slurp(err);
  return r;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

const std::vector<std::string> kShort = {"--set", "time.end=2e-5", "--set",
                                         "time.output_interval=1e-5"};

TEST(Sweep, ThreeRunsTwoAtATimeEachAsItsOwnRun) {
  const fs::path out = test::TempOut("sweep_local");
  std::vector<std::string> args = {"sweep",  test::CasePath("wetting"),
                                   "--set",  "surface.contact_angle=60:120:30",
                                   "--jobs", "2",
                                   "--out",  out.string()};
  args.insert(args.end(), kShort.begin(), kShort.end());
  const Ran first = RunDroplab(args);
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_NE(first.err.find("3 runs, 0 done already; 2 at a time, 1 thread each"), std::string::npos)
      << first.err;

  const std::vector<std::string> rows = Lines(Slurp(out / "sweep.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].rfind("surface.contact_angle,time.end,time.output_interval,status,wall_time,"
                          "contact_length,contact_length_reference,contact_length_error",
                          0),
            0u)
      << rows[0];
  for (int k = 1; k <= 3; ++k) EXPECT_NE(rows[k].find(",done,"), std::string::npos) << rows[k];
  EXPECT_EQ(rows[2].rfind("90,2e-5,1e-5,done,", 0), 0u) << rows[2];

  // The run of 90 degrees is the same bytes as `droplab run` with the same keys.
  const fs::path alone = test::TempOut("sweep_alone");
  const Ran run = RunDroplab({"run", test::CasePath("wetting"), "--set", "surface.contact_angle=90",
                              "--set", "time.end=2e-5", "--set", "time.output_interval=1e-5",
                              "--out", alone.string(), "--threads", "2"});
  ASSERT_EQ(run.code, 0) << run.err;
  const fs::path swept = out / "surface.contact_angle=90,time.end=2e-5,time.output_interval=1e-5";
  EXPECT_EQ(Slurp(swept / "series.csv"), Slurp(alone / "series.csv"));
  EXPECT_EQ(Slurp(swept / "state.csv"), Slurp(alone / "state.csv"));

  // Started again, it runs nothing and writes the same table.
  const auto written = fs::last_write_time(swept / "summary.json");
  const std::string table = Slurp(out / "sweep.csv");
  const Ran again = RunDroplab(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("3 runs, 3 done already"), std::string::npos) << again.err;
  EXPECT_EQ(fs::last_write_time(swept / "summary.json"), written);
  EXPECT_EQ(Slurp(out / "sweep.csv"), table);

  // Its figures: one a quantity with a reference, against the angle and against time.
  const Ran plot = RunDroplab({"plot", out.string()});
  ASSERT_EQ(plot.code, 0) << plot.err;
  for (const char* name :
       {"contact_length_vs_surface.contact_angle.png", "contact_length_vs_time.png",
        "angle_left_vs_time.png", "height_vs_surface.contact_angle.png"}) {
    Image im;
    std::string error;
    ASSERT_TRUE(ReadPng((out / "plots" / name).string(), im, &error)) << error;
    EXPECT_EQ(im.width, 1280);
    EXPECT_EQ(im.height, 720);
  }
}

TEST(Sweep, StoppedBySigintItKeepsWhatIsDone) {
  const fs::path out = test::TempOut("sweep_sigint");
  // A short run first, then one long enough to be stopped in its course.
  const std::vector<std::string> args = {
      "sweep", test::CasePath("wetting"),   "--set", "time.end=2e-5,1e-2",
      "--set", "time.output_interval=1e-5", "--out", out.string()};
  fs::create_directories(out);
  const fs::path err = out / "stderr.txt";
  const pid_t pid = Start(args, err);
  const fs::path long_series = out / "time.end=1e-2,time.output_interval=1e-5" / "series.csv";
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  // Ready when the long run has written rows: the short one is done by then.
  while (Lines(Slurp(long_series)).size() < 3 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGINT);
  EXPECT_EQ(Wait(pid), 130) << Slurp(err);
  const std::vector<std::string> rows = Lines(Slurp(out / "sweep.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].rfind("2e-5,1e-5,done,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("1e-2,1e-5,interrupted,", 0), 0u) << rows[2];
}

// A stand-in for sbatch in folder `bin`: it keeps its arguments in bin/args, one a line, and
// answers with a job id as `sbatch --parsable` does.
void FakeSbatch(const fs::path& bin) {
  fs::create_directories(bin);
  const fs::path p = bin / "sbatch";
  // PATH holds bin alone: the script uses the shell's built-ins only.
  std::ofstream(p) << "#!/bin/sh\nprintf '%s\\n' \"$@\" > \"${0%/*}/args\"\necho 4242\n";
  fs::permissions(p, fs::perms::owner_all);
}

// Runs `script` with bash in folder `cwd` as Slurm runs array task 0; returns bash's exit code.
int RunAsTaskZero(const fs::path& script, const fs::path& cwd) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    if (chdir(cwd.c_str()) != 0) _exit(126);
    setenv("SLURM_ARRAY_TASK_ID", "0", 1);
    execl("/bin/bash", "bash", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return Wait(pid);
}

// A folder name that a shell would run (README, Studies): refused when an #SBATCH line cannot
// carry it, and otherwise written into the job script as words bash never reads as syntax.
TEST(Sweep, NoWordOfTheSlurmScriptRunsAsACommand) {
  const fs::path root = test::TempOut("sweep_quoting");
  FakeSbatch(root / "bin");
  const std::string wetting = test::CasePath("wetting");
  const fs::path cwd = fs::current_path();

  const fs::path quoted = root / "r'x;touch PWNED;'";
  std::vector<std::string> args = {"sweep",   wetting, "--set",        "surface.contact_angle=60",
                                   "--slurm", "--out", quoted.string()};
  args.insert(args.end(), kShort.begin(), kShort.end());
  Ran r = RunDroplab(args, (root / "bin").c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("cannot carry"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(quoted));                 // refused before anything was written
  EXPECT_FALSE(fs::exists(root / "bin" / "args"));  // sbatch was not started

  // No blank (an #SBATCH line cannot carry one), but three commands a shell would run.
  const fs::path odd = root / "a$(touch${IFS}PWNED);touch${IFS}PWNED2;`touch${IFS}PWNED3`b";
  args[6] = odd.string();
  r = RunDroplab(args, (root / "bin").c_str());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Slurp((root / "bin" / "args").string()),
            "--parsable\n" + (odd / "sweep.sbatch").string() + "\n");
  EXPECT_EQ(RunAsTaskZero(odd / "sweep.sbatch", root), 0);
  EXPECT_TRUE(fs::exists(odd / "surface.contact_angle=60,time.end=2e-5,time.output_interval=1e-5" /
                         "series.csv"));
  for (const fs::path& where : {root, cwd, odd})
    for (const char* name : {"PWNED", "PWNED2", "PWNED3"})
      EXPECT_FALSE(fs::exists(where / name)) << where / name;
}

TEST(Sweep, BadInputIsRefusedBeforeAnyRun) {
  const fs::path out = test::TempOut("sweep_bad");
  const std::string wetting = test::CasePath("wetting");
  const struct {
    std::vector<std::string> args;
    std::string says;
    const char* path_env = nullptr;
  } cases[] = {
      {{"sweep", wetting, "--set", "surface.no_such_key=1,2"}, "no_such_key"},
      {{"sweep", wetting, "--set", "surface.contact_angle="}, "the list is empty"},
      {{"sweep", wetting, "--set", "surface.contact_angle=30:90"}, "expected start:stop:step"},
      {{"sweep", wetting, "--set", "surface.contact_angle=30,200"}, "(in the run"},
      {{"sweep", wetting, "--set", "surface.contact_angle=30", "--jobs", "0"}, "--jobs"},
      {{"sweep", wetting}, "expected at least one --set"},
      {{"sweep", wetting, "--set", "surface.contact_angle=30", "--out", "/proc/droplab_sweep"},
       "cannot create the sweep's folder"},
      {{"sweep", wetting, "--set", "surface.contact_angle=30", "--slurm"},
       "no sbatch on PATH",
       "/nonexistent"},
      {{"sweep", "--collect", "/nonexistent_droplab_sweep"}, "cannot open the sweep's plan"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = c.args;
    if (std::find(args.begin(), args.end(), "--out") == args.end() && args[1] != "--collect")
      args.insert(args.end(), {"--out", out.string()});
    const Ran r = RunDroplab(args, c.path_env);
    EXPECT_EQ(r.code, 1) << c.says;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.says << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(out / "sweep_runs.csv"));  // no run was planned, none started
}

}  // namespace
}  // namespace droplab
