#include "app/cli/command_line.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "app/case/key_rules.h"
#include "app/case/parameter_table.h"
#include "app/case/run_case.h"
#include "app/cli/check_command.h"
#include "app/cli/compare_command.h"
#include "app/cli/plot_command.h"
#include "app/cli/record_command.h"
#include "app/cli/sweep_command.h"
#include "app/cli/validate_command.h"
#include "app/gui/gui.h"
#include "app/interactive/session.h"
#include "engine/simd.h"
#include "render/view.h"

namespace droplab {
namespace {

// Validators whose messages say what was expected and what came ("expected a whole number from
// 1 to 1024, got 0"); CLI11 puts the option's name in front.
CLI::Validator WholeNumber(long lo, long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        char* end = nullptr;
        const long v = std::strtol(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0' || v < lo || v > hi)
          return "expected a whole number from " + std::to_string(lo) + " to " +
                 std::to_string(hi) + ", got " + s;
        return "";
      },
      "");
}

CLI::Validator Number(const std::string& what, std::function<bool(double)> ok) {
  return CLI::Validator(
      [what, ok](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || !ok(v)) return "expected " + what + ", got " + s;
        return "";
      },
      "");
}

std::string Names(const auto& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

CLI::Validator OneOf(const auto& names) {
  const std::vector<std::string> list(names.begin(), names.end());
  return CLI::Validator(
      [list](std::string& s) -> std::string {
        if (std::find(list.begin(), list.end(), s) != list.end()) return "";
        return "expected one of " + Names(list) + ", got " + s;
      },
      "");
}

void AddSet(CLI::App& sub, std::vector<std::string>& overrides) {
  sub.add_option("--set", overrides,
                 "override a case-file key by its dotted path, e.g. surface.contact_angle=45 or "
                 "fill.1.radius=5e-5 (keys: droplab keys); repeatable")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void AddThreads(CLI::App& sub, int& threads) {
  sub.add_option("--threads", threads,
                 "OpenMP threads (results are the same bytes on any number); default: all cores")
      ->check(WholeNumber(1, 1024));
}

// WxH, each from `lo` to 8192 pixels, even when `even`.
void AddSize(CLI::App& sub, int& width, int& height, int lo, bool even) {
  sub.add_option_function<std::string>(
         "--size",
         [&width, &height](const std::string& s) {
           std::sscanf(s.c_str(), "%dx%d", &width, &height);
         },
         "frame size in pixels")
      ->type_name("WxH")
      ->default_str(std::to_string(width) + "x" + std::to_string(height))
      ->check(CLI::Validator(
          [lo, even](std::string& s) -> std::string {
            int w = 0, h = 0;
            char tail = 0;
            const std::string range = "expected WxH, each from " + std::to_string(lo) +
                                      " to 8192 pixels" + (even ? " and even" : "") + ", got " + s;
            if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &tail) != 2) return range;
            if (w < lo || h < lo || w > 8192 || h > 8192 || (even && (w % 2 || h % 2)))
              return range;
            return "";
          },
          ""));
}

struct Commands {
  RunOptions run;
  RecordOptions record;
  SessionOptions session;
  CompareOptions compare;
  ValidateOptions validate;
  CheckOptions check;
  PlotOptions plot;
  SweepOptions sweep;
  GuiOptions gui;
  std::string zoom;
};

void DeclareRun(CLI::App& app, Commands& c) {
  CLI::App& s = *app.add_subcommand(
      "run",
      "run a case file to time.end; writes DIR/series.csv, summary.json and state.csv (and VTK "
      "files with --vtk)");
  s.add_option("CASE", c.run.case_path, "case file (cases/*.toml)")->required();
  AddSet(s, c.run.overrides);
  s.add_option("--out", c.run.out_dir, "output folder")->default_str("out/<case name>");
  AddThreads(s, c.run.threads);
  s.add_option("--restart", c.run.restart,
               "start from a state.csv written by an earlier run of this case")
      ->type_name("STATE");
  s.add_flag(
      "--quiet", [&c](std::int64_t) { c.run.progress = false; },
      "no progress, closing line or list of files written");
  s.add_flag("--profile", c.run.profile,
             "the wall seconds of each solver stage, to stderr and summary.json");
  s.add_flag("--vtk", c.run.vtk,
             "also write DIR/vtk/particles_NNNNNN.vtp at every output row and DIR/particles.pvd "
             "for ParaView (the key output.vtk)");
}

