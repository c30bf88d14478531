#ifndef pbx_microstructure_statistics_h
#define pbx_microstructure_statistics_h

#include <pbx/microstructure/microstructure.h>

#include <ostream>
#include <string>
#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * Grain statistics of a microstructure as the solver's mesh sees it:
     * every triangle of the crossed-triangle mesh (element size h) takes the
     * phase and grain label at its centroid (see MeshSamples).
     *
     * Grain areas are the areas of the triangles carrying a label; the
     * equivalent diameter of a grain of area A is sqrt(4 A / pi). Grains cut
     * by a side of the square (they touch one side but not the opposite
     * one with the same label, i.e. they do not wrap around) have lost part
     * of their area, so the diameter statistics and the histogram use only
     * the other grains ("interior" grains); all grains are counted in
     * grain_count.
     */
    struct Statistics
    {
      /** Side of the square and element size (m). */
      double side_length  = 0;
      double element_size = 0;
      /** Grain area fraction on the mesh. */
      double volume_fraction = 0;
      /** Number of distinct grain labels on the mesh. */
      unsigned int grain_count = 0;
      /** Number of grains not cut by the sides. */
      unsigned int interior_grain_count = 0;
      /** Mean and SD of the equivalent diameter of interior grains (m). */
      double diameter_mean = 0;
      double diameter_sd   = 0;
      /** Equivalent diameters of the interior grains (m), ascending. */
      std::vector<double> diameters;
      /** Histogram of the interior grains' equivalent diameters: bin k
       * spans [k w, (k + 1) w) with w = histogram_bin_width (m). */
      double                    histogram_bin_width = 0;
      std::vector<unsigned int> histogram;
      /** What was requested. */
      Request request;
    };

    /**
     * Measure @p m on the crossed mesh of the square of side @p side_length
     * with element size @p element_size (m). @p bin_width: width of the
     * histogram bins (m); 0 picks a width of 2 h, widened to give at most
     * 40 bins.
     */
    Statistics
    measure_statistics(const Microstructure &m,
                       const double          side_length,
                       const double          element_size,
                       const double          bin_width = 0);

    /**
     * Write @p s as `microstructure.csv`: one header line `key,value`, then
     * rows in SI units:
     *
     *     volume_fraction,<grain area fraction on the mesh>
     *     grain_count,<number of grains>
     *     diameter_mean,<m>            (interior grains, see Statistics)
     *     diameter_sd,<m>
     *     interior_grain_count,<number of grains in the diameter statistics>
     *     side_length,<m>
     *     element_size,<m>
     *     requested_volume_fraction,<value or nan>
     *     requested_diameter_mean,<m or nan>
     *     requested_diameter_sd,<m or nan>
     *     histogram_bin_width,<m>
     *     histogram_bins,<number of bins B>
     *     histogram_<k>_low,<m>        for k = 0 .. B-1: bin k is [low, high)
     *     histogram_<k>_high,<m>
     *     histogram_<k>_count,<number of interior grains in bin k>
     *
     * Throws if the file cannot be written.
     */
    void
    write_statistics_csv(const Statistics &s, const std::string &filename);

    /** Print the measured statistics next to the requested ones. */
    void
    print_statistics(const Statistics &s, std::ostream &out);

    /**
     * Write the phase map of @p m on the square of side @p side_length (m)
     * as an 8-bit grayscale PNG of @p pixels x @p pixels: pixel (row r,
     * column c) shows the phase at its centre ((c + 1/2) L / pixels,
     * L - (r + 1/2) L / pixels), grain 255 (white), binder 0 (black). Read
     * back by the "image" type with its defaults, it gives the same phases
     * at the pixel centres.
     */
    void
    write_phase_png(const Microstructure &m,
                    const double          side_length,
                    const unsigned int    pixels,
                    const std::string    &filename);
  } // namespace Microstructure
} // namespace pbx

#endif
