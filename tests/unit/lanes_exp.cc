// The exponentials in SIMD lanes (pbx/base/lanes_exp.h) against the
// library's: e^{-x} on -700 <= x <= 700 and (1 - e^{-x})/x on
// 1e-4 <= x <= 0.5 (the ranges the viscoelastic step coefficients use),
// 400,000 points each, spread evenly (e^{-x}) and over the decades
// ((1 - e^{-x})/x), each lane a different point. Prints the largest
// difference in units in the last place; a wrong series term or range
// reduction gives thousands of them or more. Then the special points:
// e^0 = 1 and (1 - e^0)/0 -> 1 exactly, e^{-ln 2} = 1/2 to an ulp.

#include <pbx/base/lanes_exp.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <tests.h>

using pbx::Lanes;
using pbx::n_lanes;
using pbx_tests::check;

namespace
{
  // distance of two finite doubles of the same sign in units in the last
  // place
  long long
  ulps(const double a, const double b)
  {
    std::int64_t ia, ib;
    std::memcpy(&ia, &a, sizeof(a));
    std::memcpy(&ib, &b, sizeof(b));
    return std::llabs(ia - ib);
  }
} // namespace

int
main()
{
  constexpr unsigned int n         = 400000;
  long long              worst_exp = 0, worst_series = 0;
  bool                   finite = true;
  for (unsigned int i = 0; i < n; i += n_lanes)
    {
      Lanes x, y;
      for (unsigned int l = 0; l < n_lanes; ++l)
        {
          // lanes from distant parts of the range
          const double t = double((i + l * (n / n_lanes)) % n) / (n - 1);
          x[l]           = -700. + 1400. * t;
          y[l]           = 1e-4 * std::pow(5000., t);
        }
      const Lanes e = pbx::exp_negative(x);
      const Lanes s = pbx::one_minus_exp_over_x(y);
      for (unsigned int l = 0; l < n_lanes; ++l)
        {
          finite    = finite && std::isfinite(e[l]) && std::isfinite(s[l]);
          worst_exp = std::max(worst_exp, ulps(e[l], std::exp(-x[l])));
          worst_series =
            std::max(worst_series, ulps(s[l], -std::expm1(-y[l]) / y[l]));
        }
    }
  check(finite, "every value finite");
  std::cout << "e^{-x}, -700 <= x <= 700: at most " << worst_exp
            << " ulp from std::exp" << std::endl;
  std::cout << "(1 - e^{-x})/x, 1e-4 <= x <= 0.5: at most " << worst_series
            << " ulp from -std::expm1(-x)/x" << std::endl;
  check(worst_exp <= 2 && worst_series <= 2, "both within 2 ulp");

  const Lanes zero = Lanes{};
  check(pbx::exp_negative(zero)[0] == 1., "e^0 = 1");
  check(pbx::one_minus_exp_over_x(zero)[3] == 1., "(1 - e^{-x})/x = 1 at 0");
  check(ulps(pbx::exp_negative(zero + std::log(2.))[5], 0.5) <= 1,
        "e^{-ln 2} = 1/2");
  return pbx_tests::exit_code();
}
