#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace wltcl::core {

namespace detail {
// Medium blocks come from the heap and are mapped in at once; large blocks also start on a
// 2 MiB boundary and ask for transparent huge pages. Small ones are ordinary heap blocks.
void* allocateMedium(std::size_t bytes);
void deallocateMedium(void* block) noexcept;
void* allocateLarge(std::size_t bytes);
void deallocateLarge(void* block) noexcept;
constexpr std::size_t kMediumBlockBytes = std::size_t{256} << 10;
constexpr std::size_t kLargeBlockBytes = std::size_t{4} << 20;
}  // namespace detail

// Allocator for the big per-point arrays of one run (neighbour tables, normals, labels).
//
// Two costs of std::vector dominate those arrays in a fresh process, and both are avoidable:
// resize() zero-fills memory the algorithm overwrites anyway, and the first write to every
// 4 KiB page is a page fault, a trap that is expensive in a virtual machine (a 50 k-point run
// touches about 3 000 pages). This allocator leaves new elements default-initialised
// (uninitialised for numbers; the owner writes every one), maps blocks of 256 KiB and more in
// with one call, and backs blocks of 4 MiB and more (the neighbour table) with huge pages
// where the kernel offers them (Linux "madvise" mode).
template <class T>
class PointArrayAllocator {
public:
    using value_type = T;

    PointArrayAllocator() noexcept = default;
    template <class U>
    PointArrayAllocator(const PointArrayAllocator<U>&) noexcept {}

    T* allocate(std::size_t count) {
        const std::size_t bytes = count * sizeof(T);
        if (bytes >= detail::kLargeBlockBytes) return static_cast<T*>(detail::allocateLarge(bytes));
        if (bytes >= detail::kMediumBlockBytes) return static_cast<T*>(detail::allocateMedium(bytes));
        return std::allocator<T>().allocate(count);
    }
    void deallocate(T* block, std::size_t count) noexcept {
        const std::size_t bytes = count * sizeof(T);
        if (bytes >= detail::kLargeBlockBytes) detail::deallocateLarge(block);
        else if (bytes >= detail::kMediumBlockBytes) detail::deallocateMedium(block);
        else std::allocator<T>().deallocate(block, count);
    }

    // Default-initialisation instead of value-initialisation: no zero fill.
    template <class U>
    void construct(U* place) noexcept(std::is_nothrow_default_constructible<U>::value) {
        ::new (static_cast<void*>(place)) U;
    }
    template <class U, class... Arguments>
    void construct(U* place, Arguments&&... arguments) {
        ::new (static_cast<void*>(place)) U(std::forward<Arguments>(arguments)...);
    }

    template <class U>
    bool operator==(const PointArrayAllocator<U>&) const noexcept {
        return true;
    }
    template <class U>
    bool operator!=(const PointArrayAllocator<U>&) const noexcept {
        return false;
    }
};

// A vector whose resize() leaves numbers unset; write every element before reading it.
template <class T>
using PointArray = std::vector<T, PointArrayAllocator<T>>;

}  // namespace wltcl::core
