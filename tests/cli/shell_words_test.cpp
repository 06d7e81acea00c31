// The Slurm job script's words (shell_words.h): quoted words read back by bash as they were,
// and the values an #SBATCH line cannot carry.
#include "app/cli/shell_words.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace droplab {
namespace {

// What bash prints for `printf %s WORD`, WORD as ShellQuote writes it.
std::string ThroughBash(const std::string& word) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  const std::string command = "printf %s " + ShellQuote(word);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    close(fds[0]);
    close(fds[1]);
    execl("/bin/bash", "bash", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string out;
  char buf[256];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  return out;
}

TEST(ShellQuote, BashReadsEveryWordBackAsItWas) {
  const std::vector<std::string> words = {"",
                                          "plain",
                                          "two words",
                                          "it's",
                                          "'",
                                          "''",
                                          "a'b'c",
                                          "$(touch x)",
                                          "`touch x`",
                                          "$HOME ${PATH}",
                                          "a;b&&c|d",
                                          "line\nbreak",
                                          "tab\there",
                                          "back\\slash",
                                          "\"double\"",
                                          "*?[a-z]~",
                                          "r'x;touch PWNED;'",
                                          "!event",
                                          "#not a comment",
                                          "%a %j"};
  for (const std::string& w : words) EXPECT_EQ(ThroughBash(w), w) << ShellQuote(w);
}

TEST(SlurmDirectiveProblem, NamesWhatAnSbatchLineCannotCarry) {
  for (const std::string bad : {"a b", "a\tb", "a\nb", "a'b", "a\"b", "a\\b", "out/%a", "a\rb"})
    EXPECT_TRUE(SlurmDirectiveProblem(bad).has_value()) << bad;
  EXPECT_NE(SlurmDirectiveProblem("a b")->find("blank"), std::string::npos);
  EXPECT_NE(SlurmDirectiveProblem("a\nb")->find("line break"), std::string::npos);
  for (const std::string good : {"/home/u/out/sweep-wetting", "a$(b)", "a`b`", "a;b", "x=1,y=2"})
    EXPECT_FALSE(SlurmDirectiveProblem(good).has_value()) << good;
}

}  // namespace
}  // namespace droplab
