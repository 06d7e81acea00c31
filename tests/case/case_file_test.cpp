// Bad case files are refused before any step, naming file, line and key, and write nothing.
#include "app/case/case_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "app/case/run_case.h"
#include "support/capture.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

std::string ReadWetting() {
  std::ifstream in(test::CasePath("wetting"));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The wetting case with one line replaced (by regular expression).
std::string Broken(const std::string& pattern, const std::string& replacement) {
  const std::string text = ReadWetting();
  const std::string out = std::regex_replace(text, std::regex(pattern), replacement,
                                             std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << "pattern " << pattern << " did not match";
  return out;
}

struct BadCase {
  const char* name;
  const char* pattern;
  const char* replacement;
  std::vector<std::string> expected;  // pieces the message must hold
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadCaseFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadCaseFile, IsRefusedWithItsKeyAndWritesNothing) {
  const BadCase& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("droplab_bad_" + std::string(c.name));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "case.toml";
  const std::string text = Broken(c.pattern, c.replacement);
  std::ofstream(file) << text;
  // ":LINE:" stands for the line of the replacement in the broken file.
  const size_t at = text.find(c.replacement);
  const std::string line =
      ":" + std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n')) + ":";

  std::string message;
  try {
    LoadCase(file.string());
  } catch (const InputError& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "accepted";
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  for (std::string piece : c.expected) {
    if (piece == ":LINE:") piece = line;
    EXPECT_NE(message.find(piece), std::string::npos) << "'" << piece << "' not in: " << message;
  }

  RunOptions opt;
  opt.case_path = file.string();
  opt.out_dir = (dir / "out").string();
  opt.progress = false;
  EXPECT_EQ(RunCase(opt), 1);
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadCaseFile,
    ::testing::Values(
        BadCase{"unknown_key",
                "contact_angle = 60.0",
                "contact_angel = 60.0",
                {"surface.contact_angel", "unknown key", ":LINE:"}},
        BadCase{
            "wrong_type", "dx = 5e-6", "dx = \"small\"", {"particles.dx", "expected", "\"small\""}},
        BadCase{"missing_field", "end = 0.6e-3\n", "", {"time.end", "missing"}},
        BadCase{"angle_too_large",
                "contact_angle = 60.0",
                "contact_angle = 190.0",
                {"surface.contact_angle", "(0, 180)", "190"}},
        BadCase{"receding_above_advancing",
                "contact_angle = 60.0",
                "contact_angle = 60.0\nadvancing_angle = 70.0\nreceding_angle = 80.0",
                {"surface.receding_angle", "80 deg", "above the advancing angle",
                 "surface.advancing_angle = 70 deg"}},
        BadCase{"angle_outside_window",
                "contact_angle = 60.0",
                "contact_angle = 60.0\nadvancing_angle = 100.0\nreceding_angle = 80.0",
                {"surface.receding_angle", "surface.contact_angle = 60 deg",
                 "outside the hysteresis window [80 deg, 100 deg] of walls.left"}},
        BadCase{"wall_window_outside",
                "\\[walls.top\\]\nlayers = 5",
                "[walls.top]\nlayers = 5\nadvancing_angle = 50.0",
                {"walls.top.advancing_angle", "surface.contact_angle = 60 deg",
                 "outside the hysteresis window [60 deg, 50 deg] of walls.top"}},
        BadCase{"advancing_angle_too_large",
                "contact_angle = 60.0",
                "contact_angle = 60.0\nadvancing_angle = 180.0",
                {"surface.advancing_angle", "(0, 180)", "180"}},
        BadCase{"drop_wall_missing",
                "kind = \"drop\"",
                "kind = \"drop\"\nwall = \"nowhere\"",
                {"diagnostics.wall", "nowhere"}},
        BadCase{"angle_zero",
                "contact_angle = 60.0",
                "contact_angle = 0.0",
                {"surface.contact_angle", "(0, 180)"}},
        BadCase{"dx_zero", "dx = 5e-6", "dx = 0.0", {"particles.dx", "positive"}},
        BadCase{
            "sigma_negative", "sigma = 0.050475", "sigma = -1.0", {"surface.sigma", "positive"}},
        BadCase{
            "density_zero", "density = 819.0", "density = 0.0", {"phases[].density", "positive"}},
        BadCase{"viscosity_negative",
                "viscosity = 3.16e-3",
                "viscosity = -3.16e-3",
                {"phases[].viscosity", "positive"}},
        BadCase{"region_outside",
                "radius = 0.06e-3",
                "radius = 0.3e-3",
                {"fill[]", "outside the domain"}},
        BadCase{"background_pressure_negative",
                "sound_speed = 20.0",
                "background_pressure = -5.0\nsound_speed = 20.0",
                {"eos.background_pressure", ">= 0", ":LINE:"}},
        BadCase{"walls_too_thin",
                "layers = 5",
                "layers = 2",
                {"walls.left.layers", "thinner than the kernel support"}},
        BadCase{"not_toml", "\\[surface\\]", "[surface", {"not valid TOML"}},
        BadCase{"sigma_infinite",
                "sigma = 0.050475",
                "sigma = inf",
                {"surface.sigma", "finite", ":LINE:"}},
        BadCase{"gravity_nan",
                "\\[surface\\]",
                "[gravity]\ny = nan\n[surface]",
                {"gravity.y", "finite", "nan"}},
        BadCase{"gravity_ramp_backwards",
                "\\[surface\\]",
                "[gravity]\nramp_x = 1e4\nramp_start = 2e-4\nramp_end = 1e-4\n[surface]",
                {"gravity.ramp_end", "at or after gravity.ramp_start (0.0002 s)"}},
        BadCase{"buoyancy_with_an_open_side",
                "\\[walls.top\\]\nlayers = 5",
                "[gravity]\ny = -9.81\nform = \"buoyancy\"",
                {"gravity.form", "closed box", "top side is open"}},
        BadCase{"line_friction_without_the_force_model",
                "\\[surface\\]",
                "[surface]\ncontact_model = \"angle\"\nline_friction = 0.1",
                {"surface.line_friction", "contact_model = \"force\""}},
        BadCase{"wall_support_without_the_force_model",
                "\\[surface\\]",
                "[surface]\ncontact_model = \"angle\"\nwall_support = true",
                {"surface.wall_support", "contact_model = \"force\""}},
        BadCase{"memory_over_limit",
                "\\[surface\\]",
                "[limits]\nmemory_gb = 1e-6\n[surface]",
                {"limits.memory_gb", "wall particles", "GB, over the limit"}},
        BadCase{"unknown_phase",
                "main_phase = \"oil\"",
                "main_phase = \"mercury\"",
                {"surface.main_phase", "mercury", "water, oil"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(CaseFile, SetOverridesAKeyAndIsNamedInErrors) {
  const Case c =
      LoadCase(test::CasePath("wetting"), {"surface.contact_angle=45", "fill.1.radius=5e-5"});
  EXPECT_EQ(c.params.walls[kBottom].contact_angle_deg, 45.0);
  EXPECT_EQ(c.params.fills[1].radii.x(), 5e-5);
  try {
    LoadCase(test::CasePath("wetting"), {"surface.contact_angle=200"});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set surface.contact_angle=200"), std::string::npos)
        << e.what();
  }
}

// A mistyped spacing is refused at once, with the counts, the estimate and the key to change,
// before anything is allocated (it once grew to 2 GB in 12 s with no message).
TEST(CaseFile, ASpacingThatWouldFillTheMachineIsRefusedBeforeAllocating) {
  try {
    LoadCase(test::CasePath("wetting"), {"particles.dx=1e-8"});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* piece : {"particles.dx = 1e-08 m", "1.28e+09 fluid", "GB", "limits.memory_gb"})
      EXPECT_NE(m.find(piece), std::string::npos) << "'" << piece << "' not in: " << m;
  }
  // The limit can be raised on purpose.
  EXPECT_NO_THROW(LoadCase(test::CasePath("wetting"), {"limits.memory_gb=1"}));
}

// An output interval shorter than the first step would cut every step to a row (a 1e-30 s
// interval once ran at 6 steps/s writing a row each step).
TEST(CaseFile, AnOutputIntervalBelowTheFirstStepIsRefused) {
  const fs::path dir = fs::temp_directory_path() / "droplab_tiny_interval";
  fs::remove_all(dir);
  RunOptions opt;
  opt.case_path = test::CasePath("wetting");
  opt.overrides = {"time.output_interval=1e-30"};
  opt.out_dir = dir.string();
  opt.progress = false;
  const test::Captured r = test::Capture([&] { return RunCase(opt); });
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("time.output_interval: 1e-30 s is shorter than the first time step"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(CaseFile, PaperCasesMatchTheirParticleCounts) {
  // METHOD.md section 5: fluid lattice and wall counts of the three cases.
  struct Expect {
    const char* name;
    int fluid, wall;
  };
  for (const Expect& e :
       {Expect{"tank", 3200, 1584}, Expect{"wetting", 5100, 1620}, Expect{"shear", 10000, 1000}}) {
    const Case c = LoadCase(test::CasePath(e.name));
    const Solver s(c.params);
    EXPECT_EQ(s.state().n_fluid, e.fluid) << e.name;
    EXPECT_EQ(s.state().n_wall(), e.wall) << e.name;
  }
}

// Every bound in the parameter table is enforced by the loader, with the key and the bound in
// the message: a value just outside each one is refused.
TEST(CaseFile, EveryBoundOfTheTableIsEnforced) {
  int checked = 0;
  for (const Key& k : CaseKeys()) {
    if (k.type != KeyType::kNumber && k.type != KeyType::kInteger) continue;
    if (!k.range.Bounded()) continue;
    SCOPED_TRACE(k.path);
    const double outside = std::isfinite(k.range.min)
                               ? (k.range.min_open ? k.range.min : k.range.min - 1)
                               : (k.range.max_open ? k.range.max : k.range.max + 1);
    std::string value = std::to_string(outside);
    if (k.type == KeyType::kInteger) value = std::to_string(static_cast<long>(outside));
    std::string key = k.path;
    if (const size_t at = key.find("[]"); at != std::string::npos) key.replace(at, 2, ".0");
    std::string message;
    try {
      // The wetting case has all four walls; only the shear case has an event.
      LoadCase(test::CasePath(k.array() == "events" ? "shear" : "wetting"), {key + "=" + value});
    } catch (const InputError& e) {
      message = e.what();
    }
    EXPECT_NE(message.find(k.path), std::string::npos) << message;
    EXPECT_NE(message.find(k.range.Text(k.type == KeyType::kInteger ? "whole number" : "number")),
              std::string::npos)
        << message;
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

// What `droplab keys` prints is the table: every key once, with its default.
TEST(CaseFile, KeysTableListsEveryKeyWithItsDefault) {
  const std::string md = CaseKeysMarkdown();
  for (const Key& k : CaseKeys()) {
    const std::string row = "| `" + k.path + "` |";
    const size_t at = md.find(row);
    ASSERT_NE(at, std::string::npos) << k.path;
    EXPECT_EQ(md.find(row, at + 1), std::string::npos) << k.path << " twice";
    EXPECT_NE(md.find(k.DefaultText(), at), std::string::npos) << k.path;
  }
  // Defaults are Params' own (engine/params.h), not a copy.
  EXPECT_EQ(FindKey("particles.h_over_dx")->DefaultText(), "1.5");
  EXPECT_EQ(FindKey("surface.wall_colour")->DefaultText(), "\"contact_angle\"");
}

}  // namespace
}  // namespace droplab
