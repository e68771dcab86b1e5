// The control system of the paper's section 5 (Figs. 27-28), in simulation:
//   buffer 1  every position to plan and its feed (the scenario's joint input);
//   buffer 2  the planner's window of k segments (RealtimePlanner);
//   buffer 3  sampled positions (SampleFifo), filled by the planning task every 20 ms;
//   buffer 4  the S-filter's output: one preset per 1 ms communication task.
// The planning task delivers the operator's commands (velocity tuning, stop, resume) due at its
// time; the planner then runs ahead of the robot by buffer 3's fill, so a command changes the
// presets that come after the samples already buffered (docs/simulation.md, "Latency").
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "mrtsltp/io/command_schedule.hpp"
#include "mrtsltp/planner/position_source.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "mrtsltp/planner/s_filter.hpp"
#include "mrtsltp/planner/sample_fifo.hpp"
#include "mrtsltp/planner/waypoints.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

class Controller {
 public:
  // Throws std::invalid_argument for settings the planner rejects.
  Controller(const planner::AxisLimits& limits, const PlannerConfig& config,
             planner::Waypoints input, std::vector<io::TimedCommand> commands);
  Controller(const Controller&) = delete;  // source_ refers to input_
  Controller& operator=(const Controller&) = delete;

  // The planning task at robot time `now`: commands due, buffer 1 -> buffer 2, planner -> buffer 3
  // until it holds config.buffer_samples samples (or the planner has nothing more to give).
  void planning_task(double now);
  // The communication task: buffer 3 -> S-filter -> `preset`. Returns false on an underrun (buffer
  // 3 empty while the planner still has path to give); `preset` then holds the last one.
  bool communication_task(Eigen::Ref<Eigen::VectorXd> preset);

  // The whole path has been sent and the filter has settled (or a stop without resume holds).
  bool done() const;
  const planner::RealtimePlanner& planner() const { return *planner_; }
  const io::CommandSchedule& commands() const { return schedule_; }
  int buffered() const { return fifo_.size(); }

 private:
  bool planner_done() const;

  PlannerConfig config_;
  planner::Waypoints input_;
  planner::WaypointSource source_;  // of input_
  std::unique_ptr<planner::RealtimePlanner> planner_;
  io::CommandSchedule schedule_;
  planner::SampleFifo fifo_;
  planner::SFilter filter_;
  planner::PlannerStatus last_status_ = planner::PlannerStatus::Working;
  Eigen::VectorXd sample_, last_sample_;
};

}  // namespace mrtsltp::sim
