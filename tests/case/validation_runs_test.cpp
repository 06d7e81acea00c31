// The validation runs as data (cases/validation/, app/case/validation_runs.h): the repository's
// files read into the runs `droplab validate` and the physics tests make, and a folder with a
// mistake refused with a message that names the file, the line and the key.
#include "app/case/validation_runs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "app/case/input_error.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

TEST(ValidationRuns, TheRepositorysRunsReadWithTheirVariantsAndStarts) {
  const std::vector<ValidationRun>& runs = ValidationRuns(test::CasesDir());
  std::set<std::string> before;
  int pinned = 0;
  for (const ValidationRun& r : runs) {
    EXPECT_TRUE(fs::is_regular_file(test::CasesDir() + "/" + r.case_name + ".toml")) << r.name;
    EXPECT_FALSE(r.compared.empty()) << r.name;
    if (!r.restart_from.empty()) {
      EXPECT_TRUE(before.count(r.restart_from)) << r.name;
    }
    EXPECT_TRUE(before.insert(r.name).second) << r.name << " twice";
    pinned += !r.pins.empty();
  }
  EXPECT_GT(pinned, 10);
  // A variant: the suffix, its base's settings and then its own, its start's own variant.
  const ValidationRun& base = FindValidationRun(test::CasesDir(), "hysteresis_receding");
  const ValidationRun& fine = FindValidationRun(test::CasesDir(), "hysteresis_receding_fine");
  EXPECT_EQ(fine.restart_from, "hysteresis_advancing_fine");
  ASSERT_EQ(fine.overrides.size(), base.overrides.size() + 1);
  EXPECT_EQ(fine.overrides.back(), "particles.dx=2.5e-6");
  EXPECT_EQ(fine.why, base.why + "; twice the paper's resolution");
  EXPECT_TRUE(fine.pins.empty());
  // A variant of one run, named.
  EXPECT_EQ(FindValidationRun(test::CasesDir(), "wetting_60_friction_fine_force").case_name,
            "wetting");
  // The pins of a variant's run.
  EXPECT_EQ(FindValidationRun(test::CasesDir(), "wetting_60_force").pins.size(), 4u);
  EXPECT_THROW(FindValidationRun(test::CasesDir(), "no_such_run"), InputError);
}

// A folder of cases with validation/index.toml and one family file holding `family`.
std::string Folder(const std::string& name, const std::string& family,
                   const std::string& extra_file = "") {
  const fs::path dir = test::TempOut(name);
  fs::create_directories(dir / "validation");
  fs::copy_file(test::CasePath("wetting"), dir / "wetting.toml");
  std::ofstream(dir / "validation" / "index.toml") << "families = [\"drops\"]\n";
  std::ofstream(dir / "validation" / "drops.toml") << family;
  if (!extra_file.empty()) std::ofstream(dir / "validation" / extra_file) << "";
  return dir.string();
}

std::string Message(const std::string& cases) {
  try {
    ValidationRuns(cases);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char kRun[] = R"([[run]]
name = "drop"
case = "wetting"
set = ["time.end=1e-5"]
compare = ["contact_length"]
why = "a drop"
)";

TEST(ValidationRuns, AFolderThatReadsGivesItsRuns) {
  const std::string cases = Folder("validation_ok", std::string(kRun) + R"(
[[run]]
variant = "_fine"
of = ["drop"]
set = ["particles.dx=2.5e-6"]
why = "finer"
pins.drop_fine = { contact_length = -0.01 }
)");
  const std::vector<ValidationRun>& runs = ValidationRuns(cases);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].name, "drop_fine");
  EXPECT_EQ(runs[1].why, "a drop; finer");
  ASSERT_EQ(runs[1].pins.size(), 1u);
  EXPECT_EQ(runs[1].pins[0].error, -0.01);
}

TEST(ValidationRuns, MistakesAreRefusedNamingFileLineAndKey) {
  const std::string drops = "/validation/drops.toml:";
  struct Case {
    const char* name;
    std::string text, expected;
  } cases[] = {
      {"unknown_key", std::string(kRun) + "colour = 1\n", drops + "7: colour: unknown key"},
      {"no_case", R"([[run]]
name = "drop"
case = "puddle"
compare = ["contact_length"]
why = "a drop"
)",
       drops + "3: case: no case file"},
      {"twice", std::string(kRun) + kRun, drops + "7: name: \"drop\" is declared twice"},
      {"unknown_base", std::string(kRun) + R"(
[[run]]
variant = "_fine"
of = ["puddle"]
set = ["particles.dx=2.5e-6"]
why = "finer"
)",
       drops + "10: of: \"puddle\" is not a run declared before it"},
      {"late_start", R"([[run]]
name = "after"
case = "wetting"
start = "drop"
compare = ["contact_length"]
why = "from the drop"
)" + std::string(kRun),
       drops + "1: start: after starts from \"drop\", which is not a run declared before it"},
      {"pin_not_compared", std::string(kRun) + "pins = { height = 0.01 }\n",
       drops + "7: pins.height: not among the quantities the run compares"},
      {"no_compare", R"([[run]]
name = "drop"
case = "wetting"
why = "a drop"
)",
       drops + "1: compare: missing"},
      {"bad_toml", "[[run]\n", drops + "1:"},
  };
  for (const Case& c : cases) {
    const std::string cases_dir = Folder(std::string("validation_") + c.name, c.text);
    const std::string message = Message(cases_dir);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << c.name << ": " << message << "\nexpected: " << c.expected;
  }
  const std::string unlisted = Folder("validation_unlisted", kRun, "extra.toml");
  EXPECT_NE(Message(unlisted).find("extra.toml: not listed in"), std::string::npos)
      << Message(unlisted);
}

}  // namespace
}  // namespace droplab
