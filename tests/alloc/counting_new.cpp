#include "counting_new.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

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
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size != 0 ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size != 0 ? size : 1);
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

namespace mrtsltp::testing {

long allocations() { return g_allocations.load(std::memory_order_relaxed); }

void expect_counter_sees_allocations() {
  const long before = allocations();
  static int* volatile probe;  // volatile: the new/delete pair may not be elided
  probe = new int(1);
  delete probe;
  EXPECT_EQ(allocations(), before + 1) << "the counter must see allocations";
}

}  // namespace mrtsltp::testing
