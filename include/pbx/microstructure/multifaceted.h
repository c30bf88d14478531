#ifndef pbx_microstructure_multifaceted_h
#define pbx_microstructure_multifaceted_h

#include <pbx/microstructure/generated_grains.h>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * Irregular multifaceted grains like those of a pressed PBX: the cells
     * of the power (Laguerre) diagram of a random circle packing with the
     * requested size distribution, each shrunk about its centroid by one
     * common factor (so binder layers are thinner between smaller grains).
     * Reaches any volume fraction up to 0.95.
     * Type name "multifaceted"; see GeneratedGrains for what all generators
     * share.
     */
    class Multifaceted : public GeneratedGrains
    {
    public:
      Multifaceted(dealii::ParameterHandler &prm, const double side_length);

      static void
      declare_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Microstructure
} // namespace pbx

#endif
