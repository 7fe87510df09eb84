#include "heap_counter.hpp"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> live{0}, peak{0};

void* allocate(std::size_t n) {
  void* p = std::malloc(n > 0 ? n : 1);
  if (!p) throw std::bad_alloc();
  const std::size_t now = live += malloc_usable_size(p);
  std::size_t seen = peak.load();
  while (now > seen && !peak.compare_exchange_weak(seen, now)) {
  }
  return p;
}

void release(void* p) noexcept {
  if (!p) return;
  live -= malloc_usable_size(p);
  std::free(p);
}
}  // namespace

namespace hdmm::bench {
std::size_t liveHeapBytes() { return live.load(); }
std::size_t peakHeapBytes() { return peak.load(); }
void resetPeakHeap() { peak = live.load(); }
}  // namespace hdmm::bench

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
