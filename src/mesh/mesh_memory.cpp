// The memory of a mesh's arrays (mesh.h, UninitializedAllocator).
#include "swept/mesh/mesh.h"

#include <cstdint>
#include <new>

#include "swept/math/sanitizer.h"

// Mapped memory is left to the heap under AddressSanitizer, which checks
// only what comes through it.
#if defined(__linux__) && !defined(SWEPT_ADDRESS_SANITIZER)
#define SWEPT_MAP_LARGE_ARRAYS 1
#include <sys/mman.h>
#endif

namespace swept::detail {

#if defined(SWEPT_MAP_LARGE_ARRAYS)
namespace {
constexpr std::size_t kLarge = std::size_t(4) << 20;  // from here on, mapped
constexpr std::size_t kHuge = std::size_t(2) << 20;
constexpr std::size_t kPage = 4096;

std::size_t mappedLength(std::size_t bytes) { return (bytes + kPage - 1) / kPage * kPage; }
}  // namespace
#endif

void* allocateMeshArray(std::size_t bytes) {
#if defined(SWEPT_MAP_LARGE_ARRAYS)
    if (bytes >= kLarge && bytes <= SIZE_MAX - 2 * kHuge) {
        // Mapped with room to start on a 2 MiB boundary, the rest given back.
        const std::size_t length = mappedLength(bytes);
        void* p = ::mmap(nullptr, length + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        const auto base = reinterpret_cast<std::uintptr_t>(p);
        const std::uintptr_t start = (base + kHuge - 1) & ~std::uintptr_t(kHuge - 1);
        if (start > base) ::munmap(p, start - base);
        const std::uintptr_t tail = start + length, end = base + length + kHuge;
        if (end > tail) ::munmap(reinterpret_cast<void*>(tail), end - tail);
        (void)::madvise(reinterpret_cast<void*>(start), length, MADV_HUGEPAGE);  // a hint: refused, the pages are small
        return reinterpret_cast<void*>(start);
    }
#endif
    return ::operator new(bytes);
}

void freeMeshArray(void* p, std::size_t bytes) noexcept {
    if (p == nullptr) return;
#if defined(SWEPT_MAP_LARGE_ARRAYS)
    if (bytes >= kLarge && bytes <= SIZE_MAX - 2 * kHuge) {
        ::munmap(p, mappedLength(bytes));
        return;
    }
#else
    (void)bytes;  // every array is from the heap
#endif
    ::operator delete(p);
}

}  // namespace swept::detail
