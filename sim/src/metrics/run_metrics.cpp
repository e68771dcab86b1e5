#include "mrtsltp/sim/metrics/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "mrtsltp/robot/kinematics.hpp"
#include "mrtsltp/sim/metrics/distinct_numbers.hpp"
#include "mrtsltp/sim/metrics/intended_path.hpp"
#include "mrtsltp/sim/metrics/settling.hpp"

namespace mrtsltp::sim {

namespace {

constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

ThresholdResult at_most(const std::string& name, double limit, double value, const char* unit) {
  std::ostringstream d;
  if (std::isnan(value)) {
    d << "not measured in this run (" << name << " <= " << limit << " " << unit
      << " cannot be shown)";
  } else {
    const auto [value_text, limit_text] = distinct_numbers(value, limit);
    d << value_text << " " << unit << (value <= limit ? " <= " : " > ") << limit_text << " "
      << unit;
  }
  return {name, limit, value, value <= limit, d.str()};
}

// The fault the run must (or must not) end with.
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

ThresholdResult rest_check(const RunRecord& record) {
  ThresholdResult r{"must_end_at_rest", kNotApplicable, kNotApplicable, record.ended_at_rest, ""};
  r.detail = record.ended_at_rest            ? "every joint at rest at the end"
             : record.end == RunEnd::Timeout ? "the run had not ended after max_sim_time_s"
             : record.t.empty()              ? std::string("not measured: the run ended (") +
                                      run_end_name(record.end) + ") before its first cycle"
                                : std::string("the run ended (") + run_end_name(record.end) +
                                      ") with a joint still moving";
  return r;
}

// A run that ended before its first cycle (an error while starting, e.g. a bus that never
// reaches Op) measured nothing: its figures are "not measured", not the zeros they start from,
// which would pass every threshold.
void not_measured(RunMetrics& m) {
  for (robot::Vector6d* v : {&m.max_joint_error_rad, &m.max_controller_frame_joint_error_rad,
                             &m.max_torque_ratio, &m.max_velocity_ratio, &m.max_acceleration_ratio})
    v->setConstant(kNotApplicable);
  for (double* x : {&m.max_joint_error_overall_rad, &m.max_cartesian_error_mm,
                    &m.max_controller_frame_joint_error_overall_rad,
                    &m.max_controller_frame_cartesian_error_mm, &m.max_load_side_cartesian_error_mm,
                    &m.max_preset_contour_error_mm, &m.max_contour_error_mm})
    *x = kNotApplicable;
}

Eigen::Vector3d tool(const robot::Vector6d& q) {
  return robot::forward_kinematics(robot::paper_robot(), q).translation();
}

// Largest |v| / V_max and |a| / A_max per axis of the preset's first `rows` rows, by finite
// differences at the period T, each less its rounding. The presets are doubles of at most P in
// magnitude, each within 8 eps P of the planner's exact sample (the allowance of the planner's
// own checker, tests/planner/trajectory_check.cpp), so a first difference is only sure to 2 x that
// and a second to 4 x. Without it a preset at exactly A_max reads 1 + 1e-11 (the 5.2 arc without
// the S-filter) and fails max_acc_ratio: 1.
void preset_ratios(const Scenario& scenario, const RunRecord& record, std::size_t rows,
                   RunMetrics& m) {
  const double T = scenario.planner.options.period;
  const robot::Vector6d v_max(scenario.limits.max_velocity),
      a_max(scenario.limits.max_acceleration);
  const std::vector<robot::Vector6d>& p = record.preset;
  double largest = 0;
  for (std::size_t k = 0; k < rows; ++k) largest = std::max(largest, p[k].cwiseAbs().maxCoeff());
  const double rounding = 8 * std::numeric_limits<double>::epsilon() * largest;
  const auto sure = [](const robot::Vector6d& difference, double off) -> robot::Vector6d {
    return (difference.cwiseAbs().array() - off).max(0.0).matrix();
  };
  for (std::size_t k = 1; k < rows; ++k) {
    const robot::Vector6d v = sure(p[k] - p[k - 1], 2 * rounding) / T;
    m.max_velocity_ratio = m.max_velocity_ratio.cwiseMax(v.cwiseQuotient(v_max));
    if (k + 1 == rows) break;
    const robot::Vector6d a = sure(p[k + 1] - 2 * p[k] + p[k - 1], 4 * rounding) / (T * T);
    m.max_acceleration_ratio = m.max_acceleration_ratio.cwiseMax(a.cwiseQuotient(a_max));
  }
}

void check_thresholds(const Scenario& scenario, const RunRecord& record, RunMetrics& m) {
  const Thresholds& th = scenario.thresholds;
  const auto check = [&m](const std::optional<double>& limit, const char* name, double value,
                          const char* unit) {
    if (limit) m.thresholds.push_back(at_most(name, *limit, value, unit));
  };
  check(th.max_joint_error_rad, "max_joint_error_rad", m.max_joint_error_overall_rad, "rad");
  check(th.max_cartesian_error_mm, "max_cartesian_error_mm", m.max_cartesian_error_mm, "mm");
  check(th.max_controller_frame_joint_error_rad, "max_controller_frame_joint_error_rad",
        m.max_controller_frame_joint_error_overall_rad, "rad");
  check(th.max_controller_frame_cartesian_error_mm, "max_controller_frame_cartesian_error_mm",
        m.max_controller_frame_cartesian_error_mm, "mm");
  check(th.max_load_side_cartesian_error_mm, "max_load_side_cartesian_error_mm",
        m.max_load_side_cartesian_error_mm, "mm");
  check(th.max_preset_contour_error_mm, "max_preset_contour_error_mm",
        m.max_preset_contour_error_mm, "mm");
  check(th.max_contour_error_mm, "max_contour_error_mm", m.max_contour_error_mm, "mm");
  // PropagateNaN: a figure not measured stays so (Eigen's default may skip a NaN).
  check(th.max_torque_ratio, "max_torque_ratio", m.max_torque_ratio.maxCoeff<Eigen::PropagateNaN>(),
        "");
  check(th.max_vel_ratio, "max_vel_ratio", m.max_velocity_ratio.maxCoeff<Eigen::PropagateNaN>(),
        "");
  check(th.max_acc_ratio, "max_acc_ratio", m.max_acceleration_ratio.maxCoeff<Eigen::PropagateNaN>(),
        "");
  check(th.max_residual_vibration_mm, "max_residual_vibration_mm", m.residual_vibration_mm, "mm");
  check(th.max_settling_time_s, "max_settling_time_s", m.settling_time_s, "s");
  check(th.max_duration_s, "max_duration_s", record.duration_s, "s");
  m.thresholds.push_back(fault_check(scenario, record));
  if (record.end == RunEnd::Error) {
    m.thresholds.push_back({"completes", kNotApplicable, kNotApplicable, false,
                            "the run stopped with an error: " + record.error});
  }
  if (th.must_end_at_rest) m.thresholds.push_back(rest_check(record));
  m.passed = true;
  for (const ThresholdResult& r : m.thresholds) m.passed = m.passed && r.passed;
}

}  // namespace

RunMetrics evaluate(const Scenario& scenario, const RunRecord& record) {
  RunMetrics m;
  const std::size_t n = record.t.size();
  const std::size_t planned = std::min(record.planned_cycles, n);
  const ContourPath path = intended_path(scenario);
  for (auto* v : {&m.command_tcp_mm, &m.actual_tcp_mm, &m.preset_tcp_mm, &m.load_tcp_mm})
    v->reserve(n);
  m.contour_mm.reserve(n);
  m.preset_contour_mm.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    m.max_joint_error_rad =
        m.max_joint_error_rad.cwiseMax((record.actual[k] - record.command[k]).cwiseAbs());
    m.command_tcp_mm.push_back(tool(record.command[k]));
    m.actual_tcp_mm.push_back(tool(record.actual[k]));
    m.preset_tcp_mm.push_back(tool(record.preset[k]));
    m.load_tcp_mm.push_back(tool(record.load[k]));
    m.max_cartesian_error_mm =
        std::max(m.max_cartesian_error_mm, (m.actual_tcp_mm[k] - m.command_tcp_mm[k]).norm());
    m.max_load_side_cartesian_error_mm = std::max(m.max_load_side_cartesian_error_mm,
                                                  (m.load_tcp_mm[k] - m.command_tcp_mm[k]).norm());
    m.max_torque_ratio =
        m.max_torque_ratio.cwiseMax(record.torque[k].cwiseAbs().cwiseQuotient(record.torque_limit));
    m.contour_mm.push_back(path.distance(m.load_tcp_mm[k]));  // NaN without a path
    m.preset_contour_mm.push_back(kNotApplicable);
    if (!path.empty()) m.max_contour_error_mm = std::max(m.max_contour_error_mm, m.contour_mm[k]);
    if (k >= planned) continue;  // after a fault the preset is the last one sent, frozen
    m.max_controller_frame_joint_error_rad = m.max_controller_frame_joint_error_rad.cwiseMax(
        (record.actual[k] - record.preset[k]).cwiseAbs());
    m.max_controller_frame_cartesian_error_mm =
        std::max(m.max_controller_frame_cartesian_error_mm,
                 (m.actual_tcp_mm[k] - m.preset_tcp_mm[k]).norm());
    m.preset_contour_mm[k] = path.distance(m.preset_tcp_mm[k]);
    if (!path.empty())
      m.max_preset_contour_error_mm =
          std::max(m.max_preset_contour_error_mm, m.preset_contour_mm[k]);
  }
  if (path.empty()) m.max_contour_error_mm = m.max_preset_contour_error_mm = kNotApplicable;
  m.max_joint_error_overall_rad = m.max_joint_error_rad.maxCoeff();
  m.max_controller_frame_joint_error_overall_rad =
      m.max_controller_frame_joint_error_rad.maxCoeff();
  preset_ratios(scenario, record, planned, m);
  if (n == 0) not_measured(m);
  if (record.ended_at_rest && n > 0) {
    const Settling s = settling(record.t, record.command, m.load_tcp_mm);
    m.settling_time_s = s.settling_time_s;
    m.residual_vibration_mm = s.residual_vibration_mm;
    m.demand_rest_s = record.t[s.rest_row];
  } else {
    m.settling_time_s = m.residual_vibration_mm = m.demand_rest_s = kNotApplicable;
  }
  check_thresholds(scenario, record, m);
  return m;
}

}  // namespace mrtsltp::sim
