#include <pbx/microstructure/diamonds.h>

#include <algorithm>
#include <cmath>

namespace pbx
{
  namespace Microstructure
  {
    Diamonds::Diamonds(dealii::ParameterHandler &prm, const double side_length)
      : GeneratedGrains("diamonds", side_length, read_common_parameters(prm))
    {
      const SizeDistribution distribution = read_normal_size(prm);
      generate_packing(GrainPacking::Shape::diamond, distribution, 1.0);
    }

    void
    Diamonds::declare_parameters(dealii::ParameterHandler &prm)
    {
      declare_common_parameters(prm, 0.69);
      declare_normal_size(prm);
    }

    PBX_REGISTER_MICROSTRUCTURE(
      Diamonds,
      "diamonds",
      "squares rotated by 45 degrees with normally distributed sizes")
  } // namespace Microstructure
} // namespace pbx
