#pragma once
// Counts heap allocations made by this test binary, to prove per-cycle functions allocate nothing.
// Include in exactly one translation unit per test executable. It interposes malloc, calloc and
// realloc (Eigen allocates with malloc, not operator new) and forwards to glibc's allocator;
// operator new goes through malloc, so every allocation is counted once.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* ptr, std::size_t size) noexcept;
void __libc_free(void* ptr) noexcept;
}

namespace teleop::test {

inline std::atomic<long> g_allocation_count{0};

/// Allocations made while the scope was alive.
class AllocationScope {
 public:
  AllocationScope() : start_(g_allocation_count.load()) {}
  long allocations() const { return g_allocation_count.load() - start_; }

 private:
  long start_;
};

}  // namespace teleop::test

extern "C" {
void* malloc(std::size_t size) noexcept {
  teleop::test::g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  teleop::test::g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) noexcept {
  teleop::test::g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(ptr, size);
}
void free(void* ptr) noexcept { __libc_free(ptr); }
}

void* operator new(std::size_t size) {
  if (void* p = malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, std::size_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t) noexcept { free(p); }
