#include "mrtsltp/sim/control/controller.hpp"

namespace mrtsltp::sim {

namespace {
planner::PlannerOptions planner_options(const PlannerConfig& config) {
  planner::PlannerOptions options = config.options;
  options.measure_replan_time = true;  // the planning task's timing goes into summary.json
  return options;
}
}  // namespace

Controller::Controller(const planner::AxisLimits& limits, const PlannerConfig& config,
                       planner::Waypoints input, std::vector<io::TimedCommand> commands)
    : config_(config),
      input_(std::move(input)),
      source_(input_),
      planner_(std::make_unique<planner::RealtimePlanner>(limits, planner_options(config),
                                                          input_.positions.front())),
      schedule_(std::move(commands)),
      fifo_(limits.axes(), config.buffer_samples),
      filter_(std::max(config.filter_taps, 1), input_.positions.front()),
      sample_(input_.positions.front()),
      last_sample_(input_.positions.front()) {}

bool Controller::planner_done() const {
  // Stopped counts as done only while the stop holds and no resume is still to come (a resume
  // just delivered has not produced a sample yet).
  return last_status_ == planner::PlannerStatus::Finished ||
         (last_status_ == planner::PlannerStatus::Stopped && planner_->stop_requested() &&
          !schedule_.resume_pending());
}

void Controller::planning_task(double now) {
  schedule_.deliver(*planner_, now);
  while (!fifo_.full() && !planner_done()) {
    planner::fill_window(*planner_, source_);  // buffer 1 -> buffer 2
    const double t = planner_->next_sample_time();
    last_status_ = planner_->next_sample(sample_);
    schedule_.observe(*planner_, last_status_, t);
    fifo_.push(sample_);
  }
}

bool Controller::communication_task(Eigen::Ref<Eigen::VectorXd> preset) {
  bool ok = true;
  if (!fifo_.empty()) {
    fifo_.pop(last_sample_);
  } else if (!planner_done()) {
    ok = false;  // underrun: the planning task did not keep up; hold the last sample
  }
  filter_.push(last_sample_, preset);
  return ok;
}

bool Controller::done() const { return planner_done() && fifo_.empty() && filter_.settled(); }

}  // namespace mrtsltp::sim
