#include "bench/heap.h"

#include <malloc.h>

#include <atomic>
#include <cerrno>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define CIRCUMSPECT_COUNT_HEAP 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CIRCUMSPECT_COUNT_HEAP 0
#endif
#endif
#ifndef CIRCUMSPECT_COUNT_HEAP
#define CIRCUMSPECT_COUNT_HEAP 1
#endif

namespace {

// Invariant: heap_now is the sum of malloc_usable_size over the live blocks handed out through
// the wrappers (minus those freed that came from elsewhere, see heap.h); heap_high >= heap_now
// at every moment since the last reset.
std::atomic<long long> heap_now{0};
std::atomic<long long> heap_high{0};

}  // namespace

#if CIRCUMSPECT_COUNT_HEAP

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void* __libc_valloc(size_t);
void* __libc_pvalloc(size_t);
void __libc_free(void*);
}

namespace {

void* counted(void* block) {
  if (block) {
    const auto size = static_cast<long long>(malloc_usable_size(block));
    const long long now = heap_now.fetch_add(size, std::memory_order_relaxed) + size;
    long long high = heap_high.load(std::memory_order_relaxed);
    while (now > high && !heap_high.compare_exchange_weak(high, now, std::memory_order_relaxed)) {
    }
  }
  return block;
}

void uncount(void* block) {
  if (block)
    heap_now.fetch_sub(static_cast<long long>(malloc_usable_size(block)),
                       std::memory_order_relaxed);
}

}  // namespace

extern "C" {
void* malloc(size_t n) { return counted(__libc_malloc(n)); }
void* calloc(size_t k, size_t n) { return counted(__libc_calloc(k, n)); }
void free(void* block) {
  uncount(block);
  __libc_free(block);
}
// realloc may move the block or fail (then the old block stays live): count what survives.
void* realloc(void* block, size_t n) {
  const long long old_size = block ? static_cast<long long>(malloc_usable_size(block)) : 0;
  void* moved = __libc_realloc(block, n);
  if (!moved && n != 0) return nullptr;
  heap_now.fetch_sub(old_size, std::memory_order_relaxed);
  return counted(moved);
}
void* memalign(size_t alignment, size_t n) { return counted(__libc_memalign(alignment, n)); }
void* aligned_alloc(size_t alignment, size_t n) { return counted(__libc_memalign(alignment, n)); }
void* valloc(size_t n) { return counted(__libc_valloc(n)); }
void* pvalloc(size_t n) { return counted(__libc_pvalloc(n)); }
int posix_memalign(void** out, size_t alignment, size_t n) {
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* block = counted(__libc_memalign(alignment, n));
  if (!block) return ENOMEM;
  *out = block;
  return 0;
}
}

#endif  // CIRCUMSPECT_COUNT_HEAP

namespace circumspect::bench {

bool heap_counted() { return CIRCUMSPECT_COUNT_HEAP != 0; }

long long heap_in_use() { return heap_now.load(std::memory_order_relaxed); }

void reset_heap_peak() { heap_high.store(heap_now.load(std::memory_order_relaxed)); }

long long heap_peak() { return heap_high.load(std::memory_order_relaxed); }

void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, -1);
}

}  // namespace circumspect::bench
