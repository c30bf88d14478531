#ifndef pbx_microstructure_random_source_h
#define pbx_microstructure_random_source_h

#include <cmath>
#include <cstdint>
#include <random>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * Random numbers for the microstructure generators: a std::mt19937_64
     * engine with the transformations to uniform and normal variates written
     * out here (the standard library's distributions are allowed to differ
     * between implementations), so that a seed gives the same microstructure
     * with every compiler.
     */
    class RandomSource
    {
    public:
      explicit RandomSource(const std::uint64_t seed)
        : engine(seed)
      {}

      /** Uniform in [0, 1). */
      double
      uniform()
      {
        return static_cast<double>(engine() >> 11) * 0x1.0p-53;
      }

      /** Uniform in [a, b). */
      double
      uniform(const double a, const double b)
      {
        return a + (b - a) * uniform();
      }

      /** Normal with the given mean and standard deviation (Box-Muller). */
      double
      normal(const double mean, const double sd)
      {
        const double u1 = 1.0 - uniform(); // in (0, 1]
        const double u2 = uniform();
        return mean +
               sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
      }

    private:
      std::mt19937_64 engine;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
