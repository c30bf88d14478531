// Grain statistics on the mesh and the microstructure.csv format, for
// circles whose areas are known, with a grain cut by a side (excluded from
// the diameter statistics) or wrapped across x = 0 / L (included); the
// phase map PNG.

#include <pbx/microstructure/circles.h>
#include <pbx/microstructure/gray_image.h>
#include <pbx/microstructure/statistics.h>

#include <fstream>
#include <map>
#include <sstream>

#include "microstructure_tools.h"

int
main()
{
  using namespace pbx_tests;
  const double                  L = 3e-3, h = 3e-5;
  const std::vector<ms::Circle> circles = {{1e-3, 1e-3, 3e-4},
                                           {2.2e-3, 2e-3, 2e-4},
                                           {0, 2.5e-3, 2.5e-4}};
  const double                  area    = M_PI * (9e-8 + 4e-8 + 6.25e-8);

  for (const bool wrap : {false, true})
    {
      const ms::Circles m(circles, L, wrap);
      const auto        s = ms::measure_statistics(m, L, h, 5e-5);
      std::cout << (wrap ? "wrapped in x:" : "cut by x = 0:") << std::endl;
      const double expected = (wrap ? area : area - M_PI * 6.25e-8 / 2) / L / L;
      check(std::abs(s.volume_fraction - expected) < 0.002,
            "  volume fraction",
            std::to_string(s.volume_fraction) + " vs " +
              std::to_string(expected));
      check(s.grain_count == 3, "  three grains");
      check(s.interior_grain_count == (wrap ? 3u : 2u),
            "  grains in the diameter statistics");
      const std::vector<double> d =
        (wrap ? std::vector<double>{4e-4, 5e-4, 6e-4} :
                std::vector<double>{4e-4, 6e-4});
      bool sizes = (s.diameters.size() == d.size());
      for (unsigned int i = 0; sizes && i < d.size(); ++i)
        sizes = relative_error(s.diameters[i], d[i]) < 0.02;
      check(sizes, "  equivalent diameters within 2 %");
      unsigned int in_histogram = 0;
      for (const auto c : s.histogram)
        in_histogram += c;
      check(in_histogram == s.interior_grain_count,
            "  histogram holds every grain");

      ms::write_statistics_csv(s, "microstructure.csv");
      std::ifstream in("microstructure.csv");
      std::string   line;
      std::getline(in, line);
      check(line == "key,value", "  csv header");
      std::map<std::string, double> values;
      std::vector<std::string>      keys;
      while (std::getline(in, line))
        {
          const auto comma = line.find(',');
          keys.push_back(line.substr(0, comma));
          values[keys.back()] = std::stod(line.substr(comma + 1));
        }
      check(keys.size() >= 4 && keys[0] == "volume_fraction" &&
              keys[1] == "grain_count" && keys[2] == "diameter_mean" &&
              keys[3] == "diameter_sd",
            "  csv starts with the documented keys");
      check(relative_error(values["volume_fraction"], s.volume_fraction) <
                1e-6 &&
              values["grain_count"] == s.grain_count &&
              relative_error(values["diameter_mean"], s.diameter_mean) < 1e-6 &&
              relative_error(values["diameter_sd"], s.diameter_sd) < 1e-6,
            "  csv values");
      bool histogram = values["histogram_bins"] == s.histogram.size();
      for (unsigned int k = 0; histogram && k < s.histogram.size(); ++k)
        {
          const std::string b = "histogram_" + std::to_string(k);
          histogram           = values[b + "_count"] == s.histogram[k] &&
                      std::abs(values[b + "_low"] - k * 5e-5) < 1e-12 &&
                      std::abs(values[b + "_high"] - (k + 1) * 5e-5) < 1e-12;
        }
      check(histogram, "  csv histogram");
      std::remove("microstructure.csv");
    }

  const ms::Circles m(circles, L, false);
  ms::write_phase_png(m, L, 300, "phase.png");
  const auto image = ms::GrayImage::read("phase.png");
  check(image.width == 300 && image.height == 300, "phase PNG size");
  // Row 0 is the top (y = L): (1 mm, 1 mm) is at row 200, column 100.
  check(image(200, 100) == 255 && image(0, 299) == 0,
        "phase PNG: grain white, binder black, top row first");
  std::remove("phase.png");
  return exit_code();
}
