// Reader of summary.json (docs/run-output.md), through json_fields.hpp.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "json_fields.hpp"
#include "run_data.hpp"

namespace mrtsltp::report::detail {

namespace {

using nlohmann::json;

// Threshold values are numbers, or strings for the expected fault, or null if never measured.
std::string threshold_text(const JsonFields& f, const std::string& key, double* number) {
  const json& v = f.required(key);
  if (v.is_number()) {
    *number = v.get<double>();
    return "";
  }
  if (v.is_string()) {
    return v.get<std::string>();
  }
  if (v.is_null()) {
    return "-";
  }
  f.fail(key, "expected a number, a string or null, got " + json_type_name(v));
}

// Units follow the names of the contract: max_joint_error_rad, max_duration_s, ...
std::string unit_of(const std::string& name) {
  for (const char* unit : {"rad", "mm", "s"}) {
    const std::string suffix = std::string("_") + unit;
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      return unit;
    }
  }
  return "";
}

ThresholdRow read_threshold(const JsonFields& f) {
  ThresholdRow row;
  row.name = f.text("name");
  row.value_text = threshold_text(f, "value", &row.value);
  row.limit_text = threshold_text(f, "limit", &row.limit);
  row.passed = f.boolean("passed");
  row.unit = unit_of(row.name);
  // A threshold that has no measured value (an expected fault) is best told by its detail,
  // e.g. "no fault".
  const std::string detail = f.optional_text("detail");
  if (row.value_text == "-" && !detail.empty()) {
    row.value_text = detail;
  }
  const std::string comparison = f.optional_text("comparison");
  row.comparison = !comparison.empty()                                ? comparison
                   : row.value_text.empty() && row.limit_text.empty() ? "<="
                                                                      : "=";
  return row;
}

RunFault read_fault(const JsonFields& f) {
  RunFault fault;
  fault.time_s = f.number("time_s");
  if (const std::optional<double> axis = f.optional_number("axis")) {
    if (*axis < 0 || *axis != std::floor(*axis)) {
      f.fail("axis", "expected a joint number 1.." + std::to_string(kAxes) + ", or 0");
    }
    fault.joint = static_cast<int>(*axis);
  }
  // The code is a CiA 402 error code: "0x8611" by the contract, a plain number accepted too.
  if (const json* code = f.get("code"); code != nullptr && code->is_number()) {
    char hex[16];
    std::snprintf(hex, sizeof(hex), "0x%04X", code->get<unsigned>());
    fault.code = hex;
  } else {
    fault.code = f.optional_text("code");
  }
  fault.what = f.optional_text("what");
  return fault;
}

RunEvent read_event(const JsonFields& f) {
  RunEvent e;
  e.kind = f.text("kind");
  e.time_s = f.number("time_s");
  e.factor = f.optional_number("factor");
  e.effect_s = f.optional_number("effect_s");
  e.first_change_s = f.optional_number("first_change_s");
  e.new_speed_s = f.optional_number("new_speed_s");
  return e;
}

// A per-axis figure: {"overall": x, "per_axis": [6]}, or a bare number (the overall maximum), or
// null (not measured).
void read_per_axis(const JsonFields& f, const std::string& key, std::optional<double>* overall,
                   std::vector<double>* per_axis) {
  if (const json* e = f.get(key); e != nullptr && e->is_number()) {
    *overall = e->get<double>();
  } else if (e != nullptr && e->is_null()) {
    return;
  } else if (const std::optional<JsonFields> figure = f.object(key)) {
    *overall = figure->optional_number("overall");
    *per_axis = figure->numbers("per_axis", kAxes);
  }
}

}  // namespace

RunSummary read_run_summary(const std::string& path) {
  const json root = parse_json_file(path);
  const JsonFields f(path, root, "");
  RunSummary s;
  s.scenario = f.text("scenario");
  s.scenario_file = f.optional_text("scenario_file");
  s.description = f.optional_text("description");
  s.model = f.text("model");
  if (s.model.empty()) {
    f.fail("model", "empty path");
  }
  if (std::filesystem::path(s.model).is_relative()) {
    s.model = (std::filesystem::path(path).parent_path() / s.model).lexically_normal().string();
  }
  s.passed = f.boolean("passed");
  f.required("duration_s");  // null: not measured (no cycle recorded)
  s.duration_s = f.optional_number("duration_s");
  s.demand_rest_s = f.optional_number("demand_rest_s");
  s.end = f.optional_text("end");
  read_per_axis(f, "max_joint_error_rad", &s.max_joint_error_rad, &s.max_joint_error_per_axis);
  s.max_cartesian_error_mm = f.optional_number("max_cartesian_error_mm");
  read_per_axis(f, "max_controller_frame_joint_error_rad", &s.max_controller_frame_joint_error_rad,
                &s.max_controller_frame_joint_error_per_axis);
  s.max_controller_frame_cartesian_error_mm =
      f.optional_number("max_controller_frame_cartesian_error_mm");
  s.max_load_side_cartesian_error_mm = f.optional_number("max_load_side_cartesian_error_mm");
  s.max_preset_contour_error_mm = f.optional_number("max_preset_contour_error_mm");
  s.max_contour_error_mm = f.optional_number("max_contour_error_mm");
  s.max_torque_ratio = f.numbers("max_torque_ratio", kAxes);
  s.residual_vibration_mm = f.optional_number("residual_vibration_mm");
  s.settling_time_s = f.optional_number("settling_time_s");
  s.planned_cycles = f.optional_number("planned_cycles");
  s.max_vel_ratio = f.numbers("max_vel_ratio", kAxes);
  s.max_acc_ratio = f.numbers("max_acc_ratio", kAxes);
  if (const std::optional<JsonFields> limits = f.object("limits")) {
    s.max_velocity = limits->numbers("max_velocity", kAxes);
    s.max_acceleration = limits->numbers("max_acceleration", kAxes);
    s.max_torque_nm = limits->numbers("max_torque_nm", kAxes);
  }
  f.required("thresholds");  // may be empty, but a summary without it is not a run's
  for (const JsonFields& t : f.objects("thresholds")) {
    s.thresholds.push_back(read_threshold(t));
  }
  for (const JsonFields& e : f.objects("events")) {
    s.events.push_back(read_event(e));
  }
  for (const JsonFields& fault : f.objects("faults")) {
    s.faults.push_back(read_fault(fault));
  }
  s.realtime_factor = f.optional_number("realtime_factor");
  if (const std::optional<JsonFields> planner = f.object("planner")) {
    s.planner_replans = planner->optional_number("replans");
    s.plan_us_median = planner->optional_number("plan_us_median");
    s.plan_us_max = planner->optional_number("plan_us_max");
  }
  if (const std::optional<JsonFields> bus = f.object("bus")) {
    s.bus_round_trip_cycles = bus->optional_number("round_trip_cycles");
    s.bus_lost_frames = bus->optional_number("lost_frames");
  }
  if (const std::optional<JsonFields> render = f.object("render")) {
    s.frame_times_s = render->numbers("frame_times_s");
    for (std::size_t i = 0; i < s.frame_times_s.size(); ++i) {
      if (s.frame_times_s[i] < 0.0) {
        render->fail("frame_times_s[" + std::to_string(i) + "]", "negative time");
      }
    }
  }
  return s;
}

}  // namespace mrtsltp::report::detail
