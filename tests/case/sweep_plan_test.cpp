// The runs of a sweep: lists and ranges of values, their product in --set order, the runs'
// folder names, and what is refused (with the option named) before any run.
#include "app/case/sweep_plan.h"

#include <gtest/gtest.h>

#include "app/case/input_error.h"

namespace droplab {
namespace {

TEST(SweepPlan, ListsAndRanges) {
  EXPECT_EQ(ParseSweepSet("surface.contact_angle=30,60,90").values,
            (std::vector<std::string>{"30", "60", "90"}));
  EXPECT_EQ(ParseSweepSet("surface.contact_angle=30:150:30").values,
            (std::vector<std::string>{"30", "60", "90", "120", "150"}));
  // Each value from the start, not by adding rounded steps: 0.3, not 0.30000000000000004.
  EXPECT_EQ(ParseSweepSet("surface.sigma=0.1:0.3:0.1").values,
            (std::vector<std::string>{"0.1", "0.2", "0.3"}));
  EXPECT_EQ(ParseSweepSet("a=3:1:-1").values, (std::vector<std::string>{"3", "2", "1"}));
  EXPECT_EQ(ParseSweepSet("a=0:1:0.4").values, (std::vector<std::string>{"0", "0.4", "0.8"}));
  EXPECT_EQ(ParseSweepSet("diagnostics.wall=left").values, (std::vector<std::string>{"left"}));
  EXPECT_EQ(ParseSweepSet("diagnostics.wall=left").key, "diagnostics.wall");
}

TEST(SweepPlan, EveryCombinationFirstKeySlowest) {
  const std::vector<SweepRun> runs =
      ExpandSweep({ParseSweepSet("a=1,2"), ParseSweepSet("b=x,y,z")});
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].name, "a=1,b=x");
  EXPECT_EQ(runs[2].name, "a=1,b=z");
  EXPECT_EQ(runs[3].name, "a=2,b=x");
  EXPECT_EQ(runs[5].overrides, (std::vector<std::string>{"a=2", "b=z"}));
  EXPECT_EQ(runs[5].values, (std::vector<std::string>{"2", "z"}));
}

TEST(SweepPlan, BadListsAreRefusedWithTheOptionNamed) {
  const struct {
    std::string set, says;
  } cases[] = {
      {"surface.contact_angle", "expected KEY=LIST"},
      {"=30", "expected KEY=LIST"},
      {"a=", "the list is empty"},
      {"a=1,,2", "an empty value"},
      {"a=1,", "an empty value"},
      {"a=1:2", "expected start:stop:step"},
      {"a=1:x:1", "expected start:stop:step"},
      {"a=1:2:0", "must be non-zero"},
      {"a=2:1:1", "lead from start to stop"},
      {"a=0:1:1e-9", "more than 10000 values"},
      {"a=x/y", "cannot hold a '/'"},
  };
  for (const auto& c : cases) {
    try {
      ParseSweepSet(c.set);
      ADD_FAILURE() << c.set << " was taken";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("--set " + c.set), std::string::npos) << m;
      EXPECT_NE(m.find(c.says), std::string::npos) << m;
    }
  }
  EXPECT_THROW(ExpandSweep({ParseSweepSet("a=1:200:1"), ParseSweepSet("b=1:200:1")}), InputError);
}

}  // namespace
}  // namespace droplab
