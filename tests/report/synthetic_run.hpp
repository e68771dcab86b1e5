// A synthetic run directory as `mrtsltp run` writes it (docs/run-output.md): input.csv,
// trajectory.csv and summary.json of a 2 s move through three joint-space waypoints. The preset is
// the input sampled at 1 ms and smoothed by two moving averages (what the S-filter does), the
// actual lags it like a servo, and the limits sit 25% above the preset's peaks, so every plot has
// something to show. Shared by the report tests and bench/sim_report_bench.cpp.
#pragma once

#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "mrtsltp/robot/kinematics.hpp"

namespace mrtsltp::report::test {

struct SyntheticRun {
  double duration_s = 2.0;
  bool input_times = true;  // false: input.csv's t is empty (unlimited feed)
  std::string model = std::string(MRTSLTP_MODELS_DIR) + "/robot6.xml";  // mrtsltp::sim defines it
  std::string frame_times_json = "[0.0, 0.5, 1.0, 1.5, 2.0]";           // "[]": the report chooses
  bool other_frames = true;  // false: trajectory.csv without the columns of the other frames
};

namespace synthetic {

using Joints = std::array<double, 6>;

inline Joints lerp(const Joints& a, const Joints& b, double s) {
  Joints q{};
  for (int j = 0; j < 6; ++j) {
    q[j] = a[j] + (b[j] - a[j]) * s;
  }
  return q;
}

// Moving average over `taps` samples, the first sample repeated before the start.
inline std::vector<Joints> moving_average(const std::vector<Joints>& in, int taps) {
  std::vector<Joints> out(in.size());
  Joints sum{};
  for (int j = 0; j < 6; ++j) {
    sum[j] = in.front()[j] * taps;
  }
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Joints& leaving = i >= static_cast<std::size_t>(taps) ? in[i - taps] : in.front();
    for (int j = 0; j < 6; ++j) {
      sum[j] += in[i][j] - leaving[j];
      out[i][j] = sum[j] / taps;
    }
  }
  return out;
}

inline Eigen::Vector3d tool_mm(const Joints& q) {
  return robot::forward_kinematics(robot::paper_robot(), robot::Vector6d(q.data())).translation();
}

}  // namespace synthetic

