#pragma once

#include <cstddef>

namespace wltcl::bench {

// Heap bytes in use now and the peak since the last reset, counted by the replaced global
// operator new/delete of the benchmark binary (heap_counter.cpp).
std::size_t heapInUse();
std::size_t heapPeak();
void resetHeapPeak();

}  // namespace wltcl::bench
