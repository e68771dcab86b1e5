// The one "did you mean" rule: a name without its unit suffix, else a near typo; nothing far.
#include "mrtsltp/io/suggestion.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace mrtsltp::io {
namespace {

const std::vector<std::string> kKnown = {"speed_mm_s", "accel_mm_s2", "watchdog", "paper-bench"};

TEST(Suggestion, ANameWithoutItsUnitSuffixOrPartGetsIt) {
  EXPECT_EQ(nearest_name("speed", kKnown), "speed_mm_s");
  EXPECT_EQ(nearest_name("accel", kKnown), "accel_mm_s2");
  // A dotted figure of runs.json (`run --tolerance`) without its part.
  EXPECT_EQ(nearest_name("max_joint_error_rad", {"duration_s", "max_joint_error_rad.overall"}),
            "max_joint_error_rad.overall");
  EXPECT_EQ(nearest_name("speed_m", kKnown), std::nullopt) << "a part of a word is no suffix";
}

TEST(Suggestion, ATypoWithinAThirdOfItsLengthGetsTheNearestName) {
  EXPECT_EQ(nearest_name("watchdgo", kKnown), "watchdog");       // a swap of neighbours: 1 edit
  EXPECT_EQ(nearest_name("paper-bnch", kKnown), "paper-bench");  // a deletion
  EXPECT_EQ(nearest_name("wtchdg", kKnown), "watchdog");         // 2 edits in 6 characters
  EXPECT_EQ(did_you_mean("watchdgo", kKnown), "; did you mean 'watchdog'?");
}

TEST(Suggestion, NothingFarIsSuggested) {
  EXPECT_EQ(nearest_name("wtchd", kKnown), std::nullopt);  // 3 edits in 5 characters
  EXPECT_EQ(nearest_name("payload", kKnown), std::nullopt);
  EXPECT_EQ(nearest_name(std::string(100000, 'x'), kKnown), std::nullopt);
  EXPECT_EQ(did_you_mean("payload", kKnown), "");
  EXPECT_EQ(nearest_name("speed", {}), std::nullopt);
}

}  // namespace
}  // namespace mrtsltp::io
