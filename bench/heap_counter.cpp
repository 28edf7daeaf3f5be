#include "heap_counter.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::size_t> inUse{0};
std::atomic<std::size_t> peak{0};

// Each block carries its size in front, so delete knows how much to subtract.
constexpr std::size_t kHeader = alignof(std::max_align_t);

void* allocate(std::size_t size) {
    auto* block = static_cast<unsigned char*>(std::malloc(size + kHeader));
    if (!block) throw std::bad_alloc();
    *reinterpret_cast<std::size_t*>(block) = size;
    const std::size_t now = inUse.fetch_add(size) + size;
    std::size_t seen = peak.load();
    while (now > seen && !peak.compare_exchange_weak(seen, now)) {
    }
    return block + kHeader;
}

void release(void* pointer) noexcept {
    if (!pointer) return;
    auto* block = static_cast<unsigned char*>(pointer) - kHeader;
    inUse.fetch_sub(*reinterpret_cast<std::size_t*>(block));
    std::free(block);
}

// Aligned blocks keep their size one alignment unit in front, so the block stays aligned.
void* allocateAligned(std::size_t size, std::align_val_t alignment) {
    const auto unit = std::max(static_cast<std::size_t>(alignment), kHeader);
    auto* block = static_cast<unsigned char*>(std::aligned_alloc(unit, size + unit));
    if (!block) throw std::bad_alloc();
    *reinterpret_cast<std::size_t*>(block + unit - sizeof(std::size_t)) = size;
    const std::size_t now = inUse.fetch_add(size) + size;
    std::size_t seen = peak.load();
    while (now > seen && !peak.compare_exchange_weak(seen, now)) {
    }
    return block + unit;
}

void releaseAligned(void* pointer, std::align_val_t alignment) noexcept {
    if (!pointer) return;
    const auto unit = std::max(static_cast<std::size_t>(alignment), kHeader);
    auto* block = static_cast<unsigned char*>(pointer) - unit;
    inUse.fetch_sub(*reinterpret_cast<std::size_t*>(block + unit - sizeof(std::size_t)));
    std::free(block);
}

}  // namespace

void* operator new(std::size_t size, std::align_val_t alignment) { return allocateAligned(size, alignment); }
void* operator new[](std::size_t size, std::align_val_t alignment) { return allocateAligned(size, alignment); }
void operator delete(void* pointer, std::align_val_t alignment) noexcept { releaseAligned(pointer, alignment); }
void operator delete[](void* pointer, std::align_val_t alignment) noexcept { releaseAligned(pointer, alignment); }
void operator delete(void* pointer, std::size_t, std::align_val_t alignment) noexcept { releaseAligned(pointer, alignment); }
void operator delete[](void* pointer, std::size_t, std::align_val_t alignment) noexcept { releaseAligned(pointer, alignment); }
void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void operator delete(void* pointer) noexcept { release(pointer); }
void operator delete[](void* pointer) noexcept { release(pointer); }
void operator delete(void* pointer, std::size_t) noexcept { release(pointer); }
void operator delete[](void* pointer, std::size_t) noexcept { release(pointer); }

// The nothrow forms too: a runtime that brings its own (a sanitizer's) would otherwise hand a
// block without our header to the delete above.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    try {
        return allocate(size);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
    try {
        return allocateAligned(size, alignment);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t& tag) noexcept {
    return operator new(size, alignment, tag);
}
void operator delete(void* pointer, const std::nothrow_t&) noexcept { release(pointer); }
void operator delete[](void* pointer, const std::nothrow_t&) noexcept { release(pointer); }
void operator delete(void* pointer, std::align_val_t alignment, const std::nothrow_t&) noexcept {
    releaseAligned(pointer, alignment);
}
void operator delete[](void* pointer, std::align_val_t alignment, const std::nothrow_t&) noexcept {
    releaseAligned(pointer, alignment);
}

namespace wltcl::bench {

std::size_t heapInUse() { return inUse.load(); }
std::size_t heapPeak() { return peak.load(); }
void resetHeapPeak() { peak.store(inUse.load()); }

}  // namespace wltcl::bench