inline void write_synthetic_run(const std::string& dir, const SyntheticRun& run = {}) {
  using synthetic::Joints;
  const std::vector<Joints> waypoints{{0.0, 0.2, -0.2, 0.0, 0.9, 0.0},
                                      {0.7, 0.5, -0.5, 0.3, 0.7, 0.4},
                                      {1.1, 0.1, 0.0, -0.2, 1.0, 0.8}};
  const double move_s = 0.7 * run.duration_s;  // then the filters settle and the robot rests
  const double rough_s = 0.01;                 // input points every 10 ms
  const int points = static_cast<int>(std::lround(move_s / rough_s));

  std::vector<Joints> input;
  std::ofstream in(dir + "/input.csv");
  in.precision(10);  // the default 6 digits would show as noise in the second differences
  in << "t,q1,q2,q3,q4,q5,q6\n";
  for (int i = 0; i <= points; ++i) {
    const double s = 2.0 * i / points;  // two segments at constant feed
    const int seg = std::min(1, static_cast<int>(s));
    input.push_back(synthetic::lerp(waypoints[seg], waypoints[seg + 1], s - seg));
    if (run.input_times) {
      in << i * rough_s;
    }
    for (double q : input.back()) {
      in << "," << q;
    }
    in << "\n";
  }

  const int cycles = static_cast<int>(std::lround(run.duration_s / 0.001));
  std::vector<Joints> sampled(cycles + 1);
  for (int i = 0; i <= cycles; ++i) {
    const double u = std::min(1.0, i * 0.001 / move_s) * points;
    const int k = std::min(points - 1, static_cast<int>(u));
    sampled[i] = synthetic::lerp(input[k], input[k + 1], u - k);
  }
  const std::vector<Joints> preset =
      synthetic::moving_average(synthetic::moving_average(sampled, 120), 60);

  std::ofstream tr(dir + "/trajectory.csv");
  tr.precision(10);
  tr << "t,cmd_q1,cmd_q2,cmd_q3,cmd_q4,cmd_q5,cmd_q6,act_q1,act_q2,act_q3,act_q4,act_q5,act_q6,"
        "cmd_x,cmd_y,cmd_z,act_x,act_y,act_z";
  if (run.other_frames) {
    tr << ",preset_q1,preset_q2,preset_q3,preset_q4,preset_q5,preset_q6,torque1,torque2,torque3,"
          "torque4,torque5,torque6,preset_x,preset_y,preset_z,load_x,load_y,load_z,"
          "preset_contour_mm,contour_mm";
  }
  tr << "\n";
  Joints actual = preset.front();
  std::array<double, 6> v_max{}, a_max{};
  for (int i = 0; i <= cycles; ++i) {
    // A first-order lag of 8 ms: errors of a few mrad while moving, none at rest.
    for (int j = 0; j < 6; ++j) {
      actual[j] += (preset[i][j] - actual[j]) * (0.001 / 0.008);
      if (i >= 1) {
        v_max[j] = std::max(v_max[j], std::abs(preset[i][j] - preset[i - 1][j]) / 0.001);
      }
      if (i >= 2) {
        a_max[j] = std::max(
            a_max[j], std::abs(preset[i][j] - 2 * preset[i - 1][j] + preset[i - 2][j]) / 1e-6);
      }
    }
    const Eigen::Vector3d c = synthetic::tool_mm(preset[i]);
    const Eigen::Vector3d a = synthetic::tool_mm(actual);
    tr << i * 0.001;
    for (double q : preset[i]) {
      tr << "," << q;
    }
    for (double q : actual) {
      tr << "," << q;
    }
    tr << "," << c.x() << "," << c.y() << "," << c.z() << "," << a.x() << "," << a.y() << ","
       << a.z();
    if (run.other_frames) {
      // The controller's preset a bus cycle ahead of the command; torques as a swing of up to
      // 0.9 of the 300 Nm limit; the preset's contour error measured until the fault at 1.3 s.
      const Joints& ahead = preset[std::min(i + 1, cycles)];
      for (double q : ahead) {
        tr << "," << q;
      }
      for (int j = 0; j < 6; ++j) {
        tr << "," << 270 * std::sin(3.0 * i * 0.001 + j);
      }
      const Eigen::Vector3d p = synthetic::tool_mm(ahead);
      tr << "," << p.x() << "," << p.y() << "," << p.z() << "," << a.x() << "," << a.y() << ","
         << a.z() << ",";
      if (i * 0.001 <= 1.3) {
        tr << (p - c).norm();
      }
      tr << "," << (a - c).norm();
    }
    tr << "\n";
  }

  auto array = [](const std::array<double, 6>& v, double scale) {
    std::string s = "[";
    for (int j = 0; j < 6; ++j) {
      s += (j ? ", " : "") + std::to_string(v[j] * scale);
    }
    return s + "]";
  };
  std::ofstream summary(dir + "/summary.json");
  summary << R"({
  "scenario": "synthetic-two-segments", "scenario_file": "/nowhere/synthetic.yaml",
  "description": "two joint-space segments, a servo lag, an override, a stop and a fault",
  "model": ")"
          << run.model << R"(", "passed": false,
  "duration_s": )"
          << move_s + 0.18 << R"(, "demand_rest_s": )" << move_s + 0.1 << R"(, "end": "finished",
  "max_joint_error_rad": {"overall": 0.012, "per_axis": [0.012, 0.006, 0.006, 0.005, 0.004, 0.007]},
  "max_cartesian_error_mm": 6.5,
  "max_vel_ratio": [0.8, 0.5, 0.5, 0.7, 0.4, 0.8], "max_acc_ratio": [0.8, 0.7, 0.6, 0.8, 0.5, 0.8],
  "limits": {"max_velocity": )"
          << array(v_max, 1.25) << R"(, "max_acceleration": )" << array(a_max, 1.25)
          << R"(, "max_torque_nm": [300, 300, 300, 300, 300, 300]},
  "thresholds": [
    {"name": "max_joint_error_rad", "limit": 0.02, "value": 0.012, "passed": true},
    {"name": "max_cartesian_error_mm", "limit": 5.0, "value": 6.5, "passed": false},
    {"name": "max_vel_ratio", "limit": 1.0, "value": 0.8, "passed": true},
    {"name": "expected_fault", "limit": null, "value": null, "passed": true,
     "detail": "no fault expected"}],
  "events": [{"kind": "override", "time_s": 0.6, "factor": 0.5, "effect_s": 0.62,
              "first_change_s": 0.621, "new_speed_s": 0.7},
             {"kind": "stop", "time_s": 0.9, "effect_s": 0.92, "first_change_s": 0.921,
              "new_speed_s": null}],
  "faults": [{"time_s": 1.3, "axis": 3, "code": "0x8611", "what": "following error"}],
  "realtime_factor": 350.0,
  "planner": {"replans": 70, "plan_us_median": 12.5, "plan_us_max": 48.0},
  "bus": {"round_trip_cycles": 3, "lost_frames": 0},
  "render": {"frame_times_s": )"
          << run.frame_times_json << "}\n}\n";
}

}  // namespace mrtsltp::report::test
