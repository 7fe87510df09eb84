#pragma once
// 3-vector products written per component, forced inline, for the inner loops of the recursive
// algorithms: Eigen's expressions of 3x3 transposed products are left out of line by gcc
// there, and a call per product costs as much as the product.
#include "hdmm/spatial/types.hpp"

#if defined(__GNUC__)
#define HDMM_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define HDMM_ALWAYS_INLINE inline
#endif

namespace hdmm {

// A 3-vector for the locals of those loops: gcc keeps it in registers, where it leaves Eigen's
// Vector3 temporaries on the stack, and their mixed-width stores and loads then stall
// store-to-load forwarding.
template <class S>
struct Vec3 {
  S x[3];
  HDMM_ALWAYS_INLINE S& operator[](int i) { return x[i]; }
  HDMM_ALWAYS_INLINE const S& operator[](int i) const { return x[i]; }
  HDMM_ALWAYS_INLINE static Vec3 zero() { return {{S(0), S(0), S(0)}}; }
};

}  // namespace hdmm

namespace hdmm::v3 {

template <class S, class A, class B>
HDMM_ALWAYS_INLINE Vec3<S> cross(const A& a, const B& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

// R x.
template <class S, class M, class X>
HDMM_ALWAYS_INLINE Vec3<S> rotate(const M& R, const X& x) {
  return {{R(0, 0) * x[0] + R(0, 1) * x[1] + R(0, 2) * x[2],
           R(1, 0) * x[0] + R(1, 1) * x[1] + R(1, 2) * x[2],
           R(2, 0) * x[0] + R(2, 1) * x[1] + R(2, 2) * x[2]}};
}

// R^T x.
template <class S, class M, class X>
HDMM_ALWAYS_INLINE Vec3<S> rotateT(const M& R, const X& x) {
  return {{R(0, 0) * x[0] + R(1, 0) * x[1] + R(2, 0) * x[2],
           R(0, 1) * x[0] + R(1, 1) * x[1] + R(2, 1) * x[2],
           R(0, 2) * x[0] + R(1, 2) * x[1] + R(2, 2) * x[2]}};
}

}  // namespace hdmm::v3
