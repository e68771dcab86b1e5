// The wire between the master and the drives: one process data frame per master cycle, carrying
// every drive's RxPDO out and picking up every drive's TxPDO on the way (one LRW datagram).
//
// Timing, in whole cycles. The frame sent in master cycle k reaches the drives in cycle
//   a = k + output_delay (+1 if jittered: it arrived after their SYNC0),
// is processed there (outputs taken, inputs written, working counter incremented) and is back at
// the master in cycle a + input_delay. A lost frame is delivered in neither direction. When two
// frames reach the drives in the same cycle (a late one and the next on time), the drives keep
// the newest, as the sync manager's 3-buffer mode does; the older is dropped.
//
// Loss and jitter are drawn from a SplitMix64 stream seeded by BusParameters::seed, two draws per
// frame in a fixed order, so a run is reproducible bit for bit. Allocation-free after construction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mrtsltp/sim/ethercat/parameters.hpp"
#include "mrtsltp/sim/ethercat/pdo.hpp"

namespace mrtsltp::sim::ethercat {

struct Frame {
  std::uint64_t sent_cycle = 0;
  std::uint64_t arrival_cycle = 0;  // the cycle it reaches the drives
  bool in_use = false;
  bool lost = false;
  bool processed = false;  // taken by the drives (not lost, not superseded)
  std::uint16_t working_counter = 0;
  std::vector<RxPdoBytes> outputs;                  // one per drive, written by the master
  std::vector<TxPdoBytes> inputs;                   // one per drive, written by the drives
  std::vector<std::uint8_t> slave_working_counter;  // each drive's increment (0, 1 or 3)
};

class Link {
 public:
  // Throws std::invalid_argument on invalid parameters.
  Link(const BusParameters& parameters, std::size_t drives);

  // The frame of master cycle `cycle` (cycles strictly increasing), for the master to fill.
  Frame& send(std::uint64_t cycle);
  // The newest frame that reaches the drives in `cycle`, marked processed; nullptr if none.
  Frame* arrive(std::uint64_t cycle);
  // The processed frame that is back at the master in `cycle`; nullptr if none.
  const Frame* receive(std::uint64_t cycle) const;
  // An outage from now on: every frame sent in cycles [first, first + count) is lost (a cable
  // pulled for a while). Replaces an earlier outage.
  void lose_frames(std::uint64_t first, std::uint64_t count) {
    outage_begin_ = first;
    outage_end_ = first + count;
  }
  // Frames sent in these master cycles are lost, in place of BusParameters::lost_cycles (so that
  // a harness can schedule them once start-up is over). Allocates: call it outside the cycle.
  void set_lost_cycles(std::vector<std::uint64_t> cycles);

 private:
  double uniform();  // [0, 1)

  std::uint32_t output_delay_;
  std::uint32_t input_delay_;
  double jitter_probability_;
  double loss_probability_;
  std::vector<std::uint64_t> lost_cycles_;  // sorted
  std::vector<std::uint64_t> late_cycles_;  // sorted
  std::uint64_t outage_begin_ = 0, outage_end_ = 0;
  std::uint64_t rng_state_;
  std::vector<Frame> frames_;  // ring: a frame lives at most output + 1 + input delay cycles
};

}  // namespace mrtsltp::sim::ethercat
