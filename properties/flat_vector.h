#pragma once
// Internal: std::vector for the checkers' large flat arrays (per half-edge, per vertex).
//
// Why: first-touch page faults dominated the cost of checking a 10^6-point mesh (measured on
// the development VM: touching 64 MB in 4 KiB pages took 0.22 s, in 2 MiB pages 4 ms; the check
// touches ~150 MB). Blocks of 1 MiB or more are therefore allocated on 2 MiB boundaries, in
// whole 2 MiB pages, and offered to the kernel for transparent huge pages (madvise; a no-op
// where unsupported).
// Smaller blocks use plain operator new.
//
// Elements constructed without a value are default-initialized, not zeroed: FlatVector<int>(n)
// holds indeterminate values (the arrays are written in full before they are read, and zeroing
// hundreds of megabytes that are about to be overwritten was measurable). Give a value to get
// one: FlatVector<uint32_t>(n, 0).

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace circumspect::properties::detail {

template <class T>
struct FlatAllocator {
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t(2) << 20;

  FlatAllocator() = default;
  template <class U>
  FlatAllocator(const FlatAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHuge / 2) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHuge / 2)
      ::operator delete(p);
    else
      std::free(p);
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) == 0)
      ::new (static_cast<void*>(p)) U;  // default-initialization
    else
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const FlatAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using FlatVector = std::vector<T, FlatAllocator<T>>;

}  // namespace circumspect::properties::detail
