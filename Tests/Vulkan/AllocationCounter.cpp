#include "AllocationCounter.h"

#include <atomic>
#include <cstdlib>
#include <new>
#ifdef _WIN32
#include <malloc.h>
#endif

namespace {
std::atomic<bool> gCounting{false};
std::atomic<size_t> gAllocations{0};
}  // namespace

// These replace the global allocator, every form of it (libraries loaded into the process, the
// validation layer among them, use several), so malloc/free underneath are always the matching
// pair; GCC cannot see that and warns at -O2.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
#ifdef _WIN32
// Windows' C runtime has no aligned_alloc, and what _aligned_malloc returns only _aligned_free
// frees, so every allocation takes that pair there.
void Free(void* p) {
    _aligned_free(p);
}
#else
void Free(void* p) {
    std::free(p);
}
#endif
void* CountedAllocate(std::size_t bytes, std::size_t alignment = 0) {
    if (gCounting.load(std::memory_order_relaxed)) gAllocations.fetch_add(1);
    if (bytes == 0) bytes = 1;
#ifdef _WIN32
    return _aligned_malloc(
        bytes, alignment > alignof(std::max_align_t) ? alignment : alignof(std::max_align_t));
#else
    if (alignment > alignof(std::max_align_t)) {
        return std::aligned_alloc(alignment, (bytes + alignment - 1) / alignment * alignment);
    }
    return std::malloc(bytes);
#endif
}
void* CountedAllocateOrThrow(std::size_t bytes, std::size_t alignment = 0) {
    if (void* p = CountedAllocate(bytes, alignment)) return p;
    throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) {
    return CountedAllocateOrThrow(n);
}
void* operator new[](std::size_t n) {
    return CountedAllocateOrThrow(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    return CountedAllocate(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    return CountedAllocate(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
    return CountedAllocateOrThrow(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
    return CountedAllocateOrThrow(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return CountedAllocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return CountedAllocate(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept {
    Free(p);
}
void operator delete[](void* p) noexcept {
    Free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    Free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    Free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    Free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    Free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    Free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    Free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    Free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    Free(p);
}
#pragma GCC diagnostic pop

namespace hbao::testing {

void StartCountingAllocations() {
    gAllocations = 0;
    gCounting = true;
}

size_t StopCountingAllocations() {
    gCounting = false;
    return gAllocations;
}

}  // namespace hbao::testing
