// The facts of a run's page from summary.json alone (no rendering): where the motion's own end,
// demand_rest_s, is shown, and how a summary without it reads.
#include "page/run_page.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mrtsltp::report::detail {
namespace {

using Facts = std::vector<std::pair<std::string, std::string>>;
using ::testing::Contains;
using ::testing::Key;
using ::testing::Not;
using ::testing::Pair;

RunSummary summary() {
  RunSummary s;
  s.scenario = "x";
  s.model = "/m.xml";
  s.duration_s = 1.25;
  return s;
}

// The fact after the one named `name`, which must be there.
std::pair<std::string, std::string> after(const Facts& facts, const std::string& name) {
  for (std::size_t i = 0; i + 1 < facts.size(); ++i) {
    if (facts[i].first == name) return facts[i + 1];
  }
  ADD_FAILURE() << "no fact '" << name << "' with one after it";
  return {};
}

TEST(RunPage, DemandAtRestIsShownBesideTheDuration) {
  RunSummary s = summary();
  s.demand_rest_s = 0.9375;
  const Facts facts = run_page(s, {}).facts;
  EXPECT_THAT(facts, Contains(Pair("duration", "1.250 s")));
  EXPECT_EQ(after(facts, "duration"),
            std::make_pair(std::string("demand at rest"), std::string("0.938 s")));
}

// Null in a summary with the settling figures: the run did not end at rest. Absent from an older
// summary without them: not shown at all.
TEST(RunPage, DemandAtRestNullShowsADashAndAbsentIsLeftOut) {
  RunSummary s = summary();
  s.max_torque_ratio = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
  EXPECT_EQ(after(run_page(s, {}).facts, "duration"),
            std::make_pair(std::string("demand at rest"), std::string("-")));
  EXPECT_THAT(run_page(summary(), {}).facts, Not(Contains(Key("demand at rest"))));
}

// Null in summary.json: a run that recorded no cycle did not measure its duration.
TEST(RunPage, ADurationNotMeasuredShowsADash) {
  RunSummary s = summary();
  s.duration_s.reset();
  EXPECT_THAT(run_page(s, {}).facts, Contains(Pair("duration", "-")));
}

}  // namespace
}  // namespace mrtsltp::report::detail
