// The 1 ms cycle must not allocate: counts global operator new (counting_new.cpp) around cycles of
// a bus with loss, jitter, faults and recovery, the drives' servo loops included.
#include <gtest/gtest.h>

#include <vector>

#include "counting_new.hpp"
#include "fake_axis.hpp"
#include "mrtsltp/sim/ethercat/master.hpp"

namespace mrtsltp::sim::ethercat {
namespace {

using testing::FakeAxis;

TEST(EthercatAllocation, CyclesDoNotAllocate) {
  BusParameters bus;
  bus.output_delay_cycles = 2;
  bus.input_delay_cycles = 1;
  bus.jitter_probability = 0.1;
  bus.loss_probability = 0.02;
  bus.lost_cycles = {300, 301, 302, 303, 304};  // a watchdog fault
  std::vector<FakeAxis> axes(6);
  std::vector<Drive> drives;
  for (FakeAxis& a : axes) drives.emplace_back(DriveParameters{}, a);
  Master master(bus, std::move(drives));
  const double cpr = master.drive(0).counts_per_rad();

  mrtsltp::testing::expect_counter_sees_allocations();
  const long start = mrtsltp::testing::allocations();
  master.request_state(AlState::kOp);
  master.enable();
  for (int k = 0; k < 3000; ++k) {
    if (k == 600) master.request_state(AlState::kOp);  // acknowledge the watchdog error
    if (k == 700) master.reset_faults();
    for (std::size_t i = 0; i < master.size(); ++i) {
      master.set_target(i, master.input(i).position_actual + static_cast<std::int32_t>(cpr * 1e-4));
    }
    master.cycle();
    for (FakeAxis& a : axes) a.step(0.001);
  }
  EXPECT_EQ(mrtsltp::testing::allocations(), start);
  EXPECT_GT(master.drive(0).status().position_actual, 0) << "the axes must have moved";
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
