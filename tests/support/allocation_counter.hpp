#pragma once
// Test support: counts heap allocations process-wide by replacing the global operator new.
// Include in exactly ONE translation unit of a test executable (each test file is its own
// executable). Usage:
//   walk::test::AllocationCounter counter;   // starts counting
//   ... code under test ...
//   EXPECT_EQ(counter.count(), 0);

#include <atomic>
#include <cstdlib>
#include <new>

namespace walk::test {
inline std::atomic<long> g_allocations{0};
inline std::atomic<bool> g_counting{false};

class AllocationCounter {
 public:
  AllocationCounter() : start_(g_allocations.load()) { g_counting = true; }
  ~AllocationCounter() { g_counting = false; }
  long count() const { return g_allocations.load() - start_; }

 private:
  long start_;
};
}  // namespace walk::test

void* operator new(std::size_t size) {
  if (walk::test::g_counting) ++walk::test::g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (walk::test::g_counting) ++walk::test::g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
