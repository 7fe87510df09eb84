#pragma once
// SIMD lanes as a scalar type: kLanes doubles evaluated together, one payload per lane. The
// EMLA chain and the metrics are templates on the scalar, so the same code runs on double, on
// hdmm::Dual and on LaneDual = Eigen::AutoDiffScalar over Lanes (value and d/dm of kLanes
// payloads at once). Eigen's AutoDiffScalar takes its value type from the derivative's
// scalar, so the lanes are a custom Eigen scalar (NumTraits below), as Eigen documents for
// custom scalar types.
//
// Branches become selects: a comparison of Lanes gives a LaneMask, which does not convert to
// bool, so every data-dependent branch of a template has to be written with select() and
// compiles for all three scalars. GCC/Clang vector extensions give the arithmetic; the build's
// -march decides how wide the machine instructions are (docs/performance.md).
#include <cstddef>
#include <cstdint>
#include <type_traits>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "hdmm/spatial/types.hpp"

namespace hdmm {

inline constexpr int kLanes = 8;
// Whether the payload sweep streams its payloads in lanes: with AVX-512 (one register per
// lane vector) they are about 8x faster than one Dual stream per payload; built for baseline
// x86-64 (SSE2) they are slower, so the sweep streams payloads one by one there
// (docs/performance.md).
#if defined(__AVX512F__)
inline constexpr bool kLanesInSweep = true;
#else
inline constexpr bool kLanesInSweep = false;
#endif

namespace lanes_detail {
using Vec = double __attribute__((vector_size(kLanes * sizeof(double))));
using Bits = std::int64_t __attribute__((vector_size(kLanes * sizeof(double))));
// Stored aligned no more than Eigen aligns its fixed-size storage (Eigen rejects a scalar that
// needs more): the vector itself where Eigen aligns to its size (AVX-512), else an array that
// arithmetic loads into vector registers.
inline constexpr int kAlign = EIGEN_MAX_STATIC_ALIGN_BYTES >= 16 ? EIGEN_MAX_STATIC_ALIGN_BYTES : 8;
template <class V>
using Element = std::remove_cv_t<std::remove_reference_t<decltype(V{}[0])>>;
template <class V, bool kWhole = (kAlign >= sizeof(V))>
struct Stored {
  V v;
  V get() const { return v; }
  void put(const V& x) { v = x; }
  Element<V> at(int i) const { return v[i]; }
  void setAt(int i, Element<V> x) { v[i] = x; }
};
template <class V>
struct alignas(kAlign) Stored<V, false> {
  Element<V> d[kLanes];
  V get() const {
    V r;
    __builtin_memcpy(&r, d, sizeof r);
    return r;
  }
  void put(const V& x) { __builtin_memcpy(d, &x, sizeof x); }
  Element<V> at(int i) const { return d[i]; }
  void setAt(int i, Element<V> x) { d[i] = x; }
};
}  // namespace lanes_detail

// Per-lane integers: flags, regimes, counters, sample indices.
struct LaneInts {
  using Bits = lanes_detail::Bits;
  lanes_detail::Stored<Bits> s{};
  LaneInts() = default;
  LaneInts(std::int64_t x) { s.put(x - Bits{}); }  // NOLINT: broadcast
  explicit LaneInts(const Bits& x) { s.put(x); }
  Bits vec() const { return s.get(); }
  std::int64_t operator[](int i) const { return s.at(i); }
};

// All bits set in a lane where the condition holds (a vector comparison's result).
struct LaneMask {
  using Bits = lanes_detail::Bits;
  lanes_detail::Stored<Bits> s{};
  LaneMask() = default;
  explicit LaneMask(const Bits& x) { s.put(x); }
  Bits vec() const { return s.get(); }
  bool operator[](int i) const { return s.at(i) != 0; }
  void set(int i, bool x) { s.setAt(i, x ? -1 : 0); }
};
inline LaneMask operator&&(const LaneMask& a, const LaneMask& b) {
  return LaneMask(a.vec() & b.vec());
}
inline LaneMask operator||(const LaneMask& a, const LaneMask& b) {
  return LaneMask(a.vec() | b.vec());
}
inline LaneMask operator!(const LaneMask& a) { return LaneMask(~a.vec()); }
inline bool anyOf(const LaneMask& a) {
  for (int i = 0; i < kLanes; ++i)
    if (a[i]) return true;
  return false;
}
inline bool anyOf(bool a) { return a; }

struct Lanes {
  using Vec = lanes_detail::Vec;
  lanes_detail::Stored<Vec> s{};
  Lanes() = default;
  Lanes(double x) { s.put(x - Vec{}); }  // NOLINT: broadcast, as for a scalar
  explicit Lanes(const Vec& x) { s.put(x); }
  Vec vec() const { return s.get(); }
  double operator[](int i) const { return s.at(i); }
  void set(int i, double x) { s.setAt(i, x); }
  Lanes& operator+=(const Lanes& o) {
    s.put(vec() + o.vec());
    return *this;
  }
  Lanes& operator-=(const Lanes& o) {
    s.put(vec() - o.vec());
    return *this;
  }
  Lanes& operator*=(const Lanes& o) {
    s.put(vec() * o.vec());
    return *this;
  }
  Lanes& operator/=(const Lanes& o) {
    s.put(vec() / o.vec());
    return *this;
  }
};

inline Lanes operator+(const Lanes& a, const Lanes& b) { return Lanes(a.vec() + b.vec()); }
inline Lanes operator-(const Lanes& a, const Lanes& b) { return Lanes(a.vec() - b.vec()); }
inline Lanes operator*(const Lanes& a, const Lanes& b) { return Lanes(a.vec() * b.vec()); }
inline Lanes operator/(const Lanes& a, const Lanes& b) { return Lanes(a.vec() / b.vec()); }
inline Lanes operator-(const Lanes& a) { return Lanes(-a.vec()); }
inline LaneMask operator<(const Lanes& a, const Lanes& b) { return LaneMask(a.vec() < b.vec()); }
inline LaneMask operator>(const Lanes& a, const Lanes& b) { return LaneMask(a.vec() > b.vec()); }
inline LaneMask operator<=(const Lanes& a, const Lanes& b) { return LaneMask(a.vec() <= b.vec()); }
inline LaneMask operator>=(const Lanes& a, const Lanes& b) { return LaneMask(a.vec() >= b.vec()); }
inline LaneMask operator==(const Lanes& a, const Lanes& b) { return LaneMask(a.vec() == b.vec()); }
inline LaneMask operator!=(const Lanes& a, const Lanes& b) { return LaneMask(a.vec() != b.vec()); }

// Elementwise; with -fno-math-errno the compiler emits the vector instruction.
inline Lanes sqrt(const Lanes& a) {
  Lanes::Vec x = a.vec(), r;
  for (int i = 0; i < kLanes; ++i) r[i] = __builtin_sqrt(x[i]);
  return Lanes(r);
}
inline Lanes::Vec blend(const LaneMask& c, const Lanes::Vec& a, const Lanes::Vec& b) {
  using Bits = lanes_detail::Bits;
  const Bits m = c.vec();
  return reinterpret_cast<Lanes::Vec>((m & reinterpret_cast<Bits>(a)) |
                                      (~m & reinterpret_cast<Bits>(b)));
}
inline Lanes select(const LaneMask& c, const Lanes& a, const Lanes& b) {
  return Lanes(blend(c, a.vec(), b.vec()));
}
inline LaneInts select(const LaneMask& c, const LaneInts& a, const LaneInts& b) {
  const lanes_detail::Bits m = c.vec();
  return LaneInts((m & a.vec()) | (~m & b.vec()));
}
inline Lanes abs(const Lanes& a) { return select(a < 0.0, -a, a); }
inline Lanes max(const Lanes& a, const Lanes& b) { return select(a > b, a, b); }

}  // namespace hdmm