void DeclareRecord(CLI::App& app, Commands& c) {
  RecordOptions& o = c.record;
  CLI::App& s = *app.add_subcommand("record", "run a case and film it, to an MP4 and/or PNGs");
  s.add_option("CASE", o.case_path, "case file (cases/*.toml)")->required();
  AddSet(s, o.overrides);
  s.add_option("--mode", o.mode, "colour by: " + Names(kColourModeNames))
      ->capture_default_str()
      ->check(OneOf(kColourModeNames));
  s.add_option("--style", o.style,
               "particles (discs of diameter dx) or smooth (each mode as a continuous field)")
      ->capture_default_str()
      ->check(OneOf(kRenderStyleNames));
  s.add_option("--overlay", o.overlays, "comma-separated overlays: " + Names(kOverlayNames))
      ->capture_default_str();
  s.add_option("--png", o.png_dir, "write frame_000000.png ... into this folder")->type_name("DIR");
  s.add_option("--mp4", o.mp4_path, "write an H.264 MP4")
      ->type_name("FILE")
      ->default_str("out/<case>/<case>.mp4 when --png is not given");
  s.add_option("--fps", o.fps, "frames per second of the MP4")
      ->capture_default_str()
      ->check(WholeNumber(1, 240));
  s.add_option("--frame-dt", o.frame_dt, "simulated time between frames")
      ->type_name("SECONDS")
      ->default_str("time.output_interval")
      ->check(Number("a positive time in seconds", [](double v) { return v > 0; }));
  AddSize(s, o.width, o.height, 1, false);
  s.add_option("--zoom", c.zoom, "show only this rectangle of the domain, in metres")
      ->type_name("X0,Y0,X1,Y1")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            double x[4];
            char tail = 0;
            if (std::sscanf(v.c_str(), "%lf,%lf,%lf,%lf%c", &x[0], &x[1], &x[2], &x[3], &tail) != 4)
              return "expected X0,Y0,X1,Y1 in metres, got " + v;
            return "";
          },
          ""));
  AddThreads(s, o.threads);
}

void DeclareSession(CLI::App& app, Commands& c) {
  SessionOptions& o = c.session;
  CLI::App& s = *app.add_subcommand(
      "session", "run a scripted session of the application with no display (app/README.md)");
  s.add_option("SCRIPT", o.script, "session script (cases/sessions/*.session)")->required();
  AddSize(s, o.width, o.height, 2, true);
  s.add_option("--out", o.out, "folder for the files the script writes")->capture_default_str();
  AddSet(s, o.overrides);
}

void DeclareGui(CLI::App& app, Commands& c) {
  GuiOptions& o = c.gui;
  CLI::App& s = *app.add_subcommand(
      "gui", "the application in a window: panels, mouse and keys (README, The window)");
  s.add_option("CASE", o.case_path, "case file (cases/*.toml)")->default_str("cases/wetting.toml");
  AddSize(s, o.width, o.height, 2, true);
  s.add_flag("--fullscreen", o.fullscreen, "fill the primary screen");
  s.add_flag("--play", o.play, "start playing (as Space would) rather than paused");
  s.add_option("--style", o.style, "particles or smooth (as the View panel's Style)")
      ->capture_default_str()
      ->check(OneOf(kRenderStyleNames));
  AddSet(s, o.overrides);
  s.add_option("--session", o.session,
               "run this session script in the window, in lock-step as droplab session does "
               "(the same frames)")
      ->type_name("SCRIPT");
  s.add_option("--out", o.out, "--session: folder for the files the script writes")
      ->capture_default_str();
  s.add_option("--threads", o.threads,
               "the engine's OpenMP threads (results are the same bytes on any number); "
               "default: all cores but one, which the window draws on")
      ->check(WholeNumber(1, 1024));
}

void DeclareCompare(CLI::App& app, Commands& c) {
  CompareOptions& o = c.compare;
  CLI::App& s = *app.add_subcommand("compare",
                                    "compare two PNGs, or two folders of PNGs name by name; exit 0 "
                                    "same, 1 different, 2 unusable");
  s.add_option("EXPECTED", o.expected, "PNG or folder of PNGs")->required();
  s.add_option("ACTUAL", o.actual, "PNG or folder of PNGs")->required();
  s.add_option("--diff", o.diff, "where the difference image (or folder) goes when they differ")
      ->type_name("PATH")
      ->default_str("none for files; ACTUAL_diff for folders");
  s.add_option("--max-channel", o.max_channel,
               "a pixel differs when a channel differs by more than this")
      ->capture_default_str()
      ->check(WholeNumber(0, 255));
  s.add_option("--max-fraction", o.max_fraction,
               "the frames match while at most this fraction of pixels differs")
      ->capture_default_str()
      ->check(Number("a number from 0 to 1", [](double v) { return v >= 0 && v <= 1; }));
}

