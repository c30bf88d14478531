// The shipped image data/multifaceted_eta_0.82.png is what the project's
// own generator makes: multifaceted grains, seed 2011, volume fraction 0.82
// on a 30 um mesh of a 3 mm square, mean diameter 150 um, SD 40 um, drawn
// at 600 x 600 pixels (5 um). Run with a file name as argument to
// (re)generate it there:
//
//     microstructure_data_image <source>/data/multifaceted_eta_0.82.png
//
// Without argument the image is regenerated in the working directory and
// compared pixel by pixel with the shipped one, and the shipped one is
// read through the "image" type.

#include <pbx/microstructure/gray_image.h>
#include <pbx/microstructure/statistics.h>

#include "microstructure_tools.h"

int
main(int argc, char **argv)
{
  using namespace pbx_tests;
  const double L = 3e-3, h = 3e-5;
  const auto   m = make_microstructure("multifaceted",
                                     {{"Seed", "2011"},
                                        {"Volume fraction", "0.82"},
                                        {"Mean diameter", "1.5e-4"},
                                        {"Diameter SD", "4e-5"},
                                        {"Mesh element size", "3e-5"}},
                                     L);
  if (argc > 1)
    {
      ms::write_phase_png(*m, L, 600, argv[1]);
      std::cout << "wrote " << argv[1] << std::endl;
      return 0;
    }

  std::string shipped = __FILE__;
  shipped             = shipped.substr(0, shipped.rfind("/tests/unit/")) +
            "/data/multifaceted_eta_0.82.png";
  ms::write_phase_png(*m, L, 600, "regenerated.png");
  const auto a = ms::GrayImage::read("regenerated.png");
  const auto b = ms::GrayImage::read(shipped);
  check(a.width == b.width && a.height == b.height && a.pixels == b.pixels,
        "the generator reproduces the shipped image");
  std::remove("regenerated.png");

  const auto image = make_microstructure("image", {{"File", shipped}}, L);
  const auto s     = ms::measure_statistics(*image, L, h);
  check(std::abs(s.volume_fraction - 0.82) <= 0.01,
        "shipped image: volume fraction 0.82 on the mesh");
  check(s.grain_count > 300, "shipped image: many separate grains");
  check(relative_error(s.diameter_mean, 1.5e-4) < 0.05,
        "shipped image: mean diameter near 150 um");
  return exit_code();
}
