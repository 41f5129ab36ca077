#pragma once
// Counts every heap allocation of the test program while a HeapCounter is alive: Eigen's
// (std::malloc), operator new's (which calls malloc) and the C library's alike. The program's own
// malloc family (glibc's documented way of replacing malloc) forwards to glibc's __libc_*
// functions. Include in exactly one source file of a test binary.
//
// Under AddressSanitizer (-DJOINTLOAD_SANITIZE=ON, scripts/sanitize.sh) the sanitizer owns the
// malloc family, so a replacement would hand its blocks to glibc's free; the count then comes from
// the sanitizer allocator's own hook, which sees the same allocations.
//
// Why not Eigen's EIGEN_RUNTIME_NO_MALLOC with set_is_malloc_allowed(false): its check is an
// eigen_assert, compiled out in the Release build the tests run in, and it sees only Eigen's own
// allocations, not a std::vector or std::string grown on the way.
#include <atomic>
#include <cerrno>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define JOINTLOAD_HEAP_COUNTER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define JOINTLOAD_HEAP_COUNTER_SANITIZER 1
#endif
#endif

#ifndef JOINTLOAD_HEAP_COUNTER_SANITIZER
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);
}
#endif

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

#ifdef JOINTLOAD_HEAP_COUNTER_SANITIZER
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void* pointer, std::size_t size),
    void (*free_hook)(const volatile void* pointer));

namespace jointload::testing {
inline void sanitizer_malloc_hook(const volatile void*, std::size_t) { note_heap_allocation(); }
inline void sanitizer_free_hook(const volatile void*) {}
[[maybe_unused]] const int sanitizer_hooks_installed =  // once: the header is in one file
    __sanitizer_install_malloc_and_free_hooks(sanitizer_malloc_hook, sanitizer_free_hook);
}  // namespace jointload::testing
#else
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
#endif
