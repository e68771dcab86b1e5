#include "mrtsltp/report/files/run_output.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mrtsltp/io/atomic_file.hpp"
#include "xml_text.hpp"

namespace mrtsltp::report {

namespace {

using nlohmann::json;

void number(std::string& out, double value) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest exact form
  out.append(buffer, r.ptr);
}

json vector_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

// NaN and infinity are not JSON: null.
json maybe(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A figure per axis, null when not measured (NaN: the run ended before its first cycle, or
// before its drives were read).
json per_axis_or_null(const Eigen::VectorXd& v) {
  return v.hasNaN() ? json(nullptr) : vector_json(v);
}
json overall_and_per_axis(double overall, const Eigen::VectorXd& v) {
  if (std::isnan(overall)) return nullptr;
  return {{"overall", overall}, {"per_axis", vector_json(v)}};
}

std::string trajectory_csv(const RunOutput& run) {
  std::string out = "t";
  for (const char* prefix : {"cmd_q", "act_q"}) {
    for (int j = 1; j <= 6; ++j) out += std::string(",") + prefix + std::to_string(j);
  }
  out += ",cmd_x,cmd_y,cmd_z,act_x,act_y,act_z";
  // The figures of the other frames (docs/run-output.md), after the paper's columns.
  for (const char* prefix : {"preset_q", "torque"}) {
    for (int j = 1; j <= 6; ++j) out += std::string(",") + prefix + std::to_string(j);
  }
  out += ",preset_x,preset_y,preset_z,load_x,load_y,load_z,preset_contour_mm,contour_mm\n";
  const auto& r = run.record;
  const auto& m = run.metrics;
  out.reserve(r.t.size() * 560);
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    number(out, r.t[k]);
    for (const auto* q : {&r.command[k], &r.actual[k]}) {
      for (int j = 0; j < 6; ++j) out += ',', number(out, (*q)(j));
    }
    for (const auto* p : {&m.command_tcp_mm[k], &m.actual_tcp_mm[k]}) {
      for (int j = 0; j < 3; ++j) out += ',', number(out, (*p)(j));
    }
    for (const auto* q : {&r.preset[k], &r.torque[k]}) {
      for (int j = 0; j < 6; ++j) out += ',', number(out, (*q)(j));
    }
    for (const auto* p : {&m.preset_tcp_mm[k], &m.load_tcp_mm[k]}) {
      for (int j = 0; j < 3; ++j) out += ',', number(out, (*p)(j));
    }
    for (const double d : {m.preset_contour_mm[k], m.contour_mm[k]}) {
      out += ',';
      if (std::isfinite(d)) number(out, d);  // empty: not measured
    }
    out += '\n';
  }
  return out;
}

// The drives' own reports per cycle: statusword (hex), following error (rad), error code (hex).
std::string drives_csv(const RunOutput& run) {
  std::string out = "t";
  for (const char* prefix : {"statusword", "following_error", "error_code"}) {
    for (int j = 1; j <= 6; ++j) out += std::string(",") + prefix + std::to_string(j);
  }
  out += '\n';
  const auto& r = run.record;
  char hex[8];
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    number(out, r.t[k]);
    for (int j = 0; j < 6; ++j)
      std::snprintf(hex, sizeof hex, ",0x%04X", r.statusword[k][j]), out += hex;
    for (int j = 0; j < 6; ++j) out += ',', number(out, r.following_error[k](j));
    for (int j = 0; j < 6; ++j)
      std::snprintf(hex, sizeof hex, ",0x%04X", r.error_code[k][j]), out += hex;
    out += '\n';
  }
  return out;
}

std::string input_csv(const planner::Waypoints& input) {
  std::string out = "t,q1,q2,q3,q4,q5,q6\n";
  for (std::size_t i = 0; i < input.positions.size(); ++i) {
    if (!input.times.empty()) number(out, input.times[i]);
    for (Eigen::Index j = 0; j < input.positions[i].size(); ++j)
      out += ',', number(out, input.positions[i][j]);
    out += '\n';
  }
  return out;
}

std::string junit_xml(const RunOutput& run) {
  const auto& thresholds = run.metrics.thresholds;
  int failures = 0;
  for (const auto& t : thresholds) failures += !t.passed;
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites><testsuite name=\"" << xml_escape(run.scenario.name) << "\" tests=\""
    << thresholds.size() << "\" failures=\"" << failures << "\" time=\"" << run.record.wall_s
    << "\">\n";
  for (const auto& t : thresholds) {
    x << "  <testcase classname=\"" << xml_escape(run.scenario.name) << "\" name=\""
      << xml_escape(t.name) << "\">";
    if (!t.passed) x << "<failure message=\"" << xml_escape(t.detail) << "\"/>";
    x << "</testcase>\n";
  }
  x << "</testsuite></testsuites>\n";
  return x.str();
}

}  // namespace

