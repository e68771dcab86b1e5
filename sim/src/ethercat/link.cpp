// The process data frames on the wire: delay, jitter and loss (see link.hpp).
#include <algorithm>
#include <cstdint>
#include <utility>

#include "mrtsltp/sim/ethercat/link.hpp"

namespace mrtsltp::sim::ethercat {

Link::Link(const BusParameters& parameters, std::size_t drives)
    : output_delay_((validate(parameters), parameters.output_delay_cycles)),
      input_delay_(parameters.input_delay_cycles),
      jitter_probability_(parameters.jitter_probability),
      loss_probability_(parameters.loss_probability),
      lost_cycles_(parameters.lost_cycles),
      late_cycles_(parameters.late_cycles),
      rng_state_(parameters.seed) {
  std::sort(lost_cycles_.begin(), lost_cycles_.end());
  std::sort(late_cycles_.begin(), late_cycles_.end());
  // A frame sent in cycle k is back by k + output_delay + 1 + input_delay at the latest, so its
  // slot (k modulo the ring size) is free again in cycle k + output_delay + input_delay + 2.
  frames_.resize(output_delay_ + input_delay_ + 2);
  for (Frame& f : frames_) {
    f.outputs.resize(drives);
    f.inputs.resize(drives);
    f.slave_working_counter.resize(drives);
  }
}

void Link::set_lost_cycles(std::vector<std::uint64_t> cycles) {
  lost_cycles_ = std::move(cycles);
  std::sort(lost_cycles_.begin(), lost_cycles_.end());
}

Frame& Link::send(std::uint64_t cycle) {
  Frame& f = frames_[cycle % frames_.size()];
  // Both draws every frame, in this order, so each stream does not depend on the other's setting.
  const bool random_loss = uniform() < loss_probability_;
  const bool random_late = uniform() < jitter_probability_;
  const bool late =
      random_late || std::binary_search(late_cycles_.begin(), late_cycles_.end(), cycle);
  f.sent_cycle = cycle;
  f.arrival_cycle = cycle + output_delay_ + (late ? 1 : 0);
  f.in_use = true;
  f.lost = random_loss || std::binary_search(lost_cycles_.begin(), lost_cycles_.end(), cycle) ||
           (cycle >= outage_begin_ && cycle < outage_end_);
  f.processed = false;
  f.working_counter = 0;
  std::fill(f.slave_working_counter.begin(), f.slave_working_counter.end(), std::uint8_t{0});
  return f;
}

Frame* Link::arrive(std::uint64_t cycle) {
  Frame* newest = nullptr;
  for (Frame& f : frames_) {
    if (!f.in_use || f.lost || f.arrival_cycle != cycle) continue;
    if (newest == nullptr || f.sent_cycle > newest->sent_cycle) newest = &f;
  }
  if (newest != nullptr) newest->processed = true;
  return newest;
}

const Frame* Link::receive(std::uint64_t cycle) const {
  for (const Frame& f : frames_) {
    if (f.in_use && f.processed && f.arrival_cycle + input_delay_ == cycle) return &f;
  }
  return nullptr;
}

double Link::uniform() {
  // SplitMix64 (Steele, Lea, Flood 2014): tiny, full period 2^64, and identical on every platform,
  // unlike the distributions of <random>.
  std::uint64_t z = (rng_state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

}  // namespace mrtsltp::sim::ethercat
