#ifndef pbx_microstructure_bimodal_circles_h
#define pbx_microstructure_bimodal_circles_h

#include <pbx/microstructure/generated_grains.h>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * Circular grains with a bimodal distribution of diameters: a coarse and
     * a fine normal mode with a share of the grain area each (the paper's
     * morphology B: means 294 and 98 um, SD 50 and 16 um), randomly packed
     * without overlap.
     * Type name "bimodal circles"; see GeneratedGrains for what all generators
     * share.
     */
    class BimodalCircles : public GeneratedGrains
    {
    public:
      BimodalCircles(dealii::ParameterHandler &prm, const double side_length);

      static void
      declare_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Microstructure
} // namespace pbx

#endif
