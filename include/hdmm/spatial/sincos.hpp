#pragma once
// sin and cos of one angle at once, inline. glibc's sincos costs about 180 instructions (its
// range checks and slow paths), more than the rest of a revolute joint's transform; joint angles
// are small, so a Cody-Waite reduction by pi/2 and the fdlibm minimax kernels on [-pi/4, pi/4]
// (error below 1 ulp there) do, in about 40. Beyond |x| = 1e5 it falls back to std.
#include <cmath>

#include "hdmm/spatial/vec3.hpp"

namespace hdmm {

HDMM_ALWAYS_INLINE void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x), c = std::cos(x);
    return;
  }
  // n = round(x 2/pi) by the 1.5 2^52 shift (no SSE4.1 round at the baseline ISA); pi/2 in a
  // 33-bit head (n * head is exact) and its tail.
  constexpr double kShift = 0x1.8p52, kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kPio2Hi = 1.57079632673412561417e+00, kPio2Lo = 6.07710050650619224932e-11;
  const double fn = (x * kTwoOverPi + kShift) - kShift;
  const double r = (x - fn * kPio2Hi) - fn * kPio2Lo;
  const double z = r * r;
  const double sr =
      r + z * r *
              (-1.66666666666666324348e-01 +
               z * (8.33333333332248946124e-03 +
                    z * (-1.98412698298579493134e-04 +
                         z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 +
                                                                z * 1.58969099521155010221e-10)))));
  const double cpoly =
      4.16666666666666019037e-02 +
      z * (-1.38888888888741095749e-03 +
           z * (2.48015872894767294178e-05 +
                z * (-2.75573143513906633035e-07 +
                     z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))));
  const double hz = 0.5 * z, w = 1.0 - hz;
  const double cr = w + (((1.0 - w) - hz) + z * z * cpoly);
  const long n = static_cast<long>(fn);
  const bool swap = n & 1;
  const double s0 = swap ? cr : sr, c0 = swap ? sr : cr;
  s = (n & 2) ? -s0 : s0;
  c = ((n + 1) & 2) ? -c0 : c0;
}

HDMM_ALWAYS_INLINE void sinCos(const Dual& x, Dual& s, Dual& c) {
  double sv, cv;
  sinCos(x.value(), sv, cv);
  s = Dual(sv, cv * x.derivatives());
  c = Dual(cv, -sv * x.derivatives());
}

}  // namespace hdmm
