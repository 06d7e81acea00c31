// droplab: the command line. See README.md for every command.
#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "app/case/parameter_table.h"
#include "app/case/run_case.h"
#include "app/case/validation_runs.h"
#include "app/cli/check_command.h"
#include "app/cli/compare_command.h"
#include "app/cli/record_command.h"
#include "app/cli/validate_command.h"
#include "app/interactive/session.h"

namespace {

constexpr const char* kUsage =
    "usage:\n"
    "  droplab run CASE [--set KEY=VALUE]... [--out DIR] [--threads N] [--restart STATE]\n"
    "      run a case file (cases/*.toml); writes DIR/series.csv, summary.json, state.csv\n"
    "      (DIR defaults to out/<case name>)\n"
    "  droplab record CASE [--set KEY=VALUE]... [--mode MODE] [--overlay LIST] [--png DIR]\n"
    "                 [--mp4 FILE] [--fps N] [--frame-dt SECONDS] [--size WxH]\n"
    "                 [--zoom X0,Y0,X1,Y1] [--threads N]\n"
    "      run a case and film it (modes: phase normal curvature pressure speed colour density;\n"
    "      overlays: interface normals forces velocity caption; default out/<case>/<case>.mp4)\n"
    "  droplab session SCRIPT [--size WxH] [--out DIR] [--set KEY=VALUE]...\n"
    "      run a scripted session of the application with no display (app/README.md)\n"
    "  droplab compare EXPECTED ACTUAL [--diff PATH] [--max-channel N] [--max-fraction F]\n"
    "      compare two PNGs, or two folders of PNGs name by name; exit 0 same, 1 different, 2 "
    "unusable\n"
    "  droplab validate [--cases DIR] [--out DIR] [--threads N] [NAME...]\n"
    "      run the validation runs (tank_30 ... wetting_120) and print the accuracy table\n"
    "  droplab check CASE [--set KEY=VALUE]... [--time] [--threads N]\n"
    "      validate a case without running it and print what the run would be (particles,\n"
    "      memory, h, c0, first time step, steps, rows; --time: estimated run time)\n"
    "  droplab keys\n"
    "      print every case-file key as a Markdown table\n";

int Usage(const char* problem) {
  if (problem) std::fprintf(stderr, "droplab: %s\n", problem);
  std::fputs(kUsage, problem ? stderr : stdout);
  return problem ? 1 : 0;
}

bool ParseInt(const char* s, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (*s == '\0' || *end != '\0' || v < 1 || v > 1024) return false;
  out = static_cast<int>(v);
  return true;
}

int Run(int argc, char** argv) {
  droplab::RunOptions opt;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--set" && has_value) {
      opt.overrides.push_back(argv[++i]);
    } else if (a == "--out" && has_value) {
      opt.out_dir = argv[++i];
    } else if (a == "--threads" && has_value) {
      if (!ParseInt(argv[++i], opt.threads))
        return Usage("--threads: expected a whole number from 1 to 1024");
    } else if (a == "--restart" && has_value) {
      opt.restart = argv[++i];
    } else if (a == "--quiet") {
      opt.progress = false;
    } else if (a.rfind("--", 0) == 0) {
      return Usage(("unknown option or missing value: " + a).c_str());
    } else if (opt.case_path.empty()) {
      opt.case_path = a;
    } else {
      return Usage(("unexpected argument: " + a).c_str());
    }
  }
  if (opt.case_path.empty()) return Usage("run: which case? e.g. droplab run cases/wetting.toml");
  return droplab::RunCase(opt);
}

}  // namespace

int main(int argc, char** argv) {
  // llvmpipe allocates and frees large buffers every frame; keeping them off mmap halves the
  // frame time at 100k particles (shared/notes/osmesa-imgui-ffmpeg.md).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  if (argc < 2) return Usage("no command");
  const std::string cmd = argv[1];
  if (cmd == "run") return Run(argc, argv);
  if (cmd == "record") return droplab::RecordCommand(argc, argv);
  if (cmd == "session") return droplab::SessionCommand(argc, argv);
  if (cmd == "compare") return droplab::CompareCommand(argc, argv);
  if (cmd == "validate") return droplab::ValidateCommand(argc, argv);
  if (cmd == "check") return droplab::CheckCommand(argc, argv);
  if (cmd == "keys") {
    std::fputs(droplab::CaseKeysMarkdown().c_str(), stdout);
    return 0;
  }
  if (cmd == "--help" || cmd == "-h" || cmd == "help") return Usage(nullptr);
  return Usage(("unknown command: " + cmd).c_str());
}
