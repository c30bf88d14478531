#ifndef pbx_microstructure_image_h
#define pbx_microstructure_image_h

#include <pbx/microstructure/gray_image.h>
#include <pbx/microstructure/microstructure.h>

#include <string>
#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * A microstructure from a picture (type name "image"): a PNG (gray,
     * RGB, with or without alpha, 8 or 16 bit) or PGM image stretched over
     * the square, top row at y = L. Pixels on the grain side of a gray-value
     * threshold (given, or chosen by Otsu's method) are grain.
     *
     * Optionally the grain volume fraction is changed to a target by
     * morphological dilation or erosion of the grain pixels with a disk
     * (Euclidean distance transform of the pixels, interpolated between
     * pixel centres, so every radius is available): the radius is chosen so
     * that the fraction measured on the crossed mesh of element size "Mesh
     * element size" equals the target to within the resolution of image and
     * mesh. Distinct grains are the 4-connected components of the grain pixels.
     */
    class Image : public Microstructure
    {
    public:
      Image(dealii::ParameterHandler &prm, const double side_length);

      /**
       * From an image in memory. @p threshold: fraction of the gray range
       * in [0, 1], or negative for Otsu's method. @p target_volume_fraction:
       * negative to keep the image's own fraction.
       */
      Image(const GrayImage   &image,
            const double       side_length,
            const double       threshold,
            const bool         grain_is_bright,
            const double       target_volume_fraction,
            const double       element_size,
            const std::string &name = "image");

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      std::string
      description() const override;

      Phase
      phase_at(const double x, const double y) const override;

      int
      grain_at(const double x, const double y) const override;

      Request
      request() const override;

      /** Threshold of Otsu's method for @p image: pixels above it form one
       * class (a gray value 0..255). */
      static unsigned int
      otsu_threshold(const GrayImage &image);

      /** Gray value (0..255) used as threshold. */
      double
      get_threshold() const
      {
        return threshold_value;
      }

      /** Dilation (positive) or erosion (negative) radius applied (m). */
      double
      get_morphology_radius() const
      {
        return radius;
      }

      /** Grain area fraction of the pixels. */
      double
      pixel_volume_fraction() const;

    private:
      void
      build(const GrayImage &image,
            const double     threshold,
            const bool       grain_is_bright,
            const double     target_volume_fraction,
            const double     element_size);

      /** Signed distance level interpolated at (x, y) (m). */
      double
      interpolated_level(const double x, const double y) const;

      /** Pixel index of the point (x, y) (m). */
      std::size_t
      pixel_of(const double x, const double y) const;

      std::string               name;
      double                    side_length;
      unsigned int              width = 0, height = 0;
      std::vector<std::uint8_t> is_grain;
      std::vector<int>          labels;
      /** Signed distance to the original grain boundary at the pixel
       * centres (m), only when a target volume fraction is given. */
      std::vector<double> level;
      unsigned int        n_labels          = 0;
      double              threshold_value   = 0;
      bool                automatic         = false;
      bool                bright            = true;
      double              target            = -1;
      double              radius            = 0;
      double              original_fraction = 0;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
