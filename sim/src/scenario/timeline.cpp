// The timed parts of a scenario: operator events (velocity tuning, stop, resume) and injected
// faults. Each entry is a map with `at_s` and exactly one action key; lists may be in any order
// and are sorted by time (stable, so entries at the same time keep the file's order).
#include <algorithm>
#include <numeric>
#include <optional>

#include "mrtsltp/io/command_schedule.hpp"
#include "sections.hpp"

namespace mrtsltp::sim::scenario_detail {
namespace {

// The entry's action: the one present of `actions`.
std::pair<std::string, Value> action_of(const Value& entry, const Map& map,
                                        const std::vector<std::string>& actions) {
  const auto found = map.present(actions);
  if (found.empty()) {
    std::string names;
    for (const std::string& key : actions) names += (names.empty() ? "" : ", ") + key;
    entry.fail("needs one of " + names);
  }
  if (found.size() > 1)
    found[1].second.fail("an entry has one action; " + found[0].first + " is given too");
  return found[0];
}

// `what` is due at the first cycle at t with at_s <= t + T/2 (CommandSchedule::deliver,
// FaultInjector::inject_due, the same expressions): a time after the last such cycle, even one
// at exactly max_sim_time_s, would never take place.
double read_time(const Map& map, const Scenario& run, std::size_t every, const char* what) {
  const Value at = map.require("at_s");
  const double t = at.number();
  // The command schedule's own rule for times, on a schedule of one stop at t.
  check_with_library(at, [&] { io::CommandSchedule({{io::TimedCommand::Kind::Stop, t, 1}}); });
  if (t > run.max_sim_time_s) {
    at.fail("at " + at.text() + " s is after max_sim_time_s (" + number_text(run.max_sim_time_s) +
            " s)");
  }
  const double period = run.planner.options.period;
  const std::optional<std::size_t> last = last_cycle(run, every);
  if (!last) {
    at.fail("the run has no cycle (max_sim_time_s " + number_text(run.max_sim_time_s) +
            " s is less than half of one): it would never " + what);
  }
  const double last_s = static_cast<double>(*last) * period;
  if (t > last_s + 0.5 * period) {
    at.fail("at " + at.text() + " s is after the run's last " +
            (every == 1 ? "cycle" : "planning task") + " (at " + number_text(last_s) +
            " s, max_sim_time_s " + number_text(run.max_sim_time_s) + " s): it would never " +
            what);
  }
  return t;
}

// An on/off action key must say `true`: `stop: false` would be an event that does nothing.
void require_true(const Value& value) {
  if (!value.flag()) value.fail("must be true (remove the entry for no event)");
}

std::vector<std::size_t> order_by_time(const std::vector<double>& times) {
  std::vector<std::size_t> order(times.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return times[a] < times[b]; });
  return order;
}

}  // namespace

std::vector<io::TimedCommand> read_events(const std::optional<Value>& section,
                                          const Scenario& run) {
  if (!section) return {};
  std::vector<io::TimedCommand> events;
  std::vector<Value> actions;
  for (const Value& entry : section->list()) {
    const Map map = entry.map({"at_s", "override", "stop", "resume"});
    io::TimedCommand command;
    command.time = read_time(map, run, planning_cycles(run), "be delivered");
    const auto [name, value] = action_of(entry, map, {"override", "stop", "resume"});
    if (name == "override") {
      command.kind = io::TimedCommand::Kind::FeedOverride;
      command.factor = value.number();
      check_with_library(value, [&] { io::CommandSchedule({command}); });
    } else {
      command.kind = name == "stop" ? io::TimedCommand::Kind::Stop : io::TimedCommand::Kind::Resume;
      require_true(value);
    }
    events.push_back(command);
    actions.push_back(value);
  }
  std::vector<double> times;
  for (const io::TimedCommand& c : events) times.push_back(c.time);
  std::vector<io::TimedCommand> sorted;
  bool stopped = false;
  for (const std::size_t i : order_by_time(times)) {
    const io::TimedCommand& c = events[i];
    if (c.kind == io::TimedCommand::Kind::Stop) stopped = true;
    if (c.kind == io::TimedCommand::Kind::Resume) {
      if (!stopped)
        actions[i].fail("resume at " + number_text(c.time) + " s without an earlier stop");
      stopped = false;
    }
    sorted.push_back(c);
  }
  return sorted;
}

std::vector<FaultInjection> read_faults(const std::optional<Value>& section, const Scenario& run,
                                        double cycle_time_s) {
  const double max_sim_time_s = run.max_sim_time_s;
  if (!section) return {};
  std::vector<FaultInjection> faults;
  for (const Value& entry : section->list()) {
    const Map map = entry.map({"at_s", "block_joint", "lose_frames_s", "stall_planner_s"});
    FaultInjection fault;
    fault.time_s = read_time(map, run, 1, "be injected");
    const auto [name, value] =
        action_of(entry, map, {"block_joint", "lose_frames_s", "stall_planner_s"});
    if (name == "block_joint") {
      fault.kind = FaultInjection::Kind::BlockJoint;
      fault.axis = static_cast<int>(value.integer(1, kAxes)) - 1;  // the file counts joints from 1
    } else {
      fault.kind = name == "lose_frames_s" ? FaultInjection::Kind::LoseFrames
                                           : FaultInjection::Kind::StallPlanner;
      fault.duration_s = value.positive();
      if (fault.duration_s < cycle_time_s) {
        value.fail("must be at least one bus cycle (" + number_text(cycle_time_s) + " s), got " +
                   value.text());
      }
      if (fault.time_s + fault.duration_s > max_sim_time_s) {
        value.fail(
            std::string(name == "lose_frames_s" ? "the frames are lost" : "the planner stalls") +
            " until " + number_text(fault.time_s + fault.duration_s) +
            " s, after max_sim_time_s (" + number_text(max_sim_time_s) + " s)");
      }
    }
    faults.push_back(fault);
  }
  std::vector<double> times;
  for (const FaultInjection& f : faults) times.push_back(f.time_s);
  std::vector<FaultInjection> sorted;
  for (const std::size_t i : order_by_time(times)) sorted.push_back(faults[i]);
  return sorted;
}

}  // namespace mrtsltp::sim::scenario_detail
