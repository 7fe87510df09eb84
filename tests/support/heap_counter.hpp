#pragma once
// Live heap bytes of the process, counted by replacing the global operator new and delete
// (heap_counter.cpp, linked only into the binaries that measure memory). A HeapCounter
// reports the peak of live bytes above what was live when it was created.
#include <cstddef>

namespace hdmm::bench {

std::size_t liveHeapBytes();
std::size_t peakHeapBytes();  // since the last resetPeakHeap()
void resetPeakHeap();

class HeapCounter {
 public:
  HeapCounter() : baseline_(liveHeapBytes()) { resetPeakHeap(); }
  double peakMegabytes() const { return static_cast<double>(peakBytes()) / 1e6; }
  std::size_t peakBytes() const {
    const std::size_t peak = peakHeapBytes();
    return peak > baseline_ ? peak - baseline_ : 0;
  }

 private:
  std::size_t baseline_;
};

}  // namespace hdmm::bench
