// The robot model of a run, loaded for rendering: the MJCF named by summary.json, its state, and
// where joints j1..j6 (the simulator's names, models/robot6.xml) keep their positions in qpos.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>

#include "files/run_data.hpp"

namespace mrtsltp::report::detail {

class RunModel {
 public:
  // Throws RunReportError naming the file and MuJoCo's message, or the missing joint.
  explicit RunModel(const std::string& mjcf_path);
  ~RunModel();
  RunModel(const RunModel&) = delete;
  RunModel& operator=(const RunModel&) = delete;

  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }

  // Sets the joints to q (rad, j1..j6) and updates positions, cameras and lights for rendering.
  void pose(const std::array<double, kAxes>& q);

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::array<int, kAxes> qpos_adr_{};
};

}  // namespace mrtsltp::report::detail
