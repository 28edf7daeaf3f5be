#include "wltcl/core/common/point_array.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace wltcl::core::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t wholeHugePages(std::size_t bytes) { return bytes / kHugePage * kHugePage; }

}  // namespace

// A huge-page-aligned block from the ordinary (aligned) operator new, so the heap still reuses
// the memory from run to run and heap accounting still sees it. The advice covers the whole
// huge pages of the block (the tail keeps small pages) and only changes how the kernel backs
// them; without huge pages nothing else changes.
void* allocateLarge(std::size_t bytes) {
    void* block = ::operator new(bytes, std::align_val_t{kHugePage});
#if defined(__linux__)
    madvise(block, wholeHugePages(bytes), MADV_HUGEPAGE);
#endif
    return block;
}

void deallocateLarge(void* block, std::size_t) noexcept { ::operator delete(block, std::align_val_t{kHugePage}); }

}  // namespace wltcl::core::detail
