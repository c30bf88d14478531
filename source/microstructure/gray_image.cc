#include <pbx/microstructure/gray_image.h>

#include <deal.II/base/exceptions.h>

#include <boost/gil.hpp>
#include <boost/gil/extension/io/pnm.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <png.h>

namespace pbx
{
  namespace Microstructure
  {
    namespace
    {
      const std::string what_works =
        " Give a PNG (grayscale or RGB, 8 or 16 bit) or a PGM image, with a "
        "path that is absolute or relative to the working directory.";

      GrayImage
      read_png(const std::string &filename)
      {
        png_image image;
        std::memset(&image, 0, sizeof(image));
        image.version = PNG_IMAGE_VERSION;
        AssertThrow(png_image_begin_read_from_file(&image, filename.c_str()) !=
                      0,
                    dealii::ExcMessage("Cannot decode the PNG image <" +
                                       filename + ">: " + image.message +
                                       ". The file may be truncated or "
                                       "corrupt." +
                                       what_works));
        image.format = PNG_FORMAT_GRAY;
        GrayImage result;
        result.width  = image.width;
        result.height = image.height;
        result.pixels.resize(PNG_IMAGE_SIZE(image));
        const int         ok      = png_image_finish_read(&image,
                                             nullptr,
                                             result.pixels.data(),
                                             0,
                                             nullptr);
        const std::string message = image.message;
        png_image_free(&image);
        AssertThrow(ok != 0,
                    dealii::ExcMessage("Cannot decode the PNG image <" +
                                       filename + ">: " + message +
                                       ". The file may be truncated or "
                                       "corrupt." +
                                       what_works));
        return result;
      }

      GrayImage
      read_pgm(const std::string &filename)
      {
        namespace gil = boost::gil;
        gil::gray8_image_t image;
        try
          {
            // The reader does not notice missing pixel data; a binary
            // (P5) file must hold at least one byte per pixel.
            const auto info =
              gil::read_image_info(filename, gil::pnm_tag())._info;
            if (info._type == gil::pnm_image_type::gray_bin_t::value)
              {
                std::ifstream file(filename, std::ios::binary | std::ios::ate);
                const std::uintmax_t bytes = std::uintmax_t(info._width) *
                                             info._height *
                                             (info._max_value > 255 ? 2 : 1);
                if (static_cast<std::uintmax_t>(file.tellg()) < bytes)
                  throw std::runtime_error("the file holds fewer bytes than " +
                                           std::to_string(info._width) + " x " +
                                           std::to_string(info._height) +
                                           " pixels need");
              }
            gil::read_and_convert_image(filename, image, gil::pnm_tag());
          }
        catch (const std::exception &e)
          {
            AssertThrow(false,
                        dealii::ExcMessage("Cannot decode the PGM image <" +
                                           filename + ">: " + e.what() +
                                           ". The file may be truncated or "
                                           "corrupt." +
                                           what_works));
          }
        GrayImage result;
        result.width  = image.width();
        result.height = image.height();
        result.pixels.resize(std::size_t(result.width) * result.height);
        const auto view = gil::const_view(image);
        for (unsigned int r = 0; r < result.height; ++r)
          for (unsigned int c = 0; c < result.width; ++c)
            result.pixels[std::size_t(r) * result.width + c] =
              gil::at_c<0>(view(c, r));
        return result;
      }
    } // namespace

    GrayImage
    GrayImage::read(const std::string &filename)
    {
      std::ifstream file(filename, std::ios::binary);
      AssertThrow(file.good(),
                  dealii::ExcMessage("Cannot open the image <" + filename +
                                     ">: " + std::strerror(errno) + "." +
                                     what_works));
      unsigned char head[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      file.read(reinterpret_cast<char *>(head), 8);
      const std::streamsize n = file.gcount();
      file.close();

      GrayImage image;
      if (n == 8 && png_sig_cmp(head, 0, 8) == 0)
        image = read_png(filename);
      else if (n >= 2 && head[0] == 'P' && (head[1] == '2' || head[1] == '5'))
        image = read_pgm(filename);
      else
        AssertThrow(false,
                    dealii::ExcMessage(
                      "The file <" + filename +
                      "> is neither a PNG nor a PGM image (it does not start "
                      "with the PNG signature or 'P2'/'P5')." +
                      what_works));
      AssertThrow(image.width > 0 && image.height > 0,
                  dealii::ExcMessage("The image <" + filename +
                                     "> has no pixels." + what_works));
      return image;
    }

    void
    GrayImage::write_png(const std::string &filename) const
    {
      png_image image;
      std::memset(&image, 0, sizeof(image));
      image.version             = PNG_IMAGE_VERSION;
      image.width               = width;
      image.height              = height;
      image.format              = PNG_FORMAT_GRAY;
      const int         ok      = png_image_write_to_file(&image,
                                             filename.c_str(),
                                             0,
                                             pixels.data(),
                                             0,
                                             nullptr);
      const std::string message = image.message;
      png_image_free(&image);
      AssertThrow(ok != 0,
                  dealii::ExcMessage("Cannot write the PNG image <" + filename +
                                     ">: " + message +
                                     ". Check that the folder exists and is "
                                     "writable."));
    }
  } // namespace Microstructure
} // namespace pbx
