// The key-value sections of a scenario: limits, planner, drive, bus, thresholds, render.
// Types and finiteness are checked while reading; ranges by the libraries' own validate() where
// they have one (so the file accepts exactly what the planner and the drives accept), one field at
// a time so that the message lands on the field.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrtsltp/planner/realtime.hpp"
#include "mrtsltp/planner/s_filter.hpp"
#include "mrtsltp/sim/ethercat/counts.hpp"
#include "mrtsltp/sim/ethercat/parameters.hpp"
#include "sections.hpp"

namespace mrtsltp::sim::scenario_detail {
namespace {

constexpr std::uint32_t kMaxU32 = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint64_t kMaxU64 = std::numeric_limits<std::uint64_t>::max();
// Buffer 3's size bound: 1000 s of samples at 1 ms, far beyond any planning period.
constexpr int kMaxBufferSamples = 1'000'000;

// An optional sign and digits: text that is meant as a number of segments (Value::integer then
// checks its range); anything else is neither form of `lookahead`.
bool looks_like_integer(const std::string& text) {
  const std::size_t digits = !text.empty() && (text[0] == '+' || text[0] == '-') ? 1 : 0;
  return text.size() > digits &&
         std::all_of(text.begin() + static_cast<std::ptrdiff_t>(digits), text.end(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

planner::AxisLimits paper_limits() {
  return {Eigen::VectorXd::Constant(kAxes, kPaperMaxVelocity),
          Eigen::VectorXd::Constant(kAxes, kPaperMaxAcceleration)};
}

// One number for all axes, or a list of one per axis; each checked by validate(AxisLimits).
void read_axis_values(const Value& value, Eigen::VectorXd planner::AxisLimits::*member,
                      planner::AxisLimits& limits) {
  const std::vector<Value> elements =
      value.is_list() ? value.list(kAxes) : std::vector<Value>(kAxes, value);
  for (int j = 0; j < kAxes; ++j) {
    const double x = elements[static_cast<std::size_t>(j)].number();
    planner::AxisLimits probe = paper_limits();
    (probe.*member)[j] = x;
    check_with_library(elements[static_cast<std::size_t>(j)], [&] { planner::validate(probe); });
    (limits.*member)[j] = x;
  }
}

// Runs the drives' own range check (validate(), ethercat::ParameterError) and reports its range at
// `value` as the loader reports its own: "must be at most 1000, got " and `got`, the file's value
// (or what it stands for).
template <class Check>
void check_drive_parameter(const Value& value, Check&& check, const std::string& got) {
  try {
    check();
  } catch (const ethercat::ParameterError& e) {
    value.fail(e.requirement() + ", got " + got);
  }
}

std::optional<Map> section_map(const std::optional<Value>& section,
                               std::initializer_list<const char*> keys) {
  if (!section) return std::nullopt;
  return section->map(keys);
}

}  // namespace

planner::AxisLimits read_limits(const std::optional<Value>& section) {
  planner::AxisLimits limits = paper_limits();
  const auto map = section_map(section, {"max_velocity_rad_s", "max_acceleration_rad_s2"});
  if (!map) return limits;
  if (auto v = map->get("max_velocity_rad_s"))
    read_axis_values(*v, &planner::AxisLimits::max_velocity, limits);
  if (auto v = map->get("max_acceleration_rad_s2"))
    read_axis_values(*v, &planner::AxisLimits::max_acceleration, limits);
  return limits;
}

PlannerConfig read_planner(const std::optional<Value>& section) {
  PlannerConfig config;
  const auto map =
      section_map(section, {"lookahead", "blend", "interpolation_period_s", "planning_period_s",
                            "buffer_samples", "filter_taps", "corner_tolerance_rad"});
  if (!map) return config;
  // The planner's options, each checked by the planner's validate() as it is read (the others
  // are valid by then, so the message is about this one).
  planner::PlannerOptions& options = config.options;
  if (auto v = map->get("lookahead")) {
    // auto (the default): the adaptive window; else the paper's fixed k.
    if (v->is_scalar() && v->text() == "auto") {
      options.lookahead = planner::kAdaptiveLookahead;
    } else if (!v->is_scalar() || !looks_like_integer(v->text())) {
      // Name both forms, as `mrtsltp plan --lookahead` does ("Auto" is not `auto`).
      v->fail("expected auto or a whole number of segments from 1 to " +
              std::to_string(planner::kMaxLookahead) + ", got " + v->describe());
    } else {
      options.lookahead = static_cast<int>(v->integer(1, planner::kMaxLookahead));
    }
  }
  if (auto v = map->get("blend"))
    options.blend = *planner::blend_named(v->choice({planner::blend_name(planner::Blend::Geometric),
                                                     planner::blend_name(planner::Blend::Paper)}));
  if (auto v = map->get("interpolation_period_s")) {
    options.period = v->number();
    check_with_library(*v, [&] { planner::validate(options); });
    // The communication task feeds the drives one sample per bus cycle (the paper's 1 ms).
    if (std::abs(options.period - ethercat::DriveParameters{}.cycle_time_s) > 1e-12) {
      v->fail("must equal the drives' cycle of " +
              number_text(ethercat::DriveParameters{}.cycle_time_s) +
              " s (one sample per EtherCAT cycle), got " + number_text(options.period));
    }
  }
  if (auto v = map->get("corner_tolerance_rad")) {
    options.corner_tolerance = v->number();
    check_with_library(*v, [&] { planner::validate(options); });
  }
  // The planning task runs every n-th communication cycle, so its period is a whole multiple.
  const double T = options.period;
  if (auto v = map->get("planning_period_s")) config.planning_period_s = v->positive();
  const double ratio = config.planning_period_s / T;
  const double cycles = std::round(ratio);
  const auto fail_planning_period = [&](const std::string& what) {
    if (auto v = map->get("planning_period_s")) v->fail(what);
    map->fail_absent("planning_period_s", what);
  };
  if (cycles < 1 || std::abs(ratio - cycles) > 1e-9 * ratio) {
    fail_planning_period("must be a whole multiple of interpolation_period_s (" + number_text(T) +
                         " s), got " + number_text(config.planning_period_s) + " s");
  }
  if (cycles > kMaxBufferSamples) {
    fail_planning_period("is " + number_text(cycles) +
                         " interpolation periods, more than buffer 3 can hold (" +
                         std::to_string(kMaxBufferSamples) + ")");
  }
  // Buffer 3 is refilled once per planning period, and the communication task drains `cycles` of
  // it in that time: less would underrun by construction.
  if (auto v = map->get("buffer_samples")) {
    config.buffer_samples =
        static_cast<int>(v->integer(static_cast<long long>(cycles), kMaxBufferSamples));
  } else {
    config.buffer_samples = std::max(config.buffer_samples, static_cast<int>(cycles));
  }
  if (auto v = map->get("filter_taps"))
    config.filter_taps = static_cast<int>(v->integer(0, planner::kMaxSFilterTaps));
  return config;
}

ethercat::DriveParameters read_drive(const std::optional<Value>& section) {
  ethercat::DriveParameters drive;
  const auto map = section_map(
      section, {"use_velocity_offset", "use_torque_offset", "max_missed_frames",
                "following_error_window_rad", "following_error_timeout_ms", "loop_rate_hz",
                "position_gain_1_s", "velocity_bandwidth_hz", "velocity_integral_time_s",
                "current_bandwidth_hz", "velocity_feedforward_gain", "torque_feedforward"});
  if (!map) return drive;
  // The servo loops' settings: read together, then checked by validate(ServoGains), which names the
  // field out of range and its range (a bandwidth is judged against the loop rate of the same
  // file); it is reported at that key, or at the section when the key is a default.
  ethercat::ServoGains& servo = drive.servo;
  const std::pair<const char*, double ethercat::ServoGains::*> servo_keys[] = {
      {"loop_rate_hz", &ethercat::ServoGains::loop_rate_hz},
      {"position_gain_1_s", &ethercat::ServoGains::position_gain_1_s},
      {"velocity_bandwidth_hz", &ethercat::ServoGains::velocity_bandwidth_hz},
      {"velocity_integral_time_s", &ethercat::ServoGains::velocity_integral_time_s},
      {"current_bandwidth_hz", &ethercat::ServoGains::current_bandwidth_hz},
      {"velocity_feedforward_gain", &ethercat::ServoGains::velocity_feedforward_gain}};
  for (const auto& [key, member] : servo_keys) {
    if (auto v = map->get(key)) servo.*member = v->number();
  }
  try {
    ethercat::validate(servo, drive.cycle_time_s);
  } catch (const ethercat::ParameterError& e) {
    if (auto v = map->get(e.field())) v->fail(e.requirement() + ", got " + v->text());
    map->fail_absent(e.field(), e.requirement() + ", got the default " + number_text(e.value()));
  }
  if (auto v = map->get("torque_feedforward")) servo.torque_feedforward = v->flag();
  if (auto v = map->get("use_velocity_offset")) drive.use_velocity_offset = v->flag();
  if (auto v = map->get("use_torque_offset")) drive.use_torque_offset = v->flag();
  if (auto v = map->get("max_missed_frames"))
    drive.max_missed_frames = static_cast<std::uint32_t>(v->unsigned_integer(kMaxU32));
  if (auto v = map->get("following_error_timeout_ms")) {
    drive.following_error_timeout_ms = static_cast<std::uint32_t>(v->unsigned_integer(kMaxU32));
  }
  if (auto v = map->get("following_error_window_rad")) {
    // The file speaks joint radians; the drive's object 0x6065 is in encoder counts, and its range
    // is the drive's (a count beyond 32 bits is held at the largest, which it refuses too).
    const double per_rad = ethercat::counts_per_rad(drive.encoder_bits, drive.gear_ratio);
    const double counts = std::round(v->non_negative() * per_rad);
    ethercat::DriveParameters probe;
    probe.following_error_window_counts =
        static_cast<std::uint32_t>(std::min<double>(counts, kMaxU32));
    // Whole counts in full below 2^53, where the bound 2^31 - 1 lies.
    const std::string counts_text =
        counts < 0x1p53 ? std::to_string(static_cast<std::uint64_t>(counts)) : number_text(counts);
    check_drive_parameter(
        *v, [&] { ethercat::validate(probe); }, counts_text + " counts (" + v->text() + " rad)");
    drive.following_error_window_counts = probe.following_error_window_counts;
  }
  return drive;
}

ethercat::BusParameters read_bus(const std::optional<Value>& section, const Scenario& run) {
  ethercat::BusParameters bus;
  const double max_sim_time_s = run.max_sim_time_s;
  // The bus cycles once per run cycle (read_planner holds the period to the drive's cycle time).
  const double cycle_time_s = run.planner.options.period;
  const auto map =
      section_map(section, {"output_delay_cycles", "input_delay_cycles", "jitter_probability",
                            "loss_probability", "lost_cycles", "seed"});
  if (!map) return bus;
  const auto checked = [](const Value& v, auto member, auto value) {
    ethercat::BusParameters probe;
    probe.*member = value;
    check_drive_parameter(
        v, [&] { ethercat::validate(probe); }, v.text());
    return value;
  };
  if (auto v = map->get("output_delay_cycles")) {
    bus.output_delay_cycles = checked(*v, &ethercat::BusParameters::output_delay_cycles,
                                      static_cast<std::uint32_t>(v->unsigned_integer(kMaxU32)));
  }
  if (auto v = map->get("input_delay_cycles")) {
    bus.input_delay_cycles = checked(*v, &ethercat::BusParameters::input_delay_cycles,
                                     static_cast<std::uint32_t>(v->unsigned_integer(kMaxU32)));
  }
  if (auto v = map->get("jitter_probability")) {
    bus.jitter_probability = checked(*v, &ethercat::BusParameters::jitter_probability, v->number());
  }
  if (auto v = map->get("loss_probability")) {
    bus.loss_probability = checked(*v, &ethercat::BusParameters::loss_probability, v->number());
  }
  if (auto v = map->get("lost_cycles")) {
    for (const Value& element : v->list()) {
      const std::uint64_t cycle = element.unsigned_integer(kMaxU64);
      if (static_cast<double>(cycle) * cycle_time_s > max_sim_time_s) {
        element.fail("cycle " + element.text() + " is at " +
                     number_text(static_cast<double>(cycle) * cycle_time_s) +
                     " s, after max_sim_time_s (" + number_text(max_sim_time_s) + " s)");
      }
      // Run cycles 0 to run_cycles - 1 exchange a frame (Bench counts them from the first): a
      // later one, even the cycle at exactly max_sim_time_s, never comes to be lost.
      const std::size_t cycles = run_cycles(run);
      if (cycle >= cycles) {
        element.fail(
            "cycle " + element.text() + " is after the run's last cycle (" +
            (cycles == 0 ? std::string("it has none")
                         : "cycle " + std::to_string(cycles - 1) + " at " +
                               number_text(static_cast<double>(cycles - 1) * cycle_time_s) + " s") +
            ", max_sim_time_s " + number_text(max_sim_time_s) + " s): it would never be lost");
      }
      bus.lost_cycles.push_back(cycle);
    }
    std::sort(bus.lost_cycles.begin(), bus.lost_cycles.end());
  }
  if (auto v = map->get("seed")) bus.seed = v->unsigned_integer(kMaxU64);
  return bus;
}

Thresholds read_thresholds(const std::optional<Value>& section) {
  Thresholds thresholds;
  // Every limit but the two below is an upper bound > 0 on the figure of the same name.
  const std::pair<const char*, std::optional<double> Thresholds::*> limits[] = {
      {"max_joint_error_rad", &Thresholds::max_joint_error_rad},
      {"max_cartesian_error_mm", &Thresholds::max_cartesian_error_mm},
      {"max_controller_frame_joint_error_rad", &Thresholds::max_controller_frame_joint_error_rad},
      {"max_controller_frame_cartesian_error_mm",
       &Thresholds::max_controller_frame_cartesian_error_mm},
      {"max_load_side_cartesian_error_mm", &Thresholds::max_load_side_cartesian_error_mm},
      {"max_preset_contour_error_mm", &Thresholds::max_preset_contour_error_mm},
      {"max_contour_error_mm", &Thresholds::max_contour_error_mm},
      {"max_torque_ratio", &Thresholds::max_torque_ratio},
      {"max_vel_ratio", &Thresholds::max_vel_ratio},
      {"max_acc_ratio", &Thresholds::max_acc_ratio},
      {"max_residual_vibration_mm", &Thresholds::max_residual_vibration_mm},
      {"max_settling_time_s", &Thresholds::max_settling_time_s},
      {"max_duration_s", &Thresholds::max_duration_s},
  };
  const auto map = section_map(
      section,
      {"max_joint_error_rad", "max_cartesian_error_mm", "max_controller_frame_joint_error_rad",
       "max_controller_frame_cartesian_error_mm", "max_load_side_cartesian_error_mm",
       "max_preset_contour_error_mm", "max_contour_error_mm", "max_torque_ratio", "max_vel_ratio",
       "max_acc_ratio", "max_residual_vibration_mm", "max_settling_time_s", "max_duration_s",
       "expected_fault", "must_end_at_rest"});
  if (!map) return thresholds;
  for (const auto& [key, member] : limits) {
    if (auto v = map->get(key)) thresholds.*member = v->positive();
  }
  if (auto v = map->get("must_end_at_rest")) thresholds.must_end_at_rest = v->flag();
  if (auto v = map->get("expected_fault")) {
    // The faults a scenario can provoke (faults: block_joint, lose_frames_s, stall_planner_s).
    const FaultKind expectable[] = {FaultKind::FollowingError, FaultKind::Watchdog,
                                    FaultKind::Underrun};
    std::vector<std::string> names{"none"};
    for (const FaultKind kind : expectable) names.push_back(fault_kind_name(kind));
    const std::string fault = v->choice(names);
    for (const FaultKind kind : expectable) {
      if (fault == fault_kind_name(kind)) thresholds.expected_fault = kind;
    }
  }
  return thresholds;
}

RenderConfig read_render(const std::optional<Value>& section, const Scenario& run) {
  RenderConfig render;
  const double max_sim_time_s = run.max_sim_time_s;
  const auto map = section_map(section, {"enabled", "frame_times_s", "width", "height"});
  if (!map) return render;
  if (auto v = map->get("enabled")) render.enabled = v->flag();
  if (auto v = map->get("frame_times_s")) {
    for (const Value& element : v->list()) {
      const double t = element.non_negative();
      if (t > max_sim_time_s) {
        element.fail("frame at " + element.text() + " s is after max_sim_time_s (" +
                     number_text(max_sim_time_s) + " s)");
      }
      // The run records a row at each of its cycles, t = k T, and a frame shows the row nearest
      // its time (report run_frames): one more than T/2 after the last row's time, even one at
      // exactly max_sim_time_s, would show a moment the run never records.
      const std::optional<std::size_t> last = last_cycle(run, 1);
      const double period = run.planner.options.period;
      if (!last) {
        element.fail("the run has no cycle (max_sim_time_s " + number_text(max_sim_time_s) +
                     " s is less than half of one): it records no row to show");
      }
      const double last_s = static_cast<double>(*last) * period;
      if (t > last_s + 0.5 * period) {
        element.fail("frame at " + element.text() + " s is after the run's last row (at " +
                     number_text(last_s) + " s, max_sim_time_s " + number_text(max_sim_time_s) +
                     " s): a frame can be at " + number_text(last_s + 0.5 * period) +
                     " s at the latest");
      }
      render.frame_times_s.push_back(t);
    }
    std::sort(render.frame_times_s.begin(), render.frame_times_s.end());
  }
  // Frames are rendered off-screen; the model's <global offwidth offheight> must also hold them.
  if (auto v = map->get("width")) render.width = static_cast<int>(v->integer(16, 4096));
  if (auto v = map->get("height")) render.height = static_cast<int>(v->integer(16, 4096));
  return render;
}

}  // namespace mrtsltp::sim::scenario_detail
