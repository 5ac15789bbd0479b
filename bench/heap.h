#pragma once
// The heap of this process, counted: the bytes malloc has handed out and not yet taken back, and
// a high-water mark of them. heap.cpp replaces malloc, calloc, realloc, free and the aligned
// allocators (glibc documents this replacement, "Replacing malloc") with thin wrappers around
// glibc's own allocator that add malloc_usable_size of each block to an atomic counter, so that
// every allocation of the process is counted: operator new, CGAL, Qhull, GMP, libstdc++. Any
// program that links circumspect::bench gets the wrappers; they cost an atomic add per call.
//
// Under AddressSanitizer, whose allocator replaces glibc's, the wrappers are left out
// (heap_counted() is false) and the counters stay at zero.

namespace circumspect::bench {

// Whether this build counts the heap.
bool heap_counted();

// Bytes allocated and not yet freed, process-wide (usable sizes, so a little above what was
// asked for). Blocks from before the wrappers existed are not in it, so only differences mean
// anything.
long long heap_in_use();

// Starts a new high-water mark at the heap in use now.
void reset_heap_peak();

// The highest heap_in_use() since the last reset_heap_peak().
long long heap_peak();

// Keeps freed memory in the process from now on (glibc: no mmap for large blocks, no trimming):
// on this project's virtual machines the first touch of a page costs about 10 us, which would
// otherwise dominate a run at 10^6 points and charge each implementation for the allocator's
// choice to return its arrays to the kernel. For benchmark processes only.
void keep_freed_memory();

}  // namespace circumspect::bench
