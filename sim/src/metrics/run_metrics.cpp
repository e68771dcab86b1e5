#include "mrtsltp/sim/metrics/run_metrics.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "mrtsltp/robot/kinematics.hpp"

namespace mrtsltp::sim {

namespace {

constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

ThresholdResult at_most(const std::string& name, double limit, double value, const char* unit) {
  std::ostringstream d;
  d << value << " " << unit << (value <= limit ? " <= " : " > ") << limit << " " << unit;
  return {name, limit, value, value <= limit, d.str()};
}

// The fault the run must (or must not) end with, and that it ended at rest.
ThresholdResult fault_check(const Scenario& scenario, const RunRecord& record) {
  const std::optional<FaultKind>& expected = scenario.thresholds.expected_fault;
  const std::string seen = record.faults.empty() ? "" : fault_kind_name(record.faults.front().kind);
  ThresholdResult r{"expected_fault", kNotApplicable, kNotApplicable, false, ""};
  if (!expected) {
    r.passed = record.faults.empty();
    r.detail = r.passed ? "no fault" : "unexpected fault: " + seen;
  } else {
    r.passed = !record.faults.empty() && record.faults.front().kind == *expected &&
               record.end == RunEnd::Fault;
    r.detail = std::string("expected ") + fault_kind_name(*expected) +
               " ending in a controlled stop; got " +
               (seen.empty() ? std::string("no fault") : seen) + ", run ended " +
               run_end_name(record.end);
  }
  return r;
}

}  // namespace

RunMetrics evaluate(const Scenario& scenario, const RunRecord& record) {
  RunMetrics m;
  const robot::RobotDescription& arm = robot::paper_robot();
  const std::size_t n = record.t.size();
  m.command_tcp_mm.reserve(n);
  m.actual_tcp_mm.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    m.max_joint_error_rad =
        m.max_joint_error_rad.cwiseMax((record.actual[k] - record.command[k]).cwiseAbs());
    m.command_tcp_mm.push_back(robot::forward_kinematics(arm, record.command[k]).translation());
    m.actual_tcp_mm.push_back(robot::forward_kinematics(arm, record.actual[k]).translation());
    m.max_cartesian_error_mm =
        std::max(m.max_cartesian_error_mm, (m.actual_tcp_mm[k] - m.command_tcp_mm[k]).norm());
  }
  m.max_joint_error_overall_rad = m.max_joint_error_rad.maxCoeff();
  // Velocity and acceleration of the preset by finite differences at the control period.
  const double T = scenario.planner.options.period;
  for (std::size_t k = 1; k < n; ++k) {
    const robot::Vector6d v = (record.preset[k] - record.preset[k - 1]) / T;
    m.max_velocity_ratio = m.max_velocity_ratio.cwiseMax(
        v.cwiseAbs().cwiseQuotient(robot::Vector6d(scenario.limits.max_velocity)));
    if (k + 1 == n) break;
    const robot::Vector6d a =
        (record.preset[k + 1] - 2 * record.preset[k] + record.preset[k - 1]) / (T * T);
    m.max_acceleration_ratio = m.max_acceleration_ratio.cwiseMax(
        a.cwiseAbs().cwiseQuotient(robot::Vector6d(scenario.limits.max_acceleration)));
  }

  const Thresholds& th = scenario.thresholds;
  if (th.max_joint_error_rad)
    m.thresholds.push_back(at_most("max_joint_error_rad", *th.max_joint_error_rad,
                                   m.max_joint_error_overall_rad, "rad"));
  if (th.max_cartesian_error_mm)
    m.thresholds.push_back(at_most("max_cartesian_error_mm", *th.max_cartesian_error_mm,
                                   m.max_cartesian_error_mm, "mm"));
  if (th.max_vel_ratio)
    m.thresholds.push_back(
        at_most("max_vel_ratio", *th.max_vel_ratio, m.max_velocity_ratio.maxCoeff(), ""));
  if (th.max_acc_ratio)
    m.thresholds.push_back(
        at_most("max_acc_ratio", *th.max_acc_ratio, m.max_acceleration_ratio.maxCoeff(), ""));
  if (th.max_duration_s)
    m.thresholds.push_back(at_most("max_duration_s", *th.max_duration_s, record.duration_s, "s"));
  m.thresholds.push_back(fault_check(scenario, record));
  if (record.end == RunEnd::Error) {
    m.thresholds.push_back({"completes", kNotApplicable, kNotApplicable, false,
                            "the run stopped with an error: " + record.error});
  }
  if (record.end == RunEnd::Timeout) {
    m.thresholds.push_back({"ends_at_rest", kNotApplicable, kNotApplicable, false,
                            "the run had not ended after max_sim_time_s"});
  }
  m.passed = true;
  for (const ThresholdResult& r : m.thresholds) m.passed = m.passed && r.passed;
  return m;
}

}  // namespace mrtsltp::sim
