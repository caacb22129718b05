// SPDX-License-Identifier: GPL-2.0-only
// icecspm: f^n for a run of bases at once, f^n = exp(n ln f), in a loop compilers vectorise.
//
// The Gray-Monaghan artificial stress needs f_ij^n per pair, f_ij = W(r_ij)/W(dx), with the
// non-integer n = 2.55 of the paper's Table 1; a libm pow per pair was 14% of the level-ice run
// (docs/performance.md). Here ln and exp are our own, written without branches, calls or table
// look-ups so that a loop over the contiguous run of a neighbour cache becomes SIMD code:
//
//  ln f:  f = 2^e m with m in [1/sqrt 2, sqrt 2) (exponent and mantissa from the bits),
//         ln m = 2 atanh(s) = 2 (s + s^3/3 + ... + s^21/21), s = (m - 1)/(m + 1), |s| < 0.1716
//         (the first omitted term is below 1e-18 of the sum), ln f = e ln2 + ln m with ln 2
//         split in a high part (e ln2_hi exact) and a low part.
//  exp y: y = k ln2 + t, k = nearest integer to y/ln2 (the 1.5 * 2^52 rounding trick), |t| <=
//         ln2/2 after the same split; exp t by its Taylor series to t^13/13! (the first omitted
//         term is below 5e-18), then times 2^k built from the exponent bits.
//
// Accuracy: ln f and exp y to 2 ulp; the relative error of f^n is within (3 + 2|n ln f|) ulp
// (the unit test's bound): a few ulp where f^n matters (measured 4.3 ulp at n = 2.55 for f in
// [0.2, 2.5]), growing to ~4e-14 only where f^n is below 1e-40.
// Range: f >= DBL_MIN (2.2e-308), smaller f (0, subnormals) give 0; results below e^-708
// (3.3e-308) saturate at that value and results above e^709 (8.2e307) at that one. n > 0.
// Header-only, no LAMMPS dependency; unit-tested against std::pow (tests/cpp/test_vector_power.cpp).

#ifndef ICECSPM_VECTOR_POWER_H
#define ICECSPM_VECTOR_POWER_H

#include <cstdint>
#include <cstring>
#include <limits>

