#pragma once
// Counts heap allocations in a test binary by replacing the global operator new, so a test can
// assert that a right-hand side allocates nothing. Include from exactly one source file of the
// binary: the replacement functions are defined here.
#include <atomic>
#include <cstdlib>
#include <new>

// These replace the global operator new and delete, so malloc and free do pair; GCC, seeing
// both inlined into a test that calls new and delete, cannot tell.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace gnomon::test {
inline std::atomic<long> g_allocations{0};
inline long allocations() {
  return g_allocations.load();
}
}  // namespace gnomon::test

void* operator new(std::size_t size) {
  ++gnomon::test::g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
// The other forms too: left to the runtime, they would allocate through its own operator new
// (ASan's, under the sanitizer build) and be freed here with free(), which ASan reports as an
// alloc-dealloc mismatch (std::stable_sort's nothrow temporary buffer did).
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++gnomon::test::g_allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