void DeclarePlot(CLI::App& app, Commands& c) {
  PlotOptions& o = c.plot;
  CLI::App& s = *app.add_subcommand(
      "plot",
      "draw columns of CSV files (series.csv and the like) as a line chart, to a PNG; or the "
      "figures of a sweep's folder");
  s.add_option("OUT", o.out,
               "the PNG to write, or a sweep's folder (droplab sweep --out), whose figures go "
               "to DIR/plots/")
      ->type_name("OUT.png|DIR")
      ->required();
  s.add_option("--curve", o.curves,
               "a solid curve: LABEL=FILE:XCOL:YCOL, columns named by the file's header row; "
               "repeatable")
      ->type_name("SPEC")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s.add_option("--dashed", o.dashed,
               "a dashed curve, the same form; the k-th takes the k-th solid curve's colour")
      ->type_name("SPEC")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s.add_option("--title", o.title, "text above the chart");
  s.add_option("--x-label", o.x_label, "text under the x axis");
  s.add_option("--y-label", o.y_label, "text along the y axis");
  s.add_option("--x-scale", o.x_scale, "x values are multiplied by this (1e3: s to ms)")
      ->capture_default_str();
  s.add_option("--y-scale", o.y_scale, "y values are multiplied by this (1e3: m to mm)")
      ->capture_default_str();
  s.add_option("--size", o.size, "WxH in pixels")->default_str("800x480; 1280x720 for a sweep");
  s.add_option("--x", o.x,
               "a sweep's folder: plot against this swept key, or t (time, from each run's "
               "series.csv)")
      ->default_str("each swept key with several values, and t");
  s.add_option("--y", o.y, "a sweep's folder: this quantity of sweep.csv")
      ->type_name("DIAGNOSTIC")
      ->default_str("each one with a reference");
  s.add_option("--out", o.figure, "a sweep's folder: write the one figure chosen here")
      ->type_name("FILE.png")
      ->default_str("DIR/plots/Y_vs_X.png");
}

void DeclareValidate(CLI::App& app, Commands& c) {
  ValidateOptions& o = c.validate;
  CLI::App& s = *app.add_subcommand(
      "validate", "run the validation runs and print the accuracy and timing tables");
  s.add_option("NAME", o.names,
               "validation runs (default: all), declared in the case folder's validation/ "
               "(cases/validation/README.md); --list lists them");
  s.add_option("--cases", o.cases, "folder of the case files")->capture_default_str();
  s.add_option("--out", o.out, "output folder, one subfolder a run")->capture_default_str();
  AddSet(s, o.overrides);
  AddThreads(s, o.threads);
  s.add_flag("--list", o.list,
             "print each run (of NAME..., or all) as a Markdown table row, without running it: "
             "its case, the run it starts from, its --set list, what it compares and why");
}

void DeclareSweep(CLI::App& app, Commands& c) {
  SweepOptions& o = c.sweep;
  CLI::App& s = *app.add_subcommand(
      "sweep",
      "run a case for every combination of values of some keys, each run in its own folder, "
      "and collect them in DIR/sweep.csv (README, Studies)");
  s.add_option("CASE", o.case_path, "case file (cases/*.toml)");
  s.add_option("--set", o.sets,
               "a key and its values: KEY=a,b,c or KEY=start:stop:step (stop included); "
               "several make every combination; repeatable")
      ->type_name("KEY=LIST")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s.add_option("--jobs", o.jobs, "runs at a time on this machine")
      ->capture_default_str()
      ->check(WholeNumber(1, 256));
  s.add_option("--threads", o.threads, "OpenMP threads of each run")
      ->default_str("the cores over --jobs; 1 with --slurm")
      ->check(WholeNumber(1, 1024));
  s.add_option("--out", o.out, "the sweep's folder: one subfolder a run, named by its values")
      ->default_str("out/sweep-<case name>");
  s.add_flag("--slurm", o.slurm,
             "submit the runs as a Slurm job array (sbatch) instead of running them here");
  s.add_option("--partition", o.partition, "--slurm: the partition to submit to");
  s.add_option("--time", o.time_limit, "--slurm: each task's time limit")
      ->type_name("HH:MM:SS")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            int h = 0, m = 0, sec = 0;
            char tail = 0;
            if (std::sscanf(v.c_str(), "%d:%d:%d%c", &h, &m, &sec, &tail) != 3 || h < 0 || m < 0 ||
                m > 59 || sec < 0 || sec > 59)
              return "expected HH:MM:SS, got " + v;
            return "";
          },
          ""));
  s.add_option("--collect", o.collect,
               "only build DIR/sweep.csv from what the runs of the sweep in DIR wrote (after "
               "--slurm)")
      ->type_name("DIR");
}

