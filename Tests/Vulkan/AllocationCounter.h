// Counts the C++ allocations of the whole program while counting is on, by replacing the global
// operator new and delete. Linked into a test or benchmark executable, it answers "does this call
// allocate?". Mesa's driver allocates with malloc, so without the validation layer (which is C++)
// what is counted is ours.
#pragma once

#include <cstddef>

namespace hbao::testing {

void StartCountingAllocations();
// Stops counting; returns the allocations since the start.
size_t StopCountingAllocations();

}  // namespace hbao::testing
