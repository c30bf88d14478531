// Bad input stops with a message that says what is wrong and what would
// work: a missing image, a file that is not an image, a corrupt PNG, an
// image of a single gray value (flat, or one pixel), a threshold that makes
// every pixel grain or binder, a bad threshold, an image volume fraction
// neither -1 nor in (0, 1), a volume fraction the shape
// cannot reach, grains too large for the square, a minimum diameter below the
// element size.

#include <pbx/base/parameter_file.h>
#include <pbx/microstructure/gray_image.h>

#include <cctype>
#include <fstream>
#include <vector>

#include "microstructure_tools.h"

namespace
{
  /** Check that creating the microstructure throws with all of @p words
   * in the message. */
  void
  expect_error(const std::string                        &name,
               const std::string                        &type,
               const std::map<std::string, std::string> &settings,
               const std::vector<std::string>           &words)
  {
    std::string message;
    try
      {
        pbx_tests::make_microstructure(type, settings, 3e-3);
      }
    catch (const std::exception &e)
      {
        // deal.II wraps long messages over several lines.
        message = pbx::collapse_white_space(e.what());
      }
    bool all = !message.empty();
    for (const auto &w : words)
      all &= (message.find(w) != std::string::npos);
    pbx_tests::check(all,
                     name,
                     message.empty() ?
                       "no error" :
                       message.substr(message.find("Additional information:")));
  }
  /** A @p size x @p size PNG of gray @p base with every @p every-th pixel
   * @p other. */
  void
  write_gray(const std::string  &name,
             const unsigned int  size,
             const unsigned char base,
             const unsigned int  every,
             const unsigned char other)
  {
    pbx::Microstructure::GrayImage image;
    image.width = image.height = size;
    image.pixels.assign(size * size, base);
    for (unsigned int i = 0; i < image.pixels.size(); i += every)
      image.pixels[i] = other;
    image.write_png(name);
  }
} // namespace

int
main()
{
  expect_error("missing image",
               "image",
               {{"File", "no_such_file.png"}},
               {"Cannot open", "no_such_file.png", "Give a PNG"});

  {
    std::ofstream out("not_an_image.png");
    out << "key,value\nvolume_fraction,0.5\n";
  }
  expect_error("not an image",
               "image",
               {{"File", "not_an_image.png"}},
               {"neither a PNG nor a PGM", "Give a PNG"});

  {
    write_gray("truncated.png", 64, 0, 3, 255);
    std::ifstream     in("truncated.png", std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                            std::istreambuf_iterator<char>());
    in.close();
    std::ofstream out("truncated.png", std::ios::binary);
    out.write(bytes.data(), bytes.size() / 2);
  }
  expect_error("truncated PNG",
               "image",
               {{"File", "truncated.png"}},
               {"Cannot decode the PNG", "truncated or corrupt"});

  {
    std::ofstream out("truncated.pgm", std::ios::binary);
    out << "P5\n100 100\n255\n" << std::string(50, 'x');
  }
  expect_error("truncated PGM",
               "image",
               {{"File", "truncated.pgm"}},
               {"Cannot decode the PGM", "Give a PNG"});

  write_gray("flat_gray.png", 64, 128, 1, 128);
  write_gray("one_pixel.png", 1, 40, 1, 40);
  write_gray("two_grays.png", 64, 60, 2, 100);
  expect_error("flat gray image",
               "image",
               {{"File", "flat_gray.png"}},
               {"single gray value (128 of 255 in all 4096 pixels)"});
  expect_error("one-pixel image",
               "image",
               {{"File", "one_pixel.png"}},
               {"single gray value (40 of 255 in all 1 pixels)"});
  expect_error("threshold above every gray value",
               "image",
               {{"File", "two_grays.png"}, {"Threshold", "0.9"}},
               {"every pixel is binder", "Set Threshold"});
  expect_error("threshold below every gray value",
               "image",
               {{"File", "two_grays.png"}, {"Threshold", "0.1"}},
               {"every pixel is grain", "Set Threshold"});

  expect_error("a volume fraction that is neither -1 nor in (0, 1)",
               "image",
               {{"File", "two_grays.png"}, {"Volume fraction", "-0.5"}},
               {"Volume fraction must lie strictly between 0 and 1, or be -1"});

  expect_error("bad threshold",
               "image",
               {{"File", "truncated.png"}, {"Threshold", "dark"}},
               {"Threshold <dark>", "'auto'"});

  expect_error("circles cannot reach 0.93",
               "normal circles",
               {{"Volume fraction", "0.93"}},
               {"cannot be reached", "Use a lower volume fraction"});

  expect_error("diamonds of equal size jam below 0.9",
               "diamonds",
               {{"Volume fraction", "0.9"},
                {"Diameter SD", "0"},
                {"Mean diameter", "3e-4"}},
               {"jammed", "Use a lower volume fraction"});

  expect_error("grains larger than the domain",
               "normal circles",
               {{"Mean diameter", "4e-3"}, {"Diameter SD", "1e-4"}},
               {"too large", "smaller mean diameter"});

  expect_error("bimodal grains larger than the domain",
               "bimodal circles",
               {{"Coarse mean diameter", "1.5e-3"}},
               {"too large", "larger square"});

  expect_error("minimum diameter below the element size",
               "multifaceted",
               {{"Minimum diameter", "1e-5"}},
               {"not be resolved", "at least the element size"});

  std::remove("not_an_image.png");
  std::remove("truncated.png");
  std::remove("truncated.pgm");
  return pbx_tests::exit_code();
}
