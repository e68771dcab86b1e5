#include "mrtsltp/io/command_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrtsltp::io {

const char* command_kind_name(TimedCommand::Kind kind) {
  switch (kind) {
    case TimedCommand::Kind::FeedOverride: return "override";
    case TimedCommand::Kind::Stop: return "stop";
    case TimedCommand::Kind::Resume: return "resume";
  }
  return "";
}

CommandSchedule::CommandSchedule(std::vector<TimedCommand> commands) {
  std::stable_sort(commands.begin(), commands.end(),
                   [](const TimedCommand& a, const TimedCommand& b) { return a.time < b.time; });
  bool stopped = false;
  for (const TimedCommand& c : commands) {
    if (!std::isfinite(c.time) || c.time < 0) {
      throw std::invalid_argument("command time must be a finite number of seconds >= 0, got " +
                                  std::to_string(c.time));
    }
    if (c.kind == TimedCommand::Kind::FeedOverride &&
        !(c.factor >= planner::RealtimePlanner::kMinFeedOverride &&
          c.factor <= planner::RealtimePlanner::kMaxFeedOverride)) {
      throw std::invalid_argument(
          "feed override at " + std::to_string(c.time) + " s must be between " +
          std::to_string(planner::RealtimePlanner::kMinFeedOverride) + " and " +
          std::to_string(planner::RealtimePlanner::kMaxFeedOverride) + ", got " +
          std::to_string(c.factor));
    }
    if (c.kind == TimedCommand::Kind::Stop) stopped = true;
    if (c.kind == TimedCommand::Kind::Resume) {
      if (!stopped)
        throw std::invalid_argument("resume at " + std::to_string(c.time) +
                                    " s without an earlier stop");
      stopped = false;
    }
    responses_.push_back({c});
  }
}

void CommandSchedule::deliver(planner::RealtimePlanner& planner, double now) {
  while (next_ < responses_.size() &&
         responses_[next_].command.time <= now + 0.5 * planner.options().period) {
    CommandResponse& r = responses_[next_++];
    switch (r.command.kind) {
      case TimedCommand::Kind::FeedOverride: planner.set_feed_override(r.command.factor); break;
      case TimedCommand::Kind::Stop: planner.stop(); break;
      case TimedCommand::Kind::Resume: planner.resume(); break;
    }
    r.delivered_s = now;
    speed_at_delivery_ = planner.path_speed();
  }
}

void CommandSchedule::observe(const planner::RealtimePlanner& planner,
                              planner::PlannerStatus status, double sample_time) {
  if (next_ == 0) return;
  CommandResponse& r = responses_[next_ - 1];  // only the latest command is still being answered
  if (std::isnan(r.effect_s) && !std::isnan(planner.last_command_effect_time())) {
    r.effect_s = planner.last_command_effect_time();
    r.first_change_s = r.effect_s + planner.options().period;
  }
  if (!std::isnan(r.new_speed_s) || std::isnan(r.effect_s)) return;
  const double speed = planner.path_speed(), cap = planner.current_speed_cap();
  bool reached = false;
  switch (r.command.kind) {
    case TimedCommand::Kind::FeedOverride:
      reached =
          speed_at_delivery_ > cap ? speed <= cap * 1.01 : std::abs(speed - cap) <= 0.01 * cap;
      break;
    case TimedCommand::Kind::Stop: reached = status == planner::PlannerStatus::Stopped; break;
    case TimedCommand::Kind::Resume: reached = speed > 0; break;
  }
  if (reached) r.new_speed_s = sample_time;
}

bool CommandSchedule::resume_pending() const {
  for (std::size_t i = next_; i < responses_.size(); ++i) {
    if (responses_[i].command.kind == TimedCommand::Kind::Resume) return true;
  }
  return false;
}

}  // namespace mrtsltp::io
