// Limits for which the plan cannot be represented are refused (issue 11: --vmax 1e-300 planned
// no motion at all): both sides of each condition the planner checks (limits.hpp, realtime.cpp).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "mrtsltp/planner/realtime.hpp"

namespace mrtsltp::planner {
namespace {

AxisLimits one_axis(double v, double a) {
  return AxisLimits{Eigen::VectorXd::Constant(1, v), Eigen::VectorXd::Constant(1, a)};
}

TEST(Representability, TheLowestSpeedSquaresToANormalDoubleAtTheLowestOverride) {
  const double v = kMinRepresentableSpeed;
  EXPECT_NEAR(v, 1.4916681462400413e-151, 1e-160);
  EXPECT_TRUE(speed_is_representable(v * (1 + 1e-12)));
  EXPECT_FALSE(speed_is_representable(v * (1 - 1e-12)));
  const double above = v * (1 + 1e-12), below = v * (1 - 1e-12);
  EXPECT_GE(std::pow(RealtimePlanner::kMinFeedOverride * above, 2), DBL_MIN);
  EXPECT_LT(std::pow(RealtimePlanner::kMinFeedOverride * below, 2), DBL_MIN);
  EXPECT_TRUE(speed_is_representable(std::numeric_limits<double>::infinity()));  // no feed
}

TEST(Representability, AVelocityLimitBelowItIsRefused) {
  const Eigen::VectorXd start = Eigen::VectorXd::Zero(1);
  EXPECT_NO_THROW(RealtimePlanner(one_axis(kMinRepresentableSpeed * (1 + 1e-12), 1), {}, start));
  EXPECT_THROW(RealtimePlanner(one_axis(kMinRepresentableSpeed * (1 - 1e-12), 1), {}, start),
               std::invalid_argument);
  EXPECT_THROW(RealtimePlanner(one_axis(1e-300, 1), {}, start), std::invalid_argument);
}

TEST(Representability, AFeedBelowItIsRefused) {
  // A period long enough that the duration condition below holds for the slowest segment.
  PlannerOptions options;
  options.period = 1e300;
  for (const double factor : {1 - 1e-12, 1 + 1e-12}) {
    RealtimePlanner planner(one_axis(1, 1), options, Eigen::VectorXd::Zero(1));
    const Eigen::VectorXd end = Eigen::VectorXd::Constant(1, 1.0);
    if (factor < 1) {
      EXPECT_THROW(planner.append(end, kMinRepresentableSpeed * factor), std::invalid_argument);
    } else {
      EXPECT_NO_THROW(planner.append(end, kMinRepresentableSpeed * factor));
    }
  }
}

// The slowest traversal of a segment, rest to rest at the lowest override, must last at most 2^53
// periods: L / (1e-3 V) + 1e-3 V / A <= 2^53 T. With V = 1, A = 1e300 and T = 1 ms the bound is
// L <= 2^53 * 1e-6 = 9.007e9.
TEST(Representability, ASegmentTooLongForTheSampleClockIsRefused) {
  const double bound = 9007199254740992.0 * 1e-3 * RealtimePlanner::kMinFeedOverride;
  for (const double factor : {1 - 1e-9, 1 + 1e-9}) {
    RealtimePlanner planner(one_axis(1, 1e300), {}, Eigen::VectorXd::Zero(1));
    const Eigen::VectorXd end = Eigen::VectorXd::Constant(1, bound * factor);
    if (factor < 1) {
      EXPECT_NO_THROW(planner.append(end));
    } else {
      EXPECT_THROW(planner.append(end), std::invalid_argument);
    }
  }
  // The same limit through a small A_max: 1e-3 / A <= 2^53 T when A >= 1e-3 / (2^53 * 1e-3).
  const double a = 1 / 9007199254740992.0;
  for (const double factor : {1 + 1e-6, 1 - 1e-6}) {
    RealtimePlanner planner(one_axis(1, a * factor), {}, Eigen::VectorXd::Zero(1));
    const Eigen::VectorXd end = Eigen::VectorXd::Constant(1, 1e-9);
    if (factor > 1) {
      EXPECT_NO_THROW(planner.append(end));
    } else {
      EXPECT_THROW(planner.append(end), std::invalid_argument);
    }
  }
}

}  // namespace
}  // namespace mrtsltp::planner