std::string summary_json(const RunOutput& run) {
  const auto& r = run.record;
  const auto& m = run.metrics;
  json s;
  s["scenario"] = run.scenario.name;
  s["scenario_file"] = run.scenario.file;
  s["description"] = run.scenario.description;
  if (!run.scenario.sweep.empty()) {
    json variant = json::object();
    for (const auto& [key, value] : run.scenario.sweep) variant[key] = value;
    s["variant"] = variant;
    s["sweep"] = run.scenario.sweep_name;
  }
  s["model"] = run.scenario.model_file;
  s["passed"] = m.passed;
  s["end"] = sim::run_end_name(r.end);
  if (r.end == sim::RunEnd::Error) s["error"] = r.error;
  s["duration_s"] = maybe(r.duration_s);
  s["max_joint_error_rad"] =
      overall_and_per_axis(m.max_joint_error_overall_rad, m.max_joint_error_rad);
  s["max_cartesian_error_mm"] = maybe(m.max_cartesian_error_mm);
  s["max_controller_frame_joint_error_rad"] = overall_and_per_axis(
      m.max_controller_frame_joint_error_overall_rad, m.max_controller_frame_joint_error_rad);
  s["max_controller_frame_cartesian_error_mm"] = maybe(m.max_controller_frame_cartesian_error_mm);
  s["max_load_side_cartesian_error_mm"] = maybe(m.max_load_side_cartesian_error_mm);
  s["max_preset_contour_error_mm"] = maybe(m.max_preset_contour_error_mm);
  s["max_contour_error_mm"] = maybe(m.max_contour_error_mm);
  s["max_torque_ratio"] = per_axis_or_null(m.max_torque_ratio);
  s["max_vel_ratio"] = per_axis_or_null(m.max_velocity_ratio);
  s["max_acc_ratio"] = per_axis_or_null(m.max_acceleration_ratio);
  s["planned_cycles"] = r.planned_cycles;
  s["residual_vibration_mm"] = maybe(m.residual_vibration_mm);
  s["settling_time_s"] = maybe(m.settling_time_s);
  s["demand_rest_s"] = maybe(m.demand_rest_s);
  s["ended_at_rest"] = r.ended_at_rest;
  s["limits"] = {{"max_velocity", vector_json(run.scenario.limits.max_velocity)},
                 {"max_acceleration", vector_json(run.scenario.limits.max_acceleration)},
                 {"max_torque_nm", per_axis_or_null(r.torque_limit)}};
  json thresholds = json::array();
  for (const auto& t : m.thresholds) {
    thresholds.push_back({{"name", t.name},
                          {"limit", maybe(t.limit)},
                          {"value", maybe(t.value)},
                          {"passed", t.passed},
                          {"detail", t.detail}});
  }
  s["thresholds"] = thresholds;
  json events = json::array();
  for (const auto& e : r.events) {
    json j = {{"kind", io::command_kind_name(e.command.kind)},
              {"time_s", e.command.time},
              {"effect_s", maybe(e.effect_s)},
              {"first_change_s", maybe(e.first_change_s)},
              {"new_speed_s", maybe(e.new_speed_s)}};
    if (e.command.kind == io::TimedCommand::Kind::FeedOverride) j["factor"] = e.command.factor;
    events.push_back(j);
  }
  s["events"] = events;
  json faults = json::array();
  for (const auto& f : r.faults) {
    char code[8];
    std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(f.code));
    faults.push_back({{"time_s", f.time_s},
                      {"axis", f.axis + 1},
                      {"code", code},
                      {"what", sim::fault_kind_name(f.kind)}});
  }
  s["faults"] = faults;
  s["wall_s"] = r.wall_s;
  // Not measured (null) without a cycle: 0 would claim the loop ran infinitely slowly.
  s["realtime_factor"] = maybe(r.t.empty() || r.wall_s <= 0
                                   ? std::numeric_limits<double>::quiet_NaN()
                                   : r.t.size() * run.scenario.planner.options.period / r.wall_s);
  s["planner"] = {{"replans", r.replans.count()},
                  {"plan_us_median", r.replans.quantile_seconds(0.5) * 1e6},
                  {"plan_us_max", r.replans.max_seconds() * 1e6}};
  s["bus"] = {{"round_trip_cycles", r.round_trip_cycles}, {"lost_frames", r.lost_frames}};
  // A run without a cycle has no frames to place (null), not frames at 0.
  s["render"] = {
      {"frame_times_s", run.frame_times_s.empty() ? json(nullptr) : json(run.frame_times_s)}};
  return s.dump(2) + "\n";
}

void write_run_output(const std::string& directory, const RunOutput& run) {
  std::filesystem::create_directories(directory);
  io::write_file_atomic(directory + "/trajectory.csv", trajectory_csv(run));
  io::write_file_atomic(directory + "/input.csv", input_csv(run.input));
  io::write_file_atomic(directory + "/drives.csv", drives_csv(run));
  io::write_file_atomic(directory + "/junit.xml", junit_xml(run));
  io::write_file_atomic(directory + "/summary.json",
                        summary_json(run));  // last: its presence means complete
}

}  // namespace mrtsltp::report
