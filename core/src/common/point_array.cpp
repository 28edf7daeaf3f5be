#include "wltcl/core/common/point_array.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace wltcl::core::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

#if defined(__linux__)
// Asks the kernel to map every whole page of [block, block + bytes) now, in one call. A fresh
// block would otherwise fault page by page on first write, and each fault is a trap, which is
// costly in a virtual machine; on pages already mapped (memory the heap reuses) the call only
// walks the page table. Advice only: a kernel without MADV_POPULATE_WRITE (before 5.14)
// declines and the pages fault in as usual.
void populate(void* block, std::size_t bytes) {
    static const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const auto start = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t first = (start + page - 1) / page * page;
    const std::uintptr_t last = (start + bytes) / page * page;
#if defined(MADV_POPULATE_WRITE)
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
#else
    (void)first;
    (void)last;
#endif
}
#endif

}  // namespace

void* allocateMedium(std::size_t bytes) {
    void* block = ::operator new(bytes);
#if defined(__linux__)
    populate(block, bytes);
#endif
    return block;
}

void deallocateMedium(void* block) noexcept { ::operator delete(block); }

// A huge-page-aligned block from the ordinary (aligned) operator new, so the heap still reuses
// the memory from run to run and heap accounting still sees it. The huge-page advice covers
// the block's whole huge pages (the tail keeps small pages) and only changes how the kernel
// backs them; without huge pages nothing else changes.
void* allocateLarge(std::size_t bytes) {
    void* block = ::operator new(bytes, std::align_val_t{kHugePage});
#if defined(__linux__)
    madvise(block, bytes / kHugePage * kHugePage, MADV_HUGEPAGE);
    populate(block, bytes);
#endif
    return block;
}

void deallocateLarge(void* block) noexcept { ::operator delete(block, std::align_val_t{kHugePage}); }

}  // namespace wltcl::core::detail
