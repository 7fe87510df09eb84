#pragma once
// Streams over the samples of a series, kLanes consecutive samples per step (lane l of block b
// is sample b kLanes + l), and the reductions they need: sums, and peaks that keep the first
// sample of their largest value, as a scalar loop's `if (x > peak)` does. Lanes past the last
// sample repeat it and are masked out by `valid`.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>

#include "hdmm/scalar/lanes.hpp"

namespace hdmm {

inline constexpr std::int64_t kNoSample = std::numeric_limits<std::int64_t>::max();

// Samples k0 .. k0 + kLanes - 1 of x; past its end, its last sample again (x not empty).
inline Lanes lanesAt(std::span<const double> x, std::size_t k0) {
  if (k0 + kLanes <= x.size()) return loadLanes(x.data() + k0);
  Lanes r;
  for (int l = 0; l < kLanes; ++l) r.set(l, x[std::min(k0 + l, x.size() - 1)]);
  return r;
}

// The sample indices of the block at k0, and which of them are below n.
struct LaneBlock {
  LaneInts k;
  LaneMask valid;
  LaneBlock(std::size_t k0, std::size_t n) {
    LaneInts::Bits b;
    for (int l = 0; l < kLanes; ++l) b[l] = static_cast<std::int64_t>(k0) + l;
    k = LaneInts(b);
    valid = LaneMask(b < static_cast<std::int64_t>(n));
  }
};

inline double sumOf(const Lanes& v) {
  double s = 0;
  for (int l = 0; l < kLanes; ++l) s += v[l];
  return s;
}

// The largest of the lanes and the earliest sample holding it (`at`: per lane, its first).
inline void largestLane(const Lanes& value, const LaneInts& at, double& out, std::size_t& sample) {
  out = value[0];
  std::int64_t k = at[0];
  for (int l = 1; l < kLanes; ++l)
    if (value[l] > out || (value[l] == out && at[l] < k)) out = value[l], k = at[l];
  sample = static_cast<std::size_t>(k);
}

// max_k x_k from 0 with its first sample, and the first sample beyond `bound` by more than
// `tolerance` relative (!(x <= bound (1 + tolerance)): a NaN bound is beyond everywhere).
struct LanePeak {
  Lanes peak = 0.0;
  LaneInts at = 0, first_beyond = kNoSample;
  void add(const Lanes& x, const LaneBlock& b, double bound, double tolerance) {
    const LaneMask higher = b.valid && x > peak;
    peak = select(higher, x, peak);
    at = select(higher, b.k, at);
    const LaneMask beyond = b.valid && !(x <= Lanes(bound * (1 + tolerance)));
    first_beyond = min(first_beyond, select(beyond, b.k, LaneInts(kNoSample)));
  }
  double value(std::size_t& sample) const {
    double v = 0;
    largestLane(peak, at, v, sample);
    return v;
  }
  std::int64_t firstBeyond() const { return minOf(first_beyond); }  // kNoSample: never
};

}  // namespace hdmm