namespace Eigen {
template <>
struct NumTraits<hdmm::Lanes> : NumTraits<double> {
  using Real = hdmm::Lanes;
  using NonInteger = hdmm::Lanes;
  using Nested = hdmm::Lanes;
  using Literal = hdmm::Lanes;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1
  };
};
}  // namespace Eigen

namespace hdmm {

// kLanes payloads with their exact derivatives d/dm.
using LaneDual = Eigen::AutoDiffScalar<Eigen::Matrix<Lanes, 1, 1, Eigen::DontAlign>>;

inline const Lanes& value(const LaneDual& x) { return x.value(); }
inline const Lanes& value(const Lanes& x) { return x; }

inline LaneDual select(const LaneMask& c, const LaneDual& a, const LaneDual& b) {
  LaneDual r;
  r.value() = select(c, a.value(), b.value());
  r.derivatives()(0) = select(c, a.derivatives()(0), b.derivatives()(0));
  return r;
}

// The scalar types of a template's branch decisions and bookkeeping: double, bool, unsigned
// and std::size_t for double and Dual; Lanes, LaneMask and LaneInts for the lanes.
template <class S>
inline constexpr bool kIsLanes = std::is_same_v<S, Lanes> || std::is_same_v<S, LaneDual>;
template <class S>
using RealOf = std::conditional_t<kIsLanes<S>, Lanes, double>;
template <class S>
using MaskOf = std::conditional_t<kIsLanes<S>, LaneMask, bool>;
template <class S>
using IntsOf = std::conditional_t<kIsLanes<S>, LaneInts, std::size_t>;
template <class S>
using FlagsOf = std::conditional_t<kIsLanes<S>, LaneInts, unsigned>;

// select for the scalar types (a branch, as before); T is named where the arguments differ.
template <class T>
T select(bool c, const T& a, const T& b) {
  return c ? a : b;
}

// Sets `bit` in the lanes (or the scalar) where c holds.
inline void setFlag(unsigned& flags, bool c, unsigned bit) {
  if (c) flags |= bit;
}
inline void setFlag(LaneInts& flags, const LaneMask& c, unsigned bit) {
  flags = LaneInts(flags.vec() | (c.vec() & static_cast<std::int64_t>(bit)));
}
inline bool hasFlag(unsigned flags, unsigned bit) { return (flags & bit) != 0; }
inline LaneMask hasFlag(const LaneInts& flags, unsigned bit) {
  return LaneMask((flags.vec() & static_cast<std::int64_t>(bit)) != 0);
}
// Adds one where c holds.
inline void countIf(std::size_t& n, bool c) { n += c ? 1 : 0; }
inline void countIf(LaneInts& n, const LaneMask& c) {
  n = LaneInts(n.vec() - c.vec());
}  // true: -1

// Index arithmetic of the lanes (table lookups): +, -, *, comparisons, gathers.
inline LaneInts operator+(const LaneInts& a, const LaneInts& b) {
  return LaneInts(a.vec() + b.vec());
}
inline LaneInts operator*(const LaneInts& a, const LaneInts& b) {
  return LaneInts(a.vec() * b.vec());
}
inline LaneMask operator<(const LaneInts& a, const LaneInts& b) {
  return LaneMask(a.vec() < b.vec());
}
inline LaneInts min(const LaneInts& a, const LaneInts& b) { return select(a < b, a, b); }
inline Lanes min(const Lanes& a, const Lanes& b) { return select(a < b, a, b); }
inline LaneMask isfinite(const Lanes& a) { return abs(a) < __builtin_inf(); }  // false for NaN
// Truncation towards zero, as static_cast<std::size_t> of a non-negative double.
inline LaneInts toIndex(const Lanes& x) {
  return LaneInts(__builtin_convertvector(x.vec(), lanes_detail::Bits));
}
inline std::size_t toIndex(double x) { return static_cast<std::size_t>(x); }
inline Lanes gather(const double* table, const LaneInts& i) {
#if defined(__AVX512F__)
  // One gather instruction. Set lane by lane instead, the vector would be assembled through
  // the stack, and its wide reload of eight narrow stores stalls store-to-load forwarding.
  return Lanes(reinterpret_cast<lanes_detail::Vec>(
      _mm512_i64gather_pd(reinterpret_cast<__m512i>(i.vec()), table, sizeof(double))));
#else
  Lanes r;
  for (int l = 0; l < kLanes; ++l) r.set(l, table[i[l]]);
  return r;
#endif
}
inline double gather(const double* table, std::size_t i) { return table[i]; }
// Lane l of the result is lane k[l] of v (0 <= k[l] < kLanes): a gather from eight values held
// in a register, one permute instruction.
inline Lanes permute(const Lanes& v, const LaneInts& k) {
#if defined(__AVX512F__)
  return Lanes(reinterpret_cast<lanes_detail::Vec>(_mm512_permutexvar_pd(
      reinterpret_cast<__m512i>(k.vec()), reinterpret_cast<__m512d>(v.vec()))));
#else
  Lanes r;
  for (int l = 0; l < kLanes; ++l) r.set(l, v[k[l]]);
  return r;
#endif
}
// kLanes consecutive doubles from p (unaligned).
inline Lanes loadLanes(const double* p) {
  Lanes::Vec x;
  __builtin_memcpy(&x, p, sizeof x);
  return Lanes(x);
}
inline std::int64_t minOf(const LaneInts& a) {
  std::int64_t m = a[0];
  for (int l = 1; l < kLanes; ++l) m = a[l] < m ? a[l] : m;
  return m;
}
inline std::int64_t maxOf(const LaneInts& a) {
  std::int64_t m = a[0];
  for (int l = 1; l < kLanes; ++l) m = a[l] > m ? a[l] : m;
  return m;
}

inline double toReal(std::size_t n) { return static_cast<double>(n); }
inline Lanes toReal(const LaneInts& n) {
  return Lanes(__builtin_convertvector(n.vec(), lanes_detail::Vec));
}

// Lane i of a lanes quantity; the scalar itself otherwise.
inline double lane(double x, int) { return x; }
inline std::size_t lane(std::size_t x, int) { return x; }
inline double lane(const Lanes& x, int i) { return x[i]; }
inline Dual lane(const LaneDual& x, int i) {
  return Dual(x.value()[i], Eigen::Matrix<double, 1, 1>(x.derivatives()(0)[i]));
}
inline std::int64_t lane(const LaneInts& x, int i) { return x[i]; }

}  // namespace hdmm
