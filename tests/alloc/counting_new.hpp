// A counting global operator new for the allocation tests (tests/alloc): counting_new.cpp replaces
// the global allocation functions of this test binary, and only of it, with ones that count every
// call and forward to malloc/free (allowed by [replacement.functions]).
#pragma once

namespace mrtsltp::testing {

// Calls of any global operator new since the program started.
long allocations();

// Fails the current test unless the counter sees a new-expression that cannot be elided.
void expect_counter_sees_allocations();

}  // namespace mrtsltp::testing