namespace icecspm {

namespace vector_power_detail {

inline std::uint64_t bits_of(double x)
{
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

inline double double_of(std::uint64_t b)
{
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

constexpr double kLn2High = 0x1.62e42feep-1;    // 32 significant bits: k ln2_hi is exact
constexpr double kLn2Low = 0x1.a39ef35793c76p-33;    // ln 2 - kLn2High
constexpr double kInvLn2 = 0x1.71547652b82fep0;
constexpr std::uint64_t kInvSqrt2Bits = 0x3fe6a09e667f3bcdULL;    // bits of 1/sqrt 2
constexpr double kRoundingShift = 0x1.8p52;    // adding it rounds |x| < 2^51 to an integer
constexpr std::uint64_t kExponentOne = 0x3ff0000000000000ULL;
constexpr std::uint64_t kMantissaMask = 0x000fffffffffffffULL;
constexpr std::uint64_t kTwoPow52Bits = 0x4330000000000000ULL;    // bits of 2^52
constexpr double kSmallestNormal = std::numeric_limits<double>::min();
constexpr double kExpLowest = -708.0;    // f^n saturates below exp of it
constexpr double kExpHighest = 709.0;    // and above exp of this

}    // namespace vector_power_detail

// natural logarithm of a normal positive f; for 0 and subnormal f it returns a finite value
// (callers discard it). f = 2^e m with m in [1/sqrt 2, sqrt 2): adding the bits of
// 1 - (bits of 1/sqrt 2) carries into the exponent exactly when the mantissa of f is at least
// sqrt 2 (integer operations only, no select the compiler could turn into a branch)
inline double log_of_normal(double f)
{
  using namespace vector_power_detail;
  const std::uint64_t shifted = bits_of(f) + (kExponentOne - kInvSqrt2Bits);
  // e as a double without an int conversion: 2^52 + (biased exponent) - 2^52 - 1023
  const double e = double_of(kTwoPow52Bits | (shifted >> 52)) - (0x1p52 + 1023.0);
  const double m = double_of((shifted & kMantissaMask) + kInvSqrt2Bits);
  const double s = (m - 1.0) / (m + 1.0);    // m - 1 is exact
  const double s2 = s * s;
  double series = 1.0 / 21.0;
  series = series * s2 + 1.0 / 19.0;
  series = series * s2 + 1.0 / 17.0;
  series = series * s2 + 1.0 / 15.0;
  series = series * s2 + 1.0 / 13.0;
  series = series * s2 + 1.0 / 11.0;
  series = series * s2 + 1.0 / 9.0;
  series = series * s2 + 1.0 / 7.0;
  series = series * s2 + 1.0 / 5.0;
  series = series * s2 + 1.0 / 3.0;
  const double log_m = 2.0 * s + 2.0 * s * s2 * series;
  return e * kLn2High + (e * kLn2Low + log_m);
}

// exp y for y in [-708, 709] (callers keep y in that range, up to rounding)
inline double exp_in_range(double y)
{
  using namespace vector_power_detail;
  const double shifted = y * kInvLn2 + kRoundingShift;
  const double k = shifted - kRoundingShift;    // nearest integer to y / ln 2, |k| <= 1022
  const double t = (y - k * kLn2High) - k * kLn2Low;
  double p = 1.0 / 6227020800.0;    // 1/13!
  p = p * t + 1.0 / 479001600.0;
  p = p * t + 1.0 / 39916800.0;
  p = p * t + 1.0 / 3628800.0;
  p = p * t + 1.0 / 362880.0;
  p = p * t + 1.0 / 40320.0;
  p = p * t + 1.0 / 5040.0;
  p = p * t + 1.0 / 720.0;
  p = p * t + 1.0 / 120.0;
  p = p * t + 1.0 / 24.0;
  p = p * t + 1.0 / 6.0;
  p = p * t + 0.5;
  p = p * t + 1.0;
  p = p * t + 1.0;
  // 2^k from the exponent bits: the low bits of `shifted` hold k (two's complement)
  const std::uint64_t k_plus_bias = bits_of(shifted) - bits_of(kRoundingShift) + 1023;
  return p * double_of(k_plus_bias << 52);
}

// Bounds on ln f that keep n ln f in the range of exp_in_range: (-708/n, 709/n). They are
// run-time values on purpose: a clamp to compile-time constants lets the compiler fold exp of
// the bound and branch to it, which stops vectorisation.
struct PowerBounds {
  double log_lowest;
  double log_highest;
  explicit PowerBounds(double n) :
      log_lowest(vector_power_detail::kExpLowest / n), log_highest(vector_power_detail::kExpHighest / n)
  {
  }
};

// f^n for f >= 0 and n > 0 (the range and accuracy of the header comment)
inline double power_of_nonnegative(double f, double n, const PowerBounds &bounds)
{
  const double log_f = log_of_normal(f);
  const double clamped = log_f < bounds.log_lowest ? bounds.log_lowest
                                                   : (log_f > bounds.log_highest ? bounds.log_highest : log_f);
  const double zero_below_normal = f >= vector_power_detail::kSmallestNormal ? 1.0 : 0.0;
  return exp_in_range(n * clamped) * zero_below_normal;
}

inline double power_of_nonnegative(double f, double n)
{
  return power_of_nonnegative(f, n, PowerBounds(n));
}

// Where the CPU has 512-bit vectors, the loop below is worth running on them (measured: its
// share of the level-ice run 8.7% -> 6.3%, the run 2.7% faster), though not the pair loops (the whole plugin built
// for 512-bit vectors ran no faster), so the width is asked for this function alone (not
// inlined: GCC drops the width of a function inlined into a caller without it).
#if defined(__GNUC__) && !defined(__clang__)
#define ICECSPM_WIDE_VECTORS __attribute__((target("prefer-vector-width=512"), noinline))
#elif defined(__clang__)
#define ICECSPM_WIDE_VECTORS __attribute__((min_vector_width(512), noinline))
#else
#define ICECSPM_WIDE_VECTORS
#endif

// out[k] = (scale base[k])^n for k < count (scale base[k] >= 0, n > 0); the loop vectorises
ICECSPM_WIDE_VECTORS inline void scaled_powers(int count, const double *__restrict base,
                                               double scale, double n, double *__restrict out)
{
  const PowerBounds bounds(n);
  for (int k = 0; k < count; k++) out[k] = power_of_nonnegative(scale * base[k], n, bounds);
}

}    // namespace icecspm

#endif
