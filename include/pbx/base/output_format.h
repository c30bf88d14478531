#ifndef pbx_base_output_format_h
#define pbx_base_output_format_h

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace pbx
{
  /** @p x rounded to @p digits significant digits (for test output). */
  inline double
  rounded(const double x, const int digits)
  {
    if (x == 0 || !std::isfinite(x))
      return x;
    const double scale =
      std::pow(10., digits - 1 - std::floor(std::log10(std::abs(x))));
    return std::round(x * scale) / scale;
  }

  /** A number with the stream's default (6-digit) precision. */
  inline std::string
  format(const double x)
  {
    std::ostringstream s;
    s << x;
    return s.str();
  }

  /** A wall-clock duration for people: "42 s", "3.5 min". */
  inline std::string
  duration(const double seconds)
  {
    std::ostringstream s;
    if (seconds < 120)
      s << std::fixed << std::setprecision(0) << seconds << " s";
    else
      s << std::fixed << std::setprecision(1) << seconds / 60 << " min";
    return s.str();
  }
} // namespace pbx

#endif
