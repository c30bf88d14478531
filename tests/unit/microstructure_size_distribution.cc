// Measured grain sizes follow the requested distribution: on a 6 mm square
// (about a thousand grains) the mean equivalent diameter measured on the
// 30 um mesh is within 5 % and the SD within 15 % of the requested ones for
// the normal generators, and the bimodal generator shows both modes.

#include <pbx/microstructure/statistics.h>

#include "microstructure_tools.h"

int
main()
{
  using namespace pbx_tests;
  const double L = 6e-3, h = 3e-5;

  for (const std::string type : {"normal circles", "diamonds", "multifaceted"})
    {
      const auto m = make_microstructure(type,
                                         {{"Volume fraction", "0.6"},
                                          {"Mean diameter", "1.5e-4"},
                                          {"Diameter SD", "4e-5"},
                                          {"Seed", "11"}},
                                         L);
      const auto s = ms::measure_statistics(*m, L, h);
      std::cout << type << ":" << std::endl;
      check(s.interior_grain_count > 500, "  large sample");
      check(relative_error(s.diameter_mean, s.request.diameter_mean) <= 0.05,
            "  mean within 5 %",
            std::to_string(s.diameter_mean) + " vs " +
              std::to_string(s.request.diameter_mean));
      check(relative_error(s.diameter_sd, s.request.diameter_sd) <= 0.15,
            "  SD within 15 %",
            std::to_string(s.diameter_sd) + " vs " +
              std::to_string(s.request.diameter_sd));
      check(s.diameters.front() >= 0.9 * 6e-5,
            "  no grain below the minimum diameter");
    }

  // Bimodal (the paper's B): count grains per 20 um bin.
  const auto m =
    make_microstructure("bimodal circles",
                        {{"Volume fraction", "0.69"}, {"Seed", "11"}},
                        L);
  const auto s         = ms::measure_statistics(*m, L, h, 2e-5);
  const auto count_max = [&s](const double low, const double high) {
    unsigned int c = 0;
    for (unsigned int k = 0; k < s.histogram.size(); ++k)
      if (k * s.histogram_bin_width >= low &&
          (k + 1) * s.histogram_bin_width <= high)
        c = std::max(c, s.histogram[k]);
    return c;
  };
  const auto count_min = [&s](const double low, const double high) {
    unsigned int c = ~0u;
    for (unsigned int k = 0; k < s.histogram.size(); ++k)
      if (k * s.histogram_bin_width >= low &&
          (k + 1) * s.histogram_bin_width <= high)
        c = std::min(c, s.histogram[k]);
    return c;
  };
  const unsigned int fine   = count_max(6e-5, 1.4e-4);
  const unsigned int valley = count_min(1.6e-4, 2.2e-4);
  const unsigned int coarse = count_max(2.4e-4, 3.6e-4);
  std::cout << "bimodal circles:" << std::endl;
  check(fine > 4 * valley + 10, "  fine mode stands out of the valley");
  check(coarse > 4 * valley + 5, "  coarse mode stands out of the valley");
  // Mean of each mode from the grains on either side of the valley.
  double       sum_f = 0, sum_c = 0;
  unsigned int n_f = 0, n_c = 0;
  for (const double d : s.diameters)
    if (d < 1.9e-4)
      {
        sum_f += d;
        ++n_f;
      }
    else
      {
        sum_c += d;
        ++n_c;
      }
  check(relative_error(sum_f / n_f, 9.8e-5) <= 0.05,
        "  fine mean near 98 um",
        std::to_string(sum_f / n_f));
  check(relative_error(sum_c / n_c, 2.94e-4) <= 0.05,
        "  coarse mean near 294 um",
        std::to_string(sum_c / n_c));
  return exit_code();
}
