#include "bench.hpp"

#include <cmath>
#include <stdexcept>

#include "mrtsltp/sim/ethercat/counts.hpp"

namespace mrtsltp::sim {

namespace {
constexpr int kStartupCycleLimit = 500;
constexpr int kSubsteps = 1;
}  // namespace

Bench::Bench(const Scenario& scenario, const Eigen::VectorXd& start)
    : robot_(scenario.model_file, kSubsteps) {
  robot_.set_joint_positions(robot::Vector6d(start));
  robot_.set_ctrl(robot::Vector6d(start));
  axes_.reserve(kAxes);  // the drives keep references: no reallocation
  std::vector<ethercat::Drive> drives;
  for (int i = 0; i < kAxes; ++i) {
    axes_.emplace_back(robot_, i);
    drives.emplace_back(scenario.drive, axes_.back());
  }
  counts_per_rad_ = drives.front().counts_per_rad();
  master_ = std::make_unique<ethercat::Master>(scenario.bus, std::move(drives));
  master_->request_state(ethercat::AlState::kOp);
  for (int c = 0; !master_->operational(); ++c) {
    if (c == kStartupCycleLimit) throw std::runtime_error("the EtherCAT slaves did not reach Op");
    hold(start);
  }
  master_->enable();
  for (int c = 0; !master_->enabled(); ++c) {
    if (c == kStartupCycleLimit)
      throw std::runtime_error("the drives did not reach Operation enabled");
    hold(start);
  }
}

void Bench::hold(const Eigen::VectorXd& start) {
  for (int i = 0; i < kAxes; ++i)
    master_->set_target(i, ethercat::rad_to_bus_counts(start[i], counts_per_rad_));
  master_->cycle();
  robot_.step();
}

bool Bench::exchange(const Eigen::VectorXd& preset, const Eigen::VectorXd& previous_preset,
                     double period) {
  for (int i = 0; i < kAxes; ++i) {
    const double velocity = (preset[i] - previous_preset[i]) / period;
    master_->set_target(i, ethercat::rad_to_bus_counts(preset[i], counts_per_rad_),
                        static_cast<std::int32_t>(std::lround(velocity * counts_per_rad_)));
  }
  return master_->cycle().frame_received;
}

}  // namespace mrtsltp::sim
