#ifndef pbx_tests_h
#define pbx_tests_h

// Helpers shared by the unit tests. A unit test prints what it checked to
// stdout (compared with numdiff against <name>.output by the deal.II test
// harness) and returns non-zero when a check fails, so it fails on its own
// as well as on a changed number.

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace pbx_tests
{
  inline int &
  n_failures()
  {
    static int n = 0;
    return n;
  }

  /** The bytes of the file @p name ("" if it cannot be read). */
  inline std::string
  text_of(const std::string &name)
  {
    std::ifstream      in(name, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /** Print "name: OK" or "name: FAILED (...)"; count the failures. */
  inline void
  check(const bool         condition,
        const std::string &name,
        const std::string &detail = "")
  {
    std::cout << name << ": " << (condition ? "OK" : "FAILED");
    if (!condition)
      {
        ++n_failures();
        if (!detail.empty())
          std::cout << " (" << detail << ")";
      }
    std::cout << std::endl;
  }

  /** Relative difference |a - b| / max(|b|, tiny). */
  inline double
  relative_error(const double a, const double b)
  {
    return std::abs(a - b) / std::max(std::abs(b), 1e-300);
  }

  /** Whether @p a and @p b are the same double to the bit. */
  inline bool
  same_bits(const double a, const double b)
  {
    return std::memcmp(&a, &b, sizeof(double)) == 0;
  }

  /** Round @p x to @p digits significant digits for printing. */
  inline double
  rounded(const double x, const int digits = 6)
  {
    if (x == 0 || !std::isfinite(x))
      return x;
    const double scale =
      std::pow(10., digits - 1 - std::floor(std::log10(std::abs(x))));
    return std::round(x * scale) / scale;
  }

  /** Exit code of a test: 0 if every check passed. */
  inline int
  exit_code()
  {
    std::cout << (n_failures() == 0 ? "all checks passed" : "checks FAILED")
              << std::endl;
    return n_failures() == 0 ? 0 : 1;
  }
} // namespace pbx_tests

#endif
