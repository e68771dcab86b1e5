#include "bench.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrtsltp/sim/ethercat/cia402.hpp"
#include "mrtsltp/sim/ethercat/counts.hpp"

namespace mrtsltp::sim {

namespace {
// Each start-up phase (the ESM to Op, then CiA 402 to Operation enabled) is a few handshakes, and
// the master sees each answer one bus round trip (output delay + 1 + input delay cycles) after its
// request. As a real master does for a state change, it gives a phase a time-out and then reports
// the bus as not started (the run ends with RunEnd::Error and this message): 100 round trips, and
// never less than 0.5 s, so that a bus that loses or delays a frame now and then still starts and
// one that cannot start is found within seconds.
constexpr std::uint64_t kStartupRoundTrips = 100;
constexpr std::uint64_t kStartupMinCycles = 500;

std::uint64_t startup_timeout_cycles(const ethercat::BusParameters& bus) {
  const std::uint64_t round_trip =
      std::uint64_t{bus.output_delay_cycles} + 1 + std::uint64_t{bus.input_delay_cycles};
  return std::max(kStartupMinCycles, kStartupRoundTrips * round_trip);
}

// The bus without the scheduled losses: the scenario counts lost cycles from the run's first
// cycle, which comes after start-up.
ethercat::BusParameters startup_bus(ethercat::BusParameters bus) {
  bus.lost_cycles.clear();
  return bus;
}

const char* al_state_name(ethercat::AlState state) {
  switch (state) {
    case ethercat::AlState::kInit: return "Init";
    case ethercat::AlState::kPreOp: return "Pre-Op";
    case ethercat::AlState::kBoot: return "Bootstrap";
    case ethercat::AlState::kSafeOp: return "Safe-Op";
    case ethercat::AlState::kOp: return "Op";
  }
  return "unknown";
}

// Why the slaves are not all in Op without error: the first one that is not.
std::string esm_failure(const ethercat::Master& master, std::uint64_t cycles) {
  std::ostringstream out;
  out << "the EtherCAT slaves did not reach Op within " << cycles << " cycles";
  for (std::size_t i = 0; i < master.size(); ++i) {
    const ethercat::AlStatus& al = master.al_status(i);
    if (al.state == ethercat::AlState::kOp && !al.error) continue;
    out << ": slave " << i + 1 << " is in " << al_state_name(al.state)
        << (al.error ? " with an error" : "") << ", AL status code 0x" << std::hex << std::setw(4)
        << std::setfill('0') << al.code;
    break;
  }
  return out.str();
}

// Why the drives are not all following their targets: the first one that is not.
std::string enable_failure(const ethercat::Master& master, std::uint64_t cycles) {
  std::ostringstream out;
  out << "the drives did not reach Operation enabled within " << cycles << " cycles";
  for (std::size_t i = 0; i < master.size(); ++i) {
    const ethercat::TxPdo& input = master.input(i);
    const std::optional<ethercat::State> state = ethercat::decode_state(input.statusword);
    if (state == ethercat::State::kOperationEnabled &&
        (input.statusword & ethercat::statusword::kCspFollowsTarget) != 0)
      continue;
    out << ": drive " << i + 1 << " reports statusword 0x" << std::hex << std::setw(4)
        << std::setfill('0') << input.statusword;
    if (input.error_code != 0) out << ", error code 0x" << std::setw(4) << input.error_code;
    break;
  }
  return out.str();
}

std::uint32_t rescaled(std::uint32_t counts, double scale) {
  const double x = std::round(counts * scale);
  return static_cast<std::uint32_t>(
      std::min(x, static_cast<double>(std::numeric_limits<std::int32_t>::max())));
}

int substeps_of(const Scenario& scenario) {
  return static_cast<int>(
      std::lround(scenario.drive.servo.loop_rate_hz * scenario.drive.cycle_time_s));
}
}  // namespace

ethercat::DriveParameters axis_drive_parameters(const Scenario& scenario, int axis) {
  ethercat::DriveParameters p = scenario.drive;
  const auto a = static_cast<std::size_t>(axis);
  const double scale = scenario.plant.gear_ratio[a] / p.gear_ratio;
  p.following_error_window_counts = rescaled(p.following_error_window_counts, scale);
  p.position_window_counts = rescaled(p.position_window_counts, scale);
  p.enable_window_counts = rescaled(p.enable_window_counts, scale);
  p.gear_ratio = scenario.plant.gear_ratio[a];
  p.max_torque_nm = scenario.plant.torque_limit_nm[a];
  return p;
}

Bench::Bench(const Scenario& scenario, const Eigen::VectorXd& start)
    : robot_(scenario.model_file, scenario.plant, substeps_of(scenario)) {
  robot_.set_joint_positions(robot::Vector6d(start));
  axes_.reserve(kAxes);  // the drives keep references: no reallocation
  std::vector<ethercat::Drive> drives;
  for (int i = 0; i < kAxes; ++i) {
    const ethercat::DriveParameters parameters = axis_drive_parameters(scenario, i);
    axes_.emplace_back(robot_, i, parameters);
    drives.emplace_back(parameters, axes_.back());
    counts_per_rad_[static_cast<std::size_t>(i)] = drives.back().counts_per_rad();
  }
  master_ = std::make_unique<ethercat::Master>(startup_bus(scenario.bus), std::move(drives));
  const std::uint64_t timeout = startup_timeout_cycles(scenario.bus);
  master_->request_state(ethercat::AlState::kOp);
  for (std::uint64_t c = 0; !master_->operational(); ++c) {
    if (c == timeout) throw std::runtime_error(esm_failure(*master_, timeout));
    hold(start);
  }
  master_->enable();
  for (std::uint64_t c = 0; !master_->enabled(); ++c) {
    if (c == timeout) throw std::runtime_error(enable_failure(*master_, timeout));
    hold(start);
  }
  std::vector<std::uint64_t> lost = scenario.bus.lost_cycles;
  for (std::uint64_t& cycle : lost) cycle += master_->cycles();  // run cycle 0 is the next one
  master_->set_lost_cycles(std::move(lost));
}

void Bench::hold(const Eigen::VectorXd& start) {
  for (int i = 0; i < kAxes; ++i)
    master_->set_target(i, ethercat::rad_to_bus_counts(start[i], counts_per_rad(i)));
  master_->cycle();
  step_physics();
}

void Bench::step_physics() {
  for (int s = 0; s < robot_.substeps(); ++s) {
    for (MujocoAxis& axis : axes_) axis.servo_step();
    robot_.substep();
  }
}

bool Bench::exchange(const Eigen::VectorXd& preset, const Eigen::VectorXd& previous_preset,
                     double period) {
  for (int i = 0; i < kAxes; ++i) {
    const double velocity = (preset[i] - previous_preset[i]) / period;
    master_->set_target(i, ethercat::rad_to_bus_counts(preset[i], counts_per_rad(i)),
                        static_cast<std::int32_t>(std::lround(velocity * counts_per_rad(i))));
  }
  return master_->cycle().frame_received;
}

}  // namespace mrtsltp::sim
