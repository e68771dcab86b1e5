#include "run_page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace mrtsltp::report::detail {

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

std::string general(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

// "0.0012 (joint 3)": the largest value of a per-axis list and where it is.
std::string max_of(const std::vector<double>& per_axis, const std::string& unit) {
  const auto it = std::max_element(per_axis.begin(), per_axis.end());
  return general(*it) + unit + " (joint " + std::to_string(it - per_axis.begin() + 1) + ")";
}

std::string list(const std::vector<double>& per_axis) {
  std::string out;
  for (std::size_t j = 0; j < per_axis.size(); ++j) {
    out += (j == 0 ? "" : ", ") + general(per_axis[j]);
  }
  return out;
}

// Seconds as ms after the command, or "never".
std::string after(const std::optional<double>& t, double command_s) {
  return t ? fixed((*t - command_s) * 1e3, 1) + " ms" : "never";
}

ReportTable events_table(const std::vector<RunEvent>& events) {
  ReportTable table{
      "Events and their response",
      {"command", "at [s]", "factor", "took effect", "first changed sample", "new speed reached"},
      {}};
  for (const RunEvent& e : events) {
    table.rows.push_back({e.kind, fixed(e.time_s, 3), e.factor ? general(*e.factor) : "",
                          after(e.effect_s, e.time_s), after(e.first_change_s, e.time_s),
                          after(e.new_speed_s, e.time_s)});
  }
  return table;
}

ReportTable faults_table(const std::vector<RunFault>& faults) {
  ReportTable table{"Faults", {"at [s]", "joint", "code", "what"}, {}};
  for (const RunFault& f : faults) {
    table.rows.push_back(
        {fixed(f.time_s, 3), f.joint > 0 ? std::to_string(f.joint) : "controller", f.code, f.what});
  }
  return table;
}

std::vector<std::pair<std::string, std::string>> facts(const RunSummary& s) {
  std::vector<std::pair<std::string, std::string>> f;
  if (!s.description.empty()) {
    f.emplace_back("description", s.description);
  }
  if (!s.scenario_file.empty()) {
    f.emplace_back("scenario file", s.scenario_file);
  }
  f.emplace_back("model", s.model);
  f.emplace_back("end", s.end.empty() ? "-" : s.end);
  f.emplace_back("duration", s.duration_s ? fixed(*s.duration_s, 3) + " s" : "-");
  // Beside the duration, which runs on while the arm settles: when the motion itself ended. A
  // summary with the settling figures and no rest row (null) shows "-".
  const bool extended = !s.max_torque_ratio.empty();  // a summary written with these figures
  if (s.demand_rest_s || extended) {
    f.emplace_back("demand at rest", s.demand_rest_s ? fixed(*s.demand_rest_s, 3) + " s" : "-");
  }
  if (s.max_joint_error_rad) {
    f.emplace_back("max joint error", general(*s.max_joint_error_rad) + " rad");
  }
  if (!s.max_joint_error_per_axis.empty()) {
    f.emplace_back("max joint error per joint [rad]", list(s.max_joint_error_per_axis));
  }
  if (s.max_cartesian_error_mm) {
    f.emplace_back("max Cartesian error", general(*s.max_cartesian_error_mm) + " mm");
  }
  // The figures added with the controller frame, the load side, the contour, the torques and the
  // settling; null in the summary (not measurable in this run) shows as "-".
  const auto optional = [&f](const char* name, const std::optional<double>& v, const char* unit,
                             bool present) {
    if (present) f.emplace_back(name, v ? general(*v) + unit : std::string("-"));
  };
  optional("max joint error, controller frame", s.max_controller_frame_joint_error_rad, " rad",
           s.max_controller_frame_joint_error_rad.has_value());
  if (!s.max_controller_frame_joint_error_per_axis.empty()) {
    f.emplace_back("max joint error per joint, controller frame [rad]",
                   list(s.max_controller_frame_joint_error_per_axis));
  }
  optional("max Cartesian error, controller frame", s.max_controller_frame_cartesian_error_mm,
           " mm", s.max_controller_frame_cartesian_error_mm.has_value());
  optional("max Cartesian error, load side", s.max_load_side_cartesian_error_mm, " mm",
           s.max_load_side_cartesian_error_mm.has_value());
  optional("max contour error of the preset", s.max_preset_contour_error_mm, " mm", extended);
  optional("max contour error of the tool", s.max_contour_error_mm, " mm", extended);
  if (extended) {
    f.emplace_back("max |torque| / limit", max_of(s.max_torque_ratio, ""));
  }
  optional("residual vibration", s.residual_vibration_mm, " mm", extended);
  optional("settling time", s.settling_time_s, " s", extended);
  if (!s.max_vel_ratio.empty()) {
    f.emplace_back("max velocity / Vmax (preset)", max_of(s.max_vel_ratio, ""));
  }
  if (!s.max_acc_ratio.empty()) {
    f.emplace_back("max acceleration / Amax (preset)", max_of(s.max_acc_ratio, ""));
  }
  if (s.realtime_factor) {
    f.emplace_back("realtime factor",
                   general(*s.realtime_factor) + " (simulated s per wall s, without rendering)");
  }
  f.emplace_back("faults", s.faults.empty() ? "none" : std::to_string(s.faults.size()));
  f.emplace_back("events", s.events.empty() ? "none" : std::to_string(s.events.size()));
  if (s.planner_replans || s.plan_us_median || s.plan_us_max) {
    f.emplace_back("planner re-plans",
                   (s.planner_replans ? general(*s.planner_replans) : "-") + ", median " +
                       (s.plan_us_median ? general(*s.plan_us_median) : "-") + " us, max " +
                       (s.plan_us_max ? general(*s.plan_us_max) : "-") + " us");
  }
  if (s.bus_round_trip_cycles || s.bus_lost_frames) {
    f.emplace_back("bus", "round trip " +
                              (s.bus_round_trip_cycles ? general(*s.bus_round_trip_cycles) : "-") +
                              " cycles, lost frames " +
                              (s.bus_lost_frames ? general(*s.bus_lost_frames) : "-"));
  }
  return f;
}

}  // namespace

HtmlReport run_page(const RunSummary& summary, std::vector<ReportSection> sections) {
  HtmlReport page;
  page.title = "Scenario " + summary.scenario;
  page.facts = facts(summary);
  page.thresholds = summary.thresholds;
  page.passed = summary.passed;
  if (!summary.events.empty()) {
    page.tables.push_back(events_table(summary.events));
  }
  if (!summary.faults.empty()) {
    page.tables.push_back(faults_table(summary.faults));
  }
  page.sections = std::move(sections);
  return page;
}

}  // namespace mrtsltp::report::detail
