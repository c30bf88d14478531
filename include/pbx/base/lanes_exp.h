#ifndef pbx_base_lanes_exp_h
#define pbx_base_lanes_exp_h

#include <pbx/base/lanes.h>

#include <array>

namespace pbx
{
  /**
   * Exponentials in SIMD lanes, for the viscoelastic law's step
   * coefficients, which with the scalar library calls took about 15 % of
   * the step late in a run (doc/benchmark.md). Both are polynomials evaluated
   * by Horner's rule in plain IEEE multiplications and additions; their error
   * against the library's std::exp and std::expm1 is at most 2 units in
   * the last place over the ranges below (unit/lanes_exp measures it on a
   * dense sample), so the results they feed agree with those of the
   * library calls to round-off, not to the bit.
   */
  namespace lanes_exp
  {
    /** Terms of the series below: 0.5^16 / 17! < 1e-19 of the sum. */
    constexpr unsigned int series_terms = 17;

    /** Terms of e^r for |r| <= ln(2)/2: 0.347^14 / 14! < 5e-18. */
    constexpr unsigned int exp_terms = 14;

    /** (-1)^k / (k + shift)!, k < N, at compile time (the factorials are
     * exact: 17! < 2^53). */
    template <unsigned int N>
    constexpr std::array<double, N>
    alternating_inverse_factorials(const unsigned int shift)
    {
      std::array<double, N> c{};
      double                factorial = 1;
      for (unsigned int j = 2; j <= shift; ++j)
        factorial *= j;
      for (unsigned int k = 0; k < N; ++k)
        {
          if (k + shift > 1)
            factorial *= k + shift;
          c[k] = (k % 2 == 0 ? 1. : -1.) / factorial;
        }
      return c;
    }

    /** c_k = (-1)^k / (k + 1)! of the series of (1 - e^{-x})/x */
    constexpr std::array<double, series_terms> series_coefficients =
      alternating_inverse_factorials<series_terms>(1);

    /** c_k = (-1)^k / k! of the series of e^{-r} */
    constexpr std::array<double, exp_terms> exp_coefficients =
      alternating_inverse_factorials<exp_terms>(0);
  } // namespace lanes_exp

  /**
   * (1 - e^{-x}) / x for 0 <= x <= 0.5, by its series
   * sum_k (-x)^k / (k + 1)!, without the cancellation of 1 - e^{-x}.
   */
  inline Lanes
  one_minus_exp_over_x(const Lanes x)
  {
    // Horner from the highest term
    const auto &c   = lanes_exp::series_coefficients;
    Lanes       sum = Lanes{} + c[lanes_exp::series_terms - 1];
    for (unsigned int k = lanes_exp::series_terms - 1; k-- > 0;)
      sum = c[k] + x * sum;
    return sum;
  }

  /**
   * e^{-x} for -700 <= x <= 700: x = n ln 2 + r with |r| <= ln(2)/2 (ln 2
   * split into a high part whose products with n are exact and a low part;
   * |n| <= 1010 < 2^21), e^{-r} by its Taylor series, times 2^{-n} set in
   * the exponent bits.
   */
  inline Lanes
  exp_negative(const Lanes x)
  {
    // ln 2 = ln2_high + ln2_low, the last 21 bits of ln2_high zero
    constexpr double ln2_high = 0x1.62e42fee00000p-1;
    constexpr double ln2_low  = 0x1.a39ef35793c76p-33;
    constexpr double log2_e   = 1.4426950408889634074;
    // n = round(x / ln 2), by adding and subtracting 1.5 2^52
    constexpr double shifter = 0x1.8p52;
    const Lanes      n       = (x * log2_e + shifter) - shifter;
    const Lanes      r       = (x - n * ln2_high) - n * ln2_low;
    // e^{-r} = sum_k (-r)^k / k!, Horner from the highest term
    const auto &c   = lanes_exp::exp_coefficients;
    Lanes       sum = Lanes{} + c[lanes_exp::exp_terms - 1];
    for (unsigned int k = lanes_exp::exp_terms - 1; k-- > 0;)
      sum = c[k] + r * sum;
    // 2^{-n}: the biased exponent 1023 - n in bits 52-62
    const LaneIndices exponent =
      (LaneIndices{} + 1023 - __builtin_convertvector(n, LaneIndices)) << 52;
    Lanes scale;
    std::memcpy(&scale, &exponent, sizeof(scale));
    return sum * scale;
  }
} // namespace pbx

#endif
