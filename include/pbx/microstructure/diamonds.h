#ifndef pbx_microstructure_diamonds_h
#define pbx_microstructure_diamonds_h

#include <pbx/microstructure/generated_grains.h>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * Diamond grains: squares rotated by 45 degrees, all with the same
     * orientation, with a normal distribution of sizes (the size is the
     * equivalent diameter sqrt(4 A / pi); the side is sqrt(pi) / 2 times
     * that), randomly packed without overlap.
     * Type name "diamonds"; see GeneratedGrains for what all generators share.
     */
    class Diamonds : public GeneratedGrains
    {
    public:
      Diamonds(dealii::ParameterHandler &prm, const double side_length);

      static void
      declare_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Microstructure
} // namespace pbx

#endif
