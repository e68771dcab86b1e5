// The real-time claim of the planner (README, realtime.hpp): after construction, nothing on the
// per-period path allocates: append() while the window has room, finish(), every command
// (override, stop, resume), next_sample(), and buffers 3 and 4 (SampleFifo, SFilter) around them.
// Counted with the global operator new of this binary (counting_new.cpp) over random polylines and
// random command sequences whose times start at 0, with fixed and adaptive windows.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "counting_new.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "mrtsltp/planner/s_filter.hpp"
#include "mrtsltp/planner/sample_fifo.hpp"

namespace mrtsltp::planner {
namespace {

using mrtsltp::testing::allocations;

// The contract, in the type: next_sample() is declared noexcept.
using NoexceptNextSample = PlannerStatus (RealtimePlanner::*)(Eigen::Ref<Eigen::VectorXd>) noexcept;
static_assert(std::is_same_v<decltype(&RealtimePlanner::next_sample), NoexceptNextSample>,
              "next_sample() is noexcept");

struct Case {
  int axes = 6;
  PlannerOptions options;
  std::vector<Eigen::VectorXd> points;  // the first is the start
  std::vector<double> feeds;            // per appended point
};

Case random_case(std::mt19937_64& rng, int index) {
  std::uniform_int_distribution<int> axes(1, 6), count(2, 300);
  std::uniform_real_distribution<double> step(-0.3, 0.3), unit(0, 1);
  Case c;
  c.axes = axes(rng);
  const int k_choice = index % 4;
  c.options.lookahead = k_choice == 0 ? kAdaptiveLookahead : k_choice == 1 ? 1 : 1 + index % 60;
  c.options.measure_replan_time = index % 2 == 0;  // as the simulated controller runs it
  if (index % 3 == 0) c.options.corner_tolerance = 0.01;
  const int n = count(rng);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(c.axes);
  c.points.push_back(q);
  for (int i = 1; i < n; ++i) {
    for (int j = 0; j < c.axes; ++j) q[j] += unit(rng) < 0.2 ? 0.0 : step(rng);
    if (unit(rng) < 0.05) q = c.points.back();  // a repeated point, merged
    c.points.push_back(q);
    c.feeds.push_back(unit(rng) < 0.3 ? std::numeric_limits<double>::infinity()
                                      : 0.05 + 3 * unit(rng));
  }
  return c;
}

// A command at some sample: override, stop or resume, the first ones from t = 0.
struct TimedCommand {
  std::int64_t sample;
  int kind;  // 0 override, 1 stop, 2 resume
  double factor;
};

std::vector<TimedCommand> random_commands(std::mt19937_64& rng) {
  std::uniform_int_distribution<std::int64_t> at(0, 3000);
  std::uniform_int_distribution<int> kind(0, 2), count(0, 8);
  std::uniform_real_distribution<double> factor(RealtimePlanner::kMinFeedOverride, 3);
  std::vector<TimedCommand> commands;
  const int n = count(rng);
  for (int i = 0; i < n; ++i) commands.push_back({i == 0 ? 0 : at(rng), kind(rng), factor(rng)});
  std::sort(commands.begin(), commands.end(),
            [](const TimedCommand& a, const TimedCommand& b) { return a.sample < b.sample; });
  // Back to full speed and a final resume, so that every run finishes soon after.
  commands.push_back({3500, 0, 1});
  commands.push_back({3500, 2, 1});
  return commands;
}

TEST(PlannerAllocation, NothingAfterConstructionAllocates) {
  mrtsltp::testing::expect_counter_sees_allocations();
  std::mt19937_64 rng(12);
  const AxisLimits six{Eigen::VectorXd::Constant(6, 2.0), Eigen::VectorXd::Constant(6, 10.0)};
  int runs = 0;
  std::int64_t samples_total = 0, commands_total = 0;
  for (int index = 0; index < 200; ++index) {
    SCOPED_TRACE(index);
    const Case c = random_case(rng, index);
    const std::vector<TimedCommand> commands = random_commands(rng);
    const AxisLimits limits{six.max_velocity.head(c.axes), six.max_acceleration.head(c.axes)};
    RealtimePlanner planner(limits, c.options, c.points.front());
    SampleFifo fifo(c.axes, 50);
    SFilter filter(1 + index % 20, c.points.front());
    Eigen::VectorXd sample(c.axes), preset(c.axes);

    const long start = allocations();
    std::size_t next_point = 1, next_command = 0;
    bool finished_stream = false;
    PlannerStatus status = PlannerStatus::Working;
    std::int64_t k = 0;
    for (; status != PlannerStatus::Finished && k < 2'000'000; ++k) {
      while (!finished_stream && planner.can_append()) {
        if (next_point == c.points.size()) {
          planner.finish();
          finished_stream = true;
        } else {
          planner.append(c.points[next_point], c.feeds[next_point - 1]);
          ++next_point;
        }
      }
      for (; next_command < commands.size() && commands[next_command].sample <= k; ++next_command) {
        const TimedCommand& command = commands[next_command];
        if (command.kind == 0) planner.set_feed_override(command.factor);
        if (command.kind == 1) planner.stop();
        if (command.kind == 2 && planner.stop_requested()) planner.resume();
        ++commands_total;
      }
      status = planner.next_sample(sample);
      fifo.push(sample);
      fifo.pop(sample);
      filter.push(sample, preset);
    }
    const long allocated = allocations() - start;
    ASSERT_EQ(status, PlannerStatus::Finished) << "after " << k << " samples";
    EXPECT_EQ(allocated, 0) << "over " << k << " samples, window " << c.options.lookahead << ", "
                            << c.axes << " axes";
    ++runs;
    samples_total += k;
  }
  EXPECT_EQ(runs, 200);
  EXPECT_GT(samples_total, 100000);
  EXPECT_GT(commands_total, 200);
}

}  // namespace
}  // namespace mrtsltp::planner
