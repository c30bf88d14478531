#include <pbx/microstructure/multifaceted.h>

#include <algorithm>
#include <cmath>

namespace pbx
{
  namespace Microstructure
  {
    Multifaceted::Multifaceted(dealii::ParameterHandler &prm,
                               const double              side_length)
      : GeneratedGrains("multifaceted",
                        side_length,
                        read_common_parameters(prm))
    {
      const SizeDistribution distribution = read_normal_size(prm);
      generate_cells(distribution);
    }

    void
    Multifaceted::declare_parameters(dealii::ParameterHandler &prm)
    {
      declare_common_parameters(prm, 0.69);
      declare_normal_size(prm);
    }

    PBX_REGISTER_MICROSTRUCTURE(
      Multifaceted,
      "multifaceted",
      "irregular faceted grains: cells of the power diagram of a circle packing")
  } // namespace Microstructure
} // namespace pbx
