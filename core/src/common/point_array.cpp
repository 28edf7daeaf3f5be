#include "wltcl/core/common/point_array.h"

#include <cstdint>
#include <fstream>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace wltcl::core::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t roundUp(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

#if defined(__linux__)
// Without transparent huge pages a private mapping would only add a fault per 4 KiB page on
// every run, which the heap avoids by reusing its memory; so the heap is used then.
bool hugePagesOffered() {
    static const bool offered = [] {
        std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
        std::string text;
        std::getline(setting, text);
        return text.find("[always]") != std::string::npos || text.find("[madvise]") != std::string::npos;
    }();
    return offered;
}
#endif

}  // namespace

#if defined(__linux__)

void* allocateLarge(std::size_t bytes) {
    if (!hugePagesOffered()) return ::operator new(bytes);
    const std::size_t size = roundUp(bytes);
    // Over-map by one huge page and trim, so the block starts on a huge-page boundary.
    void* mapped = mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(mapped);
    const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > start) munmap(mapped, aligned - start);
    const std::size_t tail = (start + size + kHugePage) - (aligned + size);
    if (tail > 0) munmap(reinterpret_cast<void*>(aligned + size), tail);
    // Advice only: without huge pages the block works the same, with 4 KiB pages.
    madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);
    return reinterpret_cast<void*>(aligned);
}

void deallocateLarge(void* block, std::size_t bytes) noexcept {
    if (hugePagesOffered()) munmap(block, roundUp(bytes));
    else ::operator delete(block);
}

#else

void* allocateLarge(std::size_t bytes) { return ::operator new(bytes, std::align_val_t{kHugePage}); }

void deallocateLarge(void* block, std::size_t) noexcept { ::operator delete(block, std::align_val_t{kHugePage}); }

#endif

}  // namespace wltcl::core::detail
