// The 1 ms cycle must not allocate: counts global operator new around cycles of a bus with loss,
// jitter, faults and recovery. This file replaces the global allocation functions of the test
// binary with counting ones that forward to malloc/free (allowed by [replacement.functions]).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "fake_axis.hpp"
#include "mrtsltp/sim/ethercat/master.hpp"

namespace {
std::atomic<long> g_allocations{0};

// Out of line: GCC 12 otherwise inlines free() next to a new-expression and warns
// (-Wmismatched-new-delete), although the pair is consistent.
[[gnu::noinline]] void* acquire(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size != 0 ? size : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t size) { return acquire(size); }
void* operator new[](std::size_t size) { return acquire(size); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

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

  const long before = g_allocations.load();
  static int* volatile probe;  // volatile: the new/delete pair may not be elided
  probe = new int(1);
  delete probe;
  ASSERT_EQ(g_allocations.load(), before + 1) << "the counter must see allocations";
  const long start = g_allocations.load();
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
  EXPECT_EQ(g_allocations.load(), start);
  EXPECT_GT(master.drive(0).status().position_actual, 0) << "the axes must have moved";
}

}  // namespace
}  // namespace mrtsltp::sim::ethercat
