// Reader of summary.json (docs/run-output.md). nlohmann::json keeps no source positions, so a
// value of the wrong type is named by its field path ("limits.max_velocity[2]"); a syntax error
// has its line and column.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "csv_table.hpp"
#include "run_data.hpp"

namespace mrtsltp::report::detail {

namespace {

using nlohmann::json;

std::string type_name(const json& v) {
  if (v.is_null()) {
    return "null";
  }
  if (v.is_boolean()) {
    return "a boolean";
  }
  if (v.is_number()) {
    return "a number";
  }
  if (v.is_string()) {
    return "a string";
  }
  return v.is_array() ? "an array" : "an object";
}

// Typed access to the fields of one JSON object, with errors that name the file and the field.
class Fields {
 public:
  Fields(const std::string& path, const json& object, std::string prefix)
      : path_(path), object_(object), prefix_(std::move(prefix)) {
    if (!object.is_object()) {
      fail_at(path_, 0, 0, prefix_.empty() ? "" : prefix_,
              "expected an object, got " + type_name(object));
    }
  }

  const json* get(const std::string& key) const {
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  std::string field(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    fail_at(path_, 0, 0, field(key), what);
  }
  const json& required(const std::string& key) const {
    const json* v = get(key);
    if (v == nullptr) {
      fail(key, "missing");
    }
    return *v;
  }

  std::string text(const std::string& key) const { return as_text(key, required(key)); }
  std::string optional_text(const std::string& key) const {
    const json* v = get(key);
    return v == nullptr || v->is_null() ? "" : as_text(key, *v);
  }
  double number(const std::string& key) const { return as_number(field(key), required(key)); }
  // Absent or null: not known (e.g. an event whose response never came).
  std::optional<double> optional_number(const std::string& key) const {
    const json* v = get(key);
    if (v == nullptr || v->is_null()) {
      return std::nullopt;
    }
    return as_number(field(key), *v);
  }
  bool boolean(const std::string& key) const {
    const json& v = required(key);
    if (!v.is_boolean()) {
      fail(key, "expected true or false, got " + type_name(v));
    }
    return v.get<bool>();
  }
  // An array of numbers, of `size` entries unless size is 0; empty when absent or null (a figure
  // not measured).
  std::vector<double> numbers(const std::string& key, std::size_t size = 0) const {
    const json* v = get(key);
    if (v == nullptr || v->is_null()) {
      return {};
    }
    if (!v->is_array() || (size > 0 && v->size() != size)) {
      fail(key, "expected an array of " + (size > 0 ? std::to_string(size) + " " : "") +
                    "numbers, got " + type_name(*v) +
                    (v->is_array() ? " of " + std::to_string(v->size()) : ""));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < v->size(); ++i) {
      out.push_back(as_number(field(key) + "[" + std::to_string(i) + "]", (*v)[i]));
    }
    return out;
  }
  // The entries of an array of objects; empty when absent.
  std::vector<Fields> objects(const std::string& key) const {
    const json* v = get(key);
    if (v == nullptr) {
      return {};
    }
    if (!v->is_array()) {
      fail(key, "expected an array, got " + type_name(*v));
    }
    std::vector<Fields> out;
    for (std::size_t i = 0; i < v->size(); ++i) {
      out.emplace_back(path_, (*v)[i], field(key) + "[" + std::to_string(i) + "]");
    }
    return out;
  }
  std::optional<Fields> object(const std::string& key) const {
    const json* v = get(key);
    if (v == nullptr) {
      return std::nullopt;
    }
    return Fields(path_, *v, field(key));
  }

 private:
  double as_number(const std::string& name, const json& v) const {
    if (!v.is_number()) {
      fail_at(path_, 0, 0, name, "expected a number, got " + type_name(v));
    }
    return v.get<double>();
  }
  std::string as_text(const std::string& key, const json& v) const {
    if (!v.is_string()) {
      fail(key, "expected a string, got " + type_name(v));
    }
    return v.get<std::string>();
  }

  std::string path_;
  const json& object_;
  std::string prefix_;
};

json parse(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail_at(path, 0, 0, "", "cannot open the file (is this a run directory?)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  try {
    return json::parse(s);
  } catch (const json::parse_error& e) {
    // e.byte counts from 1 and points at the last character read, where the error was found.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, s.size());
    const auto error_at = s.begin() + static_cast<std::ptrdiff_t>(at);
    const int line = 1 + static_cast<int>(std::count(s.begin(), error_at, '\n'));
    const std::size_t newline = at == 0 ? std::string::npos : s.rfind('\n', at - 1);
    const int column = static_cast<int>(at - (newline == std::string::npos ? 0 : newline + 1)) + 1;
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C: why"
    std::string why = e.what();
    const std::size_t colon = why.find(": ", why.find("column"));
    why = colon == std::string::npos ? why : why.substr(colon + 2);
    fail_at(path, line, column, "", "not valid JSON: " + why);
  }
}

// Threshold values are numbers, or strings for the expected fault, or null if never measured.
std::string threshold_text(const Fields& f, const std::string& key, double* number) {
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
  f.fail(key, "expected a number, a string or null, got " + type_name(v));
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

ThresholdRow read_threshold(const Fields& f) {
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

RunFault read_fault(const Fields& f) {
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

RunEvent read_event(const Fields& f) {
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
void read_per_axis(const Fields& f, const std::string& key, std::optional<double>* overall,
                   std::vector<double>* per_axis) {
  if (const json* e = f.get(key); e != nullptr && e->is_number()) {
    *overall = e->get<double>();
  } else if (e != nullptr && e->is_null()) {
    return;
  } else if (const std::optional<Fields> figure = f.object(key)) {
    *overall = figure->optional_number("overall");
    *per_axis = figure->numbers("per_axis", kAxes);
  }
}

}  // namespace

RunSummary read_run_summary(const std::string& path) {
  const json root = parse(path);
  const Fields f(path, root, "");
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
  if (const std::optional<Fields> limits = f.object("limits")) {
    s.max_velocity = limits->numbers("max_velocity", kAxes);
    s.max_acceleration = limits->numbers("max_acceleration", kAxes);
    s.max_torque_nm = limits->numbers("max_torque_nm", kAxes);
  }
  f.required("thresholds");  // may be empty, but a summary without it is not a run's
  for (const Fields& t : f.objects("thresholds")) {
    s.thresholds.push_back(read_threshold(t));
  }
  for (const Fields& e : f.objects("events")) {
    s.events.push_back(read_event(e));
  }
  for (const Fields& fault : f.objects("faults")) {
    s.faults.push_back(read_fault(fault));
  }
  s.realtime_factor = f.optional_number("realtime_factor");
  if (const std::optional<Fields> planner = f.object("planner")) {
    s.planner_replans = planner->optional_number("replans");
    s.plan_us_median = planner->optional_number("plan_us_median");
    s.plan_us_max = planner->optional_number("plan_us_max");
  }
  if (const std::optional<Fields> bus = f.object("bus")) {
    s.bus_round_trip_cycles = bus->optional_number("round_trip_cycles");
    s.bus_lost_frames = bus->optional_number("lost_frames");
  }
  if (const std::optional<Fields> render = f.object("render")) {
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
