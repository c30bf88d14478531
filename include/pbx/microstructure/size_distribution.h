#ifndef pbx_microstructure_size_distribution_h
#define pbx_microstructure_size_distribution_h

#include <pbx/microstructure/random_source.h>

#include <string>
#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * A distribution of grain sizes (equivalent diameters d = sqrt(4 A / pi)
     * of a grain of area A, in m): a mixture of normal modes, truncated to
     * [minimum, maximum]. Each mode has a share of the grain area (volume);
     * the number weights follow from it.
     */
    class SizeDistribution
    {
    public:
      /** One normal mode. */
      struct Mode
      {
        /** Mean diameter (m). */
        double mean;
        /** Standard deviation (m). */
        double sd;
        /** Share of the grain area in this mode (the shares add up to 1). */
        double area_share;
      };

      /**
       * Throws if a mode is not a sensible distribution, if the truncation
       * interval is empty, or if it would reject most samples. @p name is
       * used in messages.
       */
      SizeDistribution(const std::vector<Mode> &modes,
                       const double             minimum,
                       const double             maximum,
                       const std::string       &name);

      /** One diameter (m). */
      double
      sample(RandomSource &random) const;

      /**
       * Diameters (m) drawn one by one until their total area pi d^2 / 4
       * reaches @p area (m^2); the last one is kept only if that brings the
       * total closer to @p area.
       */
      std::vector<double>
      sample_area(RandomSource &random, const double area) const;

      /** Mean diameter of the truncated distribution, by number (m). */
      double
      mean() const
      {
        return truncated_mean;
      }

      /** Standard deviation of the truncated distribution (m). */
      double
      sd() const
      {
        return truncated_sd;
      }

      /** Largest diameter that can be drawn (m). */
      double
      maximum() const
      {
        return upper;
      }

    private:
      std::vector<Mode>   modes;
      std::vector<double> number_weights;
      double              lower, upper;
      double              truncated_mean, truncated_sd;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
