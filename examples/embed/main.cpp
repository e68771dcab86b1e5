// The planner embedded in a controller's 1 ms loop: positions stream in as the look-ahead window
// has room for them (here generated on the fly, as a CAM program or a teleoperation device would
// send them), one sample comes out per interpolation period, and an operator's feed override
// arrives while moving. Prints t,q1,q2,q3 per period.
#include <cmath>
#include <cstdio>

#include "mrtsltp/planner/position_source.hpp"
#include "mrtsltp/planner/realtime.hpp"

namespace {

// 200 points around a helix of three axes (radians), fed at 1 rad/s.
class Helix final : public mrtsltp::planner::PositionSource {
 public:
  bool exhausted() override { return next_ > kPoints; }
  const Eigen::VectorXd* next(double& feed) override {
    const double a = 2 * M_PI * next_ / kPoints;
    point_ << std::cos(a) - 1, std::sin(a), 0.2 * a;
    feed = 1.0;
    ++next_;
    return &point_;
  }

 private:
  static constexpr int kPoints = 200;
  int next_ = 1;  // the planner starts at point 0, (0, 0, 0)
  Eigen::VectorXd point_ = Eigen::VectorXd::Zero(3);
};

}  // namespace

int main() {
  using namespace mrtsltp::planner;
  const AxisLimits limits{Eigen::Vector3d(2, 2, 2), Eigen::Vector3d(10, 10, 10)};  // rad/s, rad/s^2
  PlannerOptions options;
  options.lookahead = 50;  // k segments
  options.period = 0.001;  // T = 1 ms
  RealtimePlanner planner(limits, options, Eigen::Vector3d::Zero());
  Helix source;
  Eigen::VectorXd q(3);
  std::printf("t,q1,q2,q3\n");
  for (;;) {                       // once per period
    fill_window(planner, source);  // append while the window has room; finish() at the end
    const double t = planner.next_sample_time();
    if (t >= 2.0 && planner.feed_override() == 1)
      planner.set_feed_override(0.5);  // the operator's knob
    const PlannerStatus status = planner.next_sample(q);
    std::printf("%.3f,%.9f,%.9f,%.9f\n", t, q[0], q[1], q[2]);
    if (status == PlannerStatus::Finished) break;
  }
  return 0;
}
