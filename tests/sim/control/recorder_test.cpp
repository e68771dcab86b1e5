// What the record holds around a fault: the controller's preset freezes when the fault is
// detected (the controller sends no more), while the record goes on with what the drives were
// commanded on their quick stop ramp, and the planned cycles end there.
#include <gtest/gtest.h>

#include "mrtsltp/robot/path.hpp"
#include "mrtsltp/sim/control/simulation.hpp"

namespace mrtsltp::sim {
namespace {

TEST(Recorder, AfterAFaultThePresetFreezesAndTheDrivesBrakingIsRecorded) {
  Scenario s;
  s.name = "test";
  s.model_file = std::string(MRTSLTP_SOURCE_DIR) + "/models/robot6.xml";
  s.limits = {Eigen::VectorXd::Constant(6, 4.0), Eigen::VectorXd::Constant(6, 30.0)};
  s.planner.filter_taps = 50;
  s.faults.push_back({FaultInjection::Kind::BlockJoint, 0.2, 1, 0});
  const RunRecord r = simulate(s, robot::paper_joint_path("5.2-line"));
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

}  // namespace
}  // namespace mrtsltp::sim
