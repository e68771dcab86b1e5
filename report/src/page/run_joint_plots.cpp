// Joint-space plots of a run, after the paper's figures: the input (16-18), the preset with the
// velocity-tuning events (19-24), preset against actual (35-38) and the tracking error (39-40).
#include <numeric>
#include <string>

#include "finite_difference.hpp"
#include "run_plots.hpp"

namespace mrtsltp::report::detail {

namespace {

std::string joint(int j) { return "Joint " + std::to_string(j + 1); }

// The six joints against time as the panels of one grid image (kJointGrid*), plots/NAME.png,
// each panel filled in by `fill` for its joint.
template <typename Fill>
ReportImage joint_grid(PlotSink& sink, const std::string& what, const std::string& y_label,
                       Fill fill, const std::string& name, const std::string& caption) {
  std::vector<PlotSpec> panels(kAxes);
  for (int j = 0; j < kAxes; ++j) {
    panels[j].title = joint(j) + " " + what;
    panels[j].x_label = "time [s]";
    panels[j].y_label = y_label;
    fill(j, panels[j]);
    // One series needs no legend (the title says what it is); two go inside, where the data
    // leaves room, so that the panel keeps its width for the time axis.
    panels[j].legend =
        panels[j].series.size() == 1 ? LegendPlacement::none : LegendPlacement::inside_clear;
    // Event labels stacked in every small panel would cover the data: the top row names them,
    // the rows below repeat only the lines.
    if (j >= kJointGridColumns) {
      for (EventMarker& e : panels[j].events) {
        e.label.clear();
      }
    }
  }
  return sink.grid(panels, kJointGridColumns, kJointGridWidth, kJointGridHeight, name, caption);
}

// All six joints over time in one plot, as the paper draws positions.
PlotSpec six_joints(const std::string& title, const std::vector<double>& t, const AxisSignals& q,
                    const std::string& x_label) {
  PlotSpec spec;
  spec.title = title;
  spec.x_label = x_label;
  spec.y_label = "position [rad]";
  for (int j = 0; j < kAxes; ++j) {
    spec.series.push_back({"q" + std::to_string(j + 1), palette_color(j), t, q[j]});
  }
  return spec;
}

std::vector<LimitLine> velocity_limit(const RunSummary& s, int j) {
  return s.max_velocity.empty() ? std::vector<LimitLine>{}
                                : plus_minus("Vmax", s.max_velocity[j], "rad/s");
}

std::vector<LimitLine> acceleration_limit(const RunSummary& s, int j) {
  return s.max_acceleration.empty() ? std::vector<LimitLine>{}
                                    : plus_minus("Amax", s.max_acceleration[j], "rad/s^2");
}

ReportSection input_plots(PlotSink& sink, const RunInput& in, const RunSummary& s) {
  ReportSection section{"Input: the planner's joint positions", {}};
  if (in.t.empty()) {
    // Unlimited feed: the positions have an order but no times, so no rates either.
    std::vector<double> index(in.q[0].size());
    std::iota(index.begin(), index.end(), 0.0);
    section.images.push_back(sink.plot(
        six_joints("Input joint positions", index, in.q, "input point [-]"), "input_positions",
        "Fig. 16: input joint positions in their order (input.csv has no times: the feed is "
        "unlimited, so there are no input velocities or accelerations)"));
    return section;
  }
  section.images.push_back(sink.plot(six_joints("Input joint positions", in.t, in.q, "time [s]"),
                                     "input_positions",
                                     "Fig. 16: input joint positions (input.csv)"));
  section.images.push_back(joint_grid(
      sink, "input velocity", "[rad/s]",
      [&](int j, PlotSpec& p) {
        const Sampled v = first_difference(in.t, in.q[j]);
        p.series = {{"input", kInputColor, v.t, v.y}};
        p.limits = velocity_limit(s, j);
      },
      "input_velocities",
      "Fig. 17: input joint velocities (finite differences of input.csv) and the limits +-Vmax"));
  if (in.t.size() >= 3) {
    section.images.push_back(joint_grid(
        sink, "input acceleration", "[rad/s^2]",
        [&](int j, PlotSpec& p) {
          const Sampled a = second_difference(in.t, in.q[j]);
          p.series = {{"input", kInputColor, a.t, a.y}};
          p.limits = acceleration_limit(s, j);
        },
        "input_accelerations",
        "Fig. 18: input joint accelerations (second differences of input.csv) and the limits "
        "+-Amax"));
  }
  return section;
}

ReportSection preset_plots(PlotSink& sink, const RunTrajectory& tr, const RunSummary& s) {
  const std::vector<EventMarker> markers = run_markers(s);
  ReportSection section{"Preset: the planned (and S-filtered) joint trajectory", {}};
  PlotSpec positions = six_joints("Preset joint positions", tr.t, tr.cmd_q, "time [s]");
  positions.events = markers;
  section.images.push_back(sink.plot(positions, "preset_positions",
                                     "Figs. 19 and 22: preset joint positions (cmd_q), with the "
                                     "velocity-tuning, stop and resume commands"));
  section.images.push_back(joint_grid(
      sink, "preset velocity", "[rad/s]",
      [&](int j, PlotSpec& p) {
        const Sampled v = first_difference(tr.t, tr.cmd_q[j]);
        p.series = {{"preset", kPresetColor, v.t, v.y}};
        p.limits = velocity_limit(s, j);
        p.events = markers;
      },
      "preset_velocities",
      "Figs. 20 and 23: preset joint velocities (1 ms differences), the limits +-Vmax and the "
      "commands"));
  section.images.push_back(joint_grid(
      sink, "preset acceleration", "[rad/s^2]",
      [&](int j, PlotSpec& p) {
        const Sampled a = second_difference(tr.t, tr.cmd_q[j]);
        p.series = {{"preset", kPresetColor, a.t, a.y}};
        p.limits = acceleration_limit(s, j);
        p.events = markers;
      },
      "preset_accelerations",
      "Figs. 21 and 24: preset joint accelerations (1 ms second differences), the limits +-Amax "
      "and the commands"));
  return section;
}

ReportSection tracking_plots(PlotSink& sink, const RunTrajectory& tr, const RunSummary& s) {
  const std::vector<EventMarker> markers = run_markers(s);
  ReportSection section{"Preset vs actual: what the drives were sent and what the robot did", {}};
  section.images.push_back(joint_grid(
      sink, "position", "[rad]",
      [&](int j, PlotSpec& p) {
        p.series = {{"preset", kPresetColor, tr.t, tr.cmd_q[j]},
                    {"actual", kActualColor, tr.t, tr.act_q[j]}};
        p.events = markers;
      },
      "tracking_positions", "Figs. 35-36: preset vs actual joint positions"));
  section.images.push_back(joint_grid(
      sink, "velocity", "[rad/s]",
      [&](int j, PlotSpec& p) {
        const Sampled cmd = first_difference(tr.t, tr.cmd_q[j]);
        const Sampled act = first_difference(tr.t, tr.act_q[j]);
        p.series = {{"preset", kPresetColor, cmd.t, cmd.y}, {"actual", kActualColor, act.t, act.y}};
        p.limits = velocity_limit(s, j);
        p.events = markers;
      },
      "tracking_velocities",
      "Figs. 37-38: preset vs actual joint velocities and the limits +-Vmax"));
  // Errors are a thousandth of the positions: mrad gives tick labels without long decimals.
  const ThresholdRow* limit = numeric_threshold(s, "max_joint_error_rad");
  section.images.push_back(joint_grid(
      sink, "error", "[mrad]",
      [&](int j, PlotSpec& p) {
        std::vector<double> e(tr.t.size());
        for (std::size_t i = 0; i < e.size(); ++i) {
          e[i] = 1e3 * (tr.act_q[j][i] - tr.cmd_q[j][i]);
        }
        p.series = {{"error", kErrorColor, tr.t, e}};
        if (limit != nullptr) {
          add_threshold(p, 1e3 * limit->limit, true, "mrad");
        }
        p.events = markers;
      },
      "joint_errors",
      "Figs. 39-40: joint tracking error act_q - cmd_q per axis" +
          std::string(limit != nullptr ? ", and the threshold max_joint_error_rad" : "")));
  if (!tr.torque[0].empty() && !s.max_torque_nm.empty()) {
    section.images.push_back(joint_grid(
        sink, "torque / limit", "",
        [&](int j, PlotSpec& p) {
          std::vector<double> ratio(tr.t.size());
          for (std::size_t i = 0; i < ratio.size(); ++i) {
            ratio[i] = tr.torque[j][i] / s.max_torque_nm[j];
          }
          p.series = {{"torque / limit", kActualColor, tr.t, ratio}};
          p.limits = plus_minus("limit", 1.0, "");
          p.events = markers;
        },
        "torque_ratios",
        "Total motor torque per joint as a fraction of its drive's limit (0x6072), +-1 the "
        "limit"));
  }
  return section;
}

}  // namespace

std::vector<ReportSection> write_joint_plots(PlotSink& sink, const RunTrajectory& trajectory,
                                             const RunInput& input, const RunSummary& summary) {
  return {input_plots(sink, input, summary), preset_plots(sink, trajectory, summary),
          tracking_plots(sink, trajectory, summary)};
}

}  // namespace mrtsltp::report::detail
