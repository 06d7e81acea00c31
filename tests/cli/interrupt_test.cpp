// Ctrl-C (SIGINT) on the real program, in a child process: run, record, session and validate stop
// after the step or frame in hand, exit 130 and leave their files complete (summary and state
// written, movies playable). Each test waits for a file the child writes, never for a time.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "support/movie_frames.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;
using test::Slurp;

fs::path Fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("droplab_sigint_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Starts `droplab ARGS...` with its output thrown away, waits until `ready` holds (the bound
// is generous: a child that never gets there fails the test instead of hanging it), sends it
// SIGINT as Ctrl-C would, and returns its exit code (-1 if it did not exit normally).
int InterruptWhen(std::vector<std::string> args, const std::function<bool()>& ready) {
  args.insert(args.begin(), DROPLAB_BIN);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  int status = 0;
  while (!ready()) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      ADD_FAILURE() << "the program ended before it was interrupted";
      return -1;
    }
    if (std::chrono::steady_clock::now() > give_up) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      ADD_FAILURE() << "the program did not get ready in 5 minutes";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGINT);
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Interrupt, RunWritesItsSummaryAndState) {
  const fs::path out = Fresh("run");
  const fs::path series = out / "series.csv";
  const int code =
      InterruptWhen({"run", test::CasePath("wetting"), "--set", "time.end=1e-3", "--set",
                     "time.output_interval=1e-6", "--out", out.string()},
                    [&] {
                      const std::string s = Slurp(series);
                      return std::count(s.begin(), s.end(), '\n') >= 6;  // the header and five rows
                    });
  EXPECT_EQ(code, 130);
  EXPECT_NE(Slurp(out / "summary.json").find("\"status\": \"interrupted\""), std::string::npos);
  const std::string s = Slurp(series);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.back(), '\n');  // every row complete
  EXPECT_TRUE(fs::exists(out / "state.csv"));
}

TEST(Interrupt, RecordLeavesAPlayableMovie) {
  const fs::path out = Fresh("record");
  const fs::path movie = out / "m.mp4", frames = out / "png";
  // Each PNG is renamed into place once written, after the same frame went to the MP4.
  const int code = InterruptWhen(
      {"record", test::CasePath("wetting"), "--set", "time.end=1e-3", "--frame-dt", "1e-6",
       "--size", "320x180", "--mp4", movie.string(), "--png", frames.string()},
      [&] { return fs::exists(frames / "frame_000004.png"); });
  EXPECT_EQ(code, 130);
  EXPECT_GE(test::DecodedFrames(movie.string()), 5);
}

TEST(Interrupt, SessionLeavesAPlayableMovie) {
  const fs::path out = Fresh("session");
  const fs::path script = out / "long.session";
  std::ofstream(script) << "load " << test::CasePath("wetting")
                        << "\nrecord start m.mp4\nclick \"Play\"\nwait frames=5\n"
                           "screenshot ready.png\nwait frames=1000000\n";
  const int code = InterruptWhen({"session", script.string(), "--out", out.string()},
                                 [&] { return fs::exists(out / "ready.png"); });
  EXPECT_EQ(code, 130);
  EXPECT_GE(test::DecodedFrames((out / "m.mp4").string()), 5);
}

TEST(Interrupt, ValidateStopsAtTheRunInHand) {
  const fs::path out = Fresh("validate");
  const fs::path series = out / "tank_30" / "series.csv";
  const int code = InterruptWhen(
      {"validate", "--cases", test::CasesDir(), "--out", out.string(), "tank_30", "tank_60"}, [&] {
        const std::string s = Slurp(series);
        return std::count(s.begin(), s.end(), '\n') >= 3;
      });
  EXPECT_EQ(code, 130);
  EXPECT_NE(Slurp(out / "tank_30" / "summary.json").find("\"status\": \"interrupted\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out / "tank_60"));  // the next run never started
}

}  // namespace
}  // namespace droplab
