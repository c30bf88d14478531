#ifndef pbx_microstructure_gray_image_h
#define pbx_microstructure_gray_image_h

#include <cstdint>
#include <string>
#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * An 8-bit grayscale image, row 0 at the top, with reading (PNG through
     * libpng: gray, gray + alpha, RGB, RGBA, palette, 1 to 16 bits, all
     * converted to 8-bit gray; binary or ASCII PGM through Boost.GIL) and
     * writing (PNG).
     */
    struct GrayImage
    {
      unsigned int              width  = 0;
      unsigned int              height = 0;
      std::vector<std::uint8_t> pixels;

      std::uint8_t
      operator()(const unsigned int row, const unsigned int column) const
      {
        return pixels[std::size_t(row) * width + column];
      }

      /**
       * Read @p filename (PNG or PGM, recognised by its first bytes). Throws
       * with a message saying what is wrong if the file is missing,
       * unreadable, not an image, or corrupt.
       */
      static GrayImage
      read(const std::string &filename);

      /** Write as an 8-bit grayscale PNG. Throws if that fails. */
      void
      write_png(const std::string &filename) const;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
