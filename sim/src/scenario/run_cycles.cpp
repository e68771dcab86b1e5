#include <cmath>

#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim {

std::size_t run_cycles(const Scenario& scenario) {
  // lround(x) - 1 is the largest k with k + 1/2 <= x.
  return static_cast<std::size_t>(
      std::lround(scenario.max_sim_time_s / scenario.planner.options.period));
}

std::size_t planning_cycles(const Scenario& scenario) {
  // A whole multiple of the period (the loader checks it), up to the division's rounding.
  return static_cast<std::size_t>(
      std::lround(scenario.planner.planning_period_s / scenario.planner.options.period));
}

std::optional<std::size_t> last_cycle(const Scenario& scenario, std::size_t every) {
  const std::size_t cycles = run_cycles(scenario);
  if (cycles == 0) return std::nullopt;
  return (cycles - 1) / every * every;
}

}  // namespace mrtsltp::sim
