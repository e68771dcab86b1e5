// What the record holds: whole cycles only, one following error (the recorded command minus actual
// is the drive's own 0x60F4), and around a fault: the controller's preset freezes when the fault is
// detected (the controller sends no more), while the record goes on with what the drives were
// commanded on their quick stop ramp, and the planned cycles end there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mrtsltp/robot/path.hpp"
#include "mrtsltp/sim/control/simulation.hpp"
#include "paper_scenario.hpp"
#include "recorder.hpp"

namespace mrtsltp::sim {
namespace {

// The paper's fast line with joint 2 blocked at 0.2 s.
RunRecord blocked_joint_run() {
  Scenario s = paper_scenario();
  s.faults.push_back({FaultInjection::Kind::BlockJoint, 0.2, 1, 0});
  return simulate(s, robot::paper_joint_path("5.2-line"));
}

TEST(Recorder, AfterAFaultThePresetFreezesAndTheDrivesBrakingIsRecorded) {
  const RunRecord r = blocked_joint_run();
  ASSERT_EQ(r.end, RunEnd::Fault);
  ASSERT_FALSE(r.faults.empty());
  const std::size_t planned = r.planned_cycles;
  ASSERT_GT(planned, 0u);
  ASSERT_LT(planned + 20, r.t.size());
  // The planned cycles end with the cycle in which the fault was detected.
  EXPECT_NEAR(r.t[planned - 1], r.faults.front().time_s, 1e-12);
  // From there on the preset is the last one sent ...
  for (std::size_t k = planned; k < r.t.size(); ++k) ASSERT_EQ(r.preset[k], r.preset[planned - 1]);
  // ... while a free joint's drive demand brakes on the quick stop ramp to rest, and the record
  // holds the ramp: it moves on after the freeze, then stands.
  Eigen::Index fastest = 0;  // the free joint moving fastest when the fault came
  (r.command[planned - 1] - r.command[planned - 2]).cwiseAbs().maxCoeff(&fastest);
  ASSERT_NE(fastest, 1) << "joint 2 is the blocked one";
  EXPECT_NE(r.command[planned + 5](fastest), r.command[planned + 4](fastest));
  EXPECT_EQ(r.command.back()(fastest), r.command[r.t.size() - 2](fastest));
  EXPECT_TRUE(r.ended_at_rest);
}

// One following error: trajectory.csv's cmd - act is the drive's own 0x60F4 (drives.csv) on every
// row where the drive controls its axis, through a fault and its quick stop too.
TEST(Recorder, TheRecordedErrorIsTheDrivesFollowingError) {
  const RunRecord r = blocked_joint_run();
  ASSERT_EQ(r.end, RunEnd::Fault);
  std::size_t compared = 0;
  double largest = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    for (int j = 0; j < 6; ++j) {
      // Operation enabled (0x27), Quick stop active (0x07) or Fault reaction active (0x0F): the
      // drive commands its axis; in the other states it reports 0.
      const int state = r.statusword[k][static_cast<std::size_t>(j)] & 0x6F;
      if (state != 0x27 && state != 0x07 && state != 0x0F) continue;
      ++compared;
      const double recorded = r.command[k](j) - r.actual[k](j);
      largest = std::max(largest, std::abs(recorded));
      ASSERT_NEAR(r.following_error[k](j), recorded, 1e-12) << "row " << k << " joint " << j + 1;
    }
  }
  EXPECT_GE(compared, 6 * r.planned_cycles) << "every axis on every planned row at least";
  EXPECT_GT(largest, 1e-3) << "the blocked joint's error is compared too";
}

// A run cut short while finish_row appended a cycle (its first `cut` columns have the row, the
// others not): only the whole cycles are kept, unchanged, with the planned cycles among them.
TEST(Recorder, ARunCutShortInsideARowKeepsItsWholeCycles) {
  constexpr std::size_t kColumns = 9, kWhole = 7;
  for (std::size_t cut = 0; cut <= kColumns; ++cut) {
    for (const std::size_t planned : {std::size_t{3}, kWhole, kWhole + 1}) {
      RunRecord r;
      for (std::size_t k = 0; k < kWhole + 1; ++k) {
        const auto row = static_cast<double>(k);
        // The order of finish_row's appends.
        const bool all = k < kWhole;
        std::size_t column = 0;
        const auto has = [&] { return all || column++ < cut; };
        if (has()) r.t.push_back(row * 1e-3);
        if (has()) r.preset.push_back(robot::Vector6d::Constant(row));
        if (has()) r.command.push_back(robot::Vector6d::Constant(row + 0.1));
        if (has()) r.actual.push_back(robot::Vector6d::Constant(row + 0.2));
        if (has()) r.load.push_back(robot::Vector6d::Constant(row + 0.3));
        if (has()) r.torque.push_back(robot::Vector6d::Constant(row + 0.4));
        if (has()) r.statusword.push_back({});
        if (has()) r.error_code.push_back({});
        if (has()) r.following_error.push_back(robot::Vector6d::Constant(row + 0.5));
      }
      r.planned_cycles = planned;
      Recorder::keep_whole_cycles(r);
      const std::size_t whole = cut == kColumns ? kWhole + 1 : kWhole;
      SCOPED_TRACE("cut after column " + std::to_string(cut));
      for (const std::size_t n :
           {r.t.size(), r.preset.size(), r.command.size(), r.actual.size(), r.load.size(),
            r.torque.size(), r.statusword.size(), r.error_code.size(), r.following_error.size()})
        EXPECT_EQ(n, whole);
      EXPECT_EQ(r.planned_cycles, std::min(planned, whole));
      for (std::size_t k = 0; k < whole; ++k) {
        EXPECT_EQ(r.t[k], static_cast<double>(k) * 1e-3);
        EXPECT_EQ(r.following_error[k](0), static_cast<double>(k) + 0.5);
      }
    }
  }
}

}  // namespace
}  // namespace mrtsltp::sim
