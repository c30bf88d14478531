#ifndef pbx_microstructure_normal_circles_h
#define pbx_microstructure_normal_circles_h

#include <pbx/microstructure/generated_grains.h>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * Circular grains with a normal distribution of diameters (truncated at
     * "Minimum diameter" and at mean + 4 SD), randomly packed without
     * overlap up to volume fractions above 0.8.
     * Type name "normal circles"; see GeneratedGrains for what all generators
     * share.
     */
    class NormalCircles : public GeneratedGrains
    {
    public:
      NormalCircles(dealii::ParameterHandler &prm, const double side_length);

      static void
      declare_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Microstructure
} // namespace pbx

#endif
