#pragma once
// Counts every heap allocation of the test program while a HeapCounter is alive: Eigen's
// (std::malloc), operator new's (which calls malloc) and the C library's alike. The program's own
// malloc family (glibc's documented way of replacing malloc) forwards to glibc's __libc_*
// functions. Include in exactly one source file of a test binary.
//
// Why not Eigen's EIGEN_RUNTIME_NO_MALLOC with set_is_malloc_allowed(false): its check is an
// eigen_assert, compiled out in the Release build the tests run in, and it sees only Eigen's own
// allocations, not a std::vector or std::string grown on the way.
#include <atomic>
#include <cerrno>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);
}

namespace jointload::testing {

inline std::atomic<bool> heap_counting{false};
inline std::atomic<long> heap_allocations{0};

inline void note_heap_allocation() {
  if (heap_counting.load(std::memory_order_relaxed))
    heap_allocations.fetch_add(1, std::memory_order_relaxed);
}

// Allocations made between construction and count().
class HeapCounter {
 public:
  HeapCounter() {
    heap_allocations = 0;
    heap_counting = true;
  }
  ~HeapCounter() { heap_counting = false; }
  long count() const {
    heap_counting = false;
    return heap_allocations.load();
  }
};

}  // namespace jointload::testing

extern "C" {
void* malloc(std::size_t size) {
  jointload::testing::note_heap_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  jointload::testing::note_heap_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  jointload::testing::note_heap_allocation();
  return __libc_realloc(pointer, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  jointload::testing::note_heap_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  jointload::testing::note_heap_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** pointer, std::size_t alignment, std::size_t size) {
  jointload::testing::note_heap_allocation();
  *pointer = __libc_memalign(alignment, size);
  return *pointer ? 0 : ENOMEM;
}
void free(void* pointer) { __libc_free(pointer); }
}
