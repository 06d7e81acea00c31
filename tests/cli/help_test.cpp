// Every command answers --help with its options and their defaults, and the README's command
// list names exactly the commands and options the program has.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "app/cli/command_line.h"
#include "support/capture.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

test::Captured Droplab(std::vector<std::string> args) {
  args.insert(args.begin(), "droplab");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return test::Capture([&] { return Main(static_cast<int>(argv.size()), argv.data()); });
}

std::set<std::string> Options(const std::string& text) {
  std::set<std::string> found;
  const std::regex option("--[a-z][a-z-]*");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), option);
       it != std::sregex_iterator(); ++it)
    found.insert(it->str());
  found.erase("--help");
  return found;
}

// The README's "Commands" block: command name -> its synopsis (continuation lines joined).
std::map<std::string, std::string> ReadmeCommands() {
  std::ifstream in(test::CasesDir() + "/../README.md");
  std::map<std::string, std::string> commands;
  std::string line, current;
  bool in_section = false, in_block = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Commands";
    if (!in_section) continue;
    if (line.rfind("```", 0) == 0) {
      if (in_block) break;
      in_block = true;
      continue;
    }
    if (!in_block) continue;
    if (line.rfind("droplab ", 0) == 0) {
      std::istringstream words(line.substr(8));
      words >> current;
      commands[current] = line;
    } else if (!current.empty()) {
      commands[current] += " " + line;
    }
  }
  return commands;
}

TEST(Help, EveryCommandListsItsOptionsAsTheReadmeDoes) {
  const test::Captured top = Droplab({"--help"});
  EXPECT_EQ(top.code, 0);
  const std::map<std::string, std::string> readme = ReadmeCommands();
  // Every command droplab --help lists has its line in the README's block, and no other.
  std::set<std::string> listed;
  const size_t subcommands = top.out.find("Subcommands:");
  ASSERT_NE(subcommands, std::string::npos) << top.out;
  std::istringstream lines(top.out.substr(subcommands));
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("  ", 0) == 0) {
      std::istringstream words(line);
      std::string name;
      words >> name;
      listed.insert(name);
    }
  std::set<std::string> documented;
  for (const auto& [command, synopsis] : readme) documented.insert(command);
  ASSERT_EQ(documented, listed) << "the README's command block and droplab --help differ";
  for (const auto& [command, synopsis] : readme) {
    SCOPED_TRACE(command);
    EXPECT_NE(top.out.find("  " + command + " "), std::string::npos) << top.out;
    const test::Captured help = Droplab({command, "--help"});
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("Usage: droplab " + command), std::string::npos) << help.out;
    EXPECT_EQ(Options(help.out), Options(synopsis)) << help.out << "\nREADME: " << synopsis;
  }
}

TEST(Help, OptionsWithADefaultShowIt) {
  const test::Captured help = Droplab({"record", "--help"});
  for (const char* shown : {"--fps INT=30", "--size WxH=1280x720", "--mode TEXT=phase",
                            "--frame-dt SECONDS=time.output_interval"})
    EXPECT_NE(help.out.find(shown), std::string::npos) << shown << " not in\n" << help.out;
}

TEST(Help, BadOptionsAreRefusedWithTheirName) {
  test::Captured r = Droplab({"run", "cases/wetting.toml", "--threads", "0"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--threads: expected a whole number from 1 to 1024, got 0"),
            std::string::npos)
      << r.err;
  r = Droplab({"check", test::CasePath("wetting"), "--frobnicate"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;
  r = Droplab({"frobnicate"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  r = Droplab({"record", test::CasePath("wetting"), "--size", "12x"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--size: expected WxH"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace droplab
