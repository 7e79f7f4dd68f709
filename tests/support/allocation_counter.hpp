#pragma once
// Counts heap allocations made by this test binary, to prove per-cycle functions allocate nothing.
// Include in exactly one translation unit per test executable: it replaces global operator new.
#include <atomic>
#include <cstdlib>
#include <new>

namespace teleop::test {

inline std::atomic<long>& allocationCount() {
  static std::atomic<long> count{0};
  return count;
}

/// Allocations made while the scope was alive.
class AllocationScope {
 public:
  AllocationScope() : start_(allocationCount().load()) {}
  long allocations() const { return allocationCount().load() - start_; }

 private:
  long start_;
};

}  // namespace teleop::test

void* operator new(std::size_t size) {
  teleop::test::allocationCount().fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
