// Real-time commands at given times (an operator's feed override knob, stop and cycle-start
// buttons), delivered to the streaming planner between samples, with their measured response:
// when the command took effect, the first sample that differs, and when the new speed was reached.
#pragma once

#include <limits>
#include <vector>

#include "mrtsltp/planner/realtime.hpp"

namespace mrtsltp::io {

struct TimedCommand {
  enum class Kind { FeedOverride, Stop, Resume };
  Kind kind = Kind::FeedOverride;
  double time = 0;    // seconds from the start of the trajectory
  double factor = 1;  // feed override factor (FeedOverride only)
};

// "override", "stop", "resume": the names used in files and reports.
const char* command_kind_name(TimedCommand::Kind kind);

struct CommandResponse {
  static constexpr double kNever = std::numeric_limits<double>::quiet_NaN();
  TimedCommand command;
  double delivered_s = kNever;     // sample time at which it was handed to the planner
  double effect_s = kNever;        // sample time of the re-plan that applied it
  double first_change_s = kNever;  // first sample that differs from the plan without it
  // Override: first sample at the new cap (within 1 %; a decrease: at or below it). Stop: first
  // sample at rest. Resume: first sample moving again. NaN if not reached before the next command.
  double new_speed_s = kNever;
};

class CommandSchedule {
 public:
  // Sorts by time. Throws std::invalid_argument for a time that is not finite or < 0, a factor
  // outside the planner's range, or a resume without an earlier stop.
  explicit CommandSchedule(std::vector<TimedCommand> commands);

  // Call before planner.next_sample(): delivers every command due at that sample (time <= t + T/2).
  void deliver(planner::RealtimePlanner& planner) { deliver(planner, planner.next_sample_time()); }
  // Delivers every command due by `now` (time <= now + T/2): for a controller whose planner runs
  // ahead of the robot by a buffer, `now` is the robot's time, not the planner's.
  void deliver(planner::RealtimePlanner& planner, double now);
  // Call after planner.next_sample() with its status and the sample's time.
  void observe(const planner::RealtimePlanner& planner, planner::PlannerStatus status,
               double sample_time);
  // True while a resume is still to come (a Stopped planner will move again).
  bool resume_pending() const;
  const std::vector<CommandResponse>& responses() const { return responses_; }

 private:
  std::vector<CommandResponse> responses_;
  std::size_t next_ = 0;
  double speed_at_delivery_ = 0;
};

}  // namespace mrtsltp::io
