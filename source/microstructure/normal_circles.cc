#include <pbx/microstructure/normal_circles.h>

#include <algorithm>
#include <cmath>

namespace pbx
{
  namespace Microstructure
  {
    NormalCircles::NormalCircles(dealii::ParameterHandler &prm,
                                 const double              side_length)
      : GeneratedGrains("normal circles",
                        side_length,
                        read_common_parameters(prm))
    {
      const SizeDistribution distribution = read_normal_size(prm);
      generate_packing(GrainPacking::Shape::circle,
                       distribution,
                       M_PI / std::sqrt(12.));
    }

    void
    NormalCircles::declare_parameters(dealii::ParameterHandler &prm)
    {
      declare_common_parameters(prm, 0.69);
      declare_normal_size(prm);
    }

    PBX_REGISTER_MICROSTRUCTURE(
      NormalCircles,
      "normal circles",
      "randomly packed circles with normally distributed diameters")
  } // namespace Microstructure
} // namespace pbx