void DeclareCheck(CLI::App& app, Commands& c) {
  CheckOptions& o = c.check;
  CLI::App& s = *app.add_subcommand(
      "check",
      "validate a case without running it and print what the run would be (particles, "
      "memory, h, c0, first time step, steps, rows)");
  s.add_option("CASE", o.case_path, "case file (cases/*.toml)")->required();
  AddSet(s, o.overrides);
  s.add_flag("--time", o.time, "also estimate the run time from a few timed steps");
  AddThreads(s, o.threads);
}

int Dispatch(const std::string& command, Commands& c) {
  if (command == "run") return RunCase(c.run);
  if (command == "record") {
    if (!c.zoom.empty()) {
      WorldRect z{};
      std::sscanf(c.zoom.c_str(), "%lf,%lf,%lf,%lf", &z.x0, &z.y0, &z.x1, &z.y1);
      c.record.zoom = z;
    }
    return Record(c.record);
  }
  if (command == "session") return RunSession(c.session);
  if (command == "gui") return RunGui(c.gui);
  if (command == "compare") return Compare(c.compare);
  if (command == "validate") return Validate(c.validate);
  if (command == "check") return Check(c.check);
  if (command == "plot") return Plot(c.plot);
  if (command == "sweep") return Sweep(c.sweep);
  std::fputs(CaseKeysMarkdown().c_str(), stdout);  // keys, then the rules between them
  std::fputs(("\n" + KeyRulesMarkdown()).c_str(), stdout);
  return 0;
}

}  // namespace

int Main(int argc, char** argv) {
  CLI::App app("DropLab: droplets on walls, simulated with SPH and filmed (README.md)", "droplab");
  app.require_subcommand(1);
  app.get_formatter()->column_width(34);
  Commands c;
  DeclareRun(app, c);
  DeclareRecord(app, c);
  DeclareSession(app, c);
  DeclareGui(app, c);
  DeclareCompare(app, c);
  DeclareValidate(app, c);
  DeclareCheck(app, c);
  DeclarePlot(app, c);
  DeclareSweep(app, c);
  app.add_subcommand("keys",
                     "print every case-file key, then the rules between keys, as Markdown tables");
  std::string commands;
  bool known = false;
  for (const CLI::App* sub : std::as_const(app).get_subcommands(nullptr)) {
    commands += (commands.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc >= 2 && sub->get_name() == argv[1]);
  }
  if (argc >= 2 && argv[1][0] != '-' && !known) {
    std::fprintf(stderr,
                 "droplab: unknown command '%s'; the commands are %s\nrun 'droplab --help' for "
                 "what they do\n",
                 argv[1], commands.c_str());
    return 1;
  }
  if (const char* simd = std::getenv("DROPLAB_SIMD")) {
    // The instruction set of the solver's vector loops (engine/simd.h): the results are the
    // same bytes on each; the choice is there to measure and to check that they are.
    const std::string v = simd;
    if (v == "baseline") {
      SetSimdPath(SimdPath::kBaseline);
    } else if (v == "avx2") {
      if (SetSimdPath(SimdPath::kAvx2) != SimdPath::kAvx2) {
        std::fprintf(stderr, "droplab: DROPLAB_SIMD=avx2, but this CPU has no AVX2\n");
        return 1;
      }
    } else if (!v.empty() && v != "auto") {
      std::fprintf(stderr,
                   "droplab: DROPLAB_SIMD: expected baseline, avx2 or auto (the widest this CPU "
                   "has), got '%s'\n",
                   simd);
      return 1;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::vector<CLI::App*> chosen = app.get_subcommands();
    const std::string command = chosen.empty() ? "" : chosen.front()->get_name();
    std::fprintf(stderr, "droplab%s: %s\nrun 'droplab %s--help' for the options\n",
                 command.empty() ? "" : (" " + command).c_str(), e.what(),
                 command.empty() ? "" : (command + " ").c_str());
    return command == "compare" ? 2 : 1;
  }
  return Dispatch(app.get_subcommands().front()->get_name(), c);
}

}  // namespace droplab
