// Image input: a generated phase map written as PNG and read back gives
// the same phases; gray and RGB PNGs and PGMs with given and automatic
// (Otsu) thresholds; erosion and dilation move the volume fraction
// monotonically to the target, with nested grain sets.

#include <pbx/microstructure/gray_image.h>
#include <pbx/microstructure/image.h>
#include <pbx/microstructure/statistics.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <png.h>

#include "microstructure_tools.h"

namespace
{
  /** A pattern: grain inside two disks. */
  bool
  pattern(const double x, const double y)
  {
    return std::hypot(x - 0.3, y - 0.4) < 0.2 ||
           std::hypot(x - 0.7, y - 0.7) < 0.15;
  }

  /** Pixel centres of an n x n image where @p m disagrees with pattern(). */
  unsigned int
  pixels_off_pattern(const pbx::Microstructure::Microstructure &m,
                     const unsigned int                         n)
  {
    unsigned int wrong = 0;
    for (unsigned int r = 0; r < n; ++r)
      for (unsigned int c = 0; c < n; ++c)
        {
          const double x = (c + 0.5) / n, y = 1 - (r + 0.5) / n;
          wrong +=
            ((m.phase_at(x, y) == pbx::Microstructure::grain) != pattern(x, y));
        }
    return wrong;
  }
} // namespace

int
main()
{
  using namespace pbx_tests;
  const double L = 3e-3, h = 3e-5;

  // Round trip.
  {
    const auto original =
      make_microstructure("multifaceted", {{"Seed", "7"}}, L);
    const unsigned int pixels = 600;
    ms::write_phase_png(*original, L, pixels, "round_trip.png");
    const auto back =
      make_microstructure("image", {{"File", "round_trip.png"}}, L);
    unsigned int mismatches = 0;
    for (unsigned int r = 0; r < pixels; ++r)
      for (unsigned int c = 0; c < pixels; ++c)
        {
          const double x = (c + 0.5) * L / pixels;
          const double y = L - (r + 0.5) * L / pixels;
          mismatches += (original->phase_at(x, y) != back->phase_at(x, y));
        }
    check(mismatches == 0, "round trip: same phase at every pixel");
    const ms::MeshSamples mesh(L, h);
    check(std::abs(mesh.volume_fraction(*original) -
                   mesh.volume_fraction(*back)) < 0.005,
          "round trip: same volume fraction on the mesh");
    const auto a = ms::measure_statistics(*original, L, h);
    const auto b = ms::measure_statistics(*back, L, h);
    check(a.grain_count == b.grain_count,
          "round trip: same number of grains",
          std::to_string(a.grain_count) + " vs " +
            std::to_string(b.grain_count));
    check(relative_error(a.diameter_mean, b.diameter_mean) < 0.01,
          "round trip: same mean diameter");

    // Erosion and dilation to a sequence of targets.
    std::vector<std::vector<bool>> sets;
    double                         previous = 0;
    bool                           within = true, increasing = true;
    for (const double eta : {0.42, 0.55, 0.64, 0.69, 0.77, 0.82})
      {
        const auto m =
          make_microstructure("image",
                              {{"File", "round_trip.png"},
                               {"Volume fraction", std::to_string(eta)}},
                              L);
        const double measured = mesh.volume_fraction(*m);
        within &= std::abs(measured - eta) <= 0.01;
        increasing &= measured > previous;
        previous = measured;
        std::vector<bool> set;
        for (const auto &p : mesh.points())
          set.push_back(m->phase_at(p[0], p[1]) == ms::grain);
        sets.push_back(set);
      }
    bool nested = true;
    for (unsigned int k = 1; k < sets.size(); ++k)
      for (std::size_t i = 0; i < sets[k].size(); ++i)
        nested &= (!sets[k - 1][i] || sets[k][i]);
    check(within, "erosion/dilation: within 0.01 of each target");
    check(increasing, "erosion/dilation: volume fraction increases");
    check(nested, "erosion/dilation: each grain set contains the previous");
    std::remove("round_trip.png");
  }

  // Gray PNG with noise, dark grains, automatic threshold.
  const unsigned int n = 200;
  {
    ms::GrayImage image;
    image.width = image.height = n;
    image.pixels.resize(n * n);
    unsigned int state = 1;
    for (unsigned int r = 0; r < n; ++r)
      for (unsigned int c = 0; c < n; ++c)
        {
          state                   = state * 1103515245u + 12345u;
          const int  noise        = static_cast<int>((state >> 16) % 41) - 20;
          const bool g            = pattern((c + 0.5) / n, 1 - (r + 0.5) / n);
          image.pixels[r * n + c] = (g ? 60 : 190) + noise;
        }
    image.write_png("gray.png");
    const auto m =
      make_microstructure("image",
                          {{"File", "gray.png"}, {"Grain side", "dark"}},
                          1.0);
    const unsigned int wrong = pixels_off_pattern(*m, n);
    check(wrong == 0, "noisy gray PNG, dark grain, Otsu threshold");
    const int t = ms::Image::otsu_threshold(image);
    check(t > 80 && t < 170, "Otsu threshold between the two gray levels");
    const auto s = ms::measure_statistics(*m, 1.0, 0.01);
    check(s.grain_count == 2, "two grains labelled");
    std::remove("gray.png");
  }

  // RGB PNG (written with libpng directly), bright grains, given threshold.
  {
    std::vector<unsigned char> rgb(3 * n * n);
    for (unsigned int r = 0; r < n; ++r)
      for (unsigned int c = 0; c < n; ++c)
        {
          const bool     g = pattern((c + 0.5) / n, 1 - (r + 0.5) / n);
          unsigned char *p = &rgb[3 * (r * n + c)];
          p[0]             = g ? 230 : 30;
          p[1]             = g ? 200 : 60;
          p[2]             = g ? 120 : 90;
        }
    png_image image;
    std::memset(&image, 0, sizeof(image));
    image.version = PNG_IMAGE_VERSION;
    image.width   = n;
    image.height  = n;
    image.format  = PNG_FORMAT_RGB;
    png_image_write_to_file(&image, "rgb.png", 0, rgb.data(), 0, nullptr);
    const auto m =
      make_microstructure("image",
                          {{"File", "rgb.png"}, {"Threshold", "0.5"}},
                          1.0);
    const unsigned int wrong = pixels_off_pattern(*m, n);
    check(wrong == 0, "RGB PNG, bright grain, threshold 0.5");
    std::remove("rgb.png");
  }

  // Binary PGM.
  {
    std::ofstream out("image.pgm", std::ios::binary);
    out << "P5\n# test\n" << n << " " << n << "\n255\n";
    for (unsigned int r = 0; r < n; ++r)
      for (unsigned int c = 0; c < n; ++c)
        out.put(pattern((c + 0.5) / n, 1 - (r + 0.5) / n) ? char(250) :
                                                            char(10));
    out.close();
    const auto m = make_microstructure("image", {{"File", "image.pgm"}}, 1.0);
    const unsigned int wrong = pixels_off_pattern(*m, n);
    check(wrong == 0, "binary PGM, automatic threshold");
    std::remove("image.pgm");
  }
  return exit_code();
}
