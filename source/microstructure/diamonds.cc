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
      const SizeDistribution distribution = SizeDistribution(
        {{prm.get_double("Mean diameter"), prm.get_double("Diameter SD"), 1.0}},
        options.minimum_diameter,
        prm.get_double("Mean diameter") + 4 * prm.get_double("Diameter SD"),
        "Microstructure/" + name);
      generate_packing(GrainPacking::Shape::diamond, distribution, 1.0);
    }

    void
    Diamonds::declare_parameters(dealii::ParameterHandler &prm)
    {
      declare_common_parameters(prm, 0.69);
      prm.declare_entry("Mean diameter",
                        "1.5e-4",
                        dealii::Patterns::Double(0),
                        "Mean grain diameter (equivalent diameter "
                        "sqrt(4 A / pi) of a grain of area A). Units: m.");
      prm.declare_entry("Diameter SD",
                        "4e-5",
                        dealii::Patterns::Double(0),
                        "Standard deviation of the grain diameter. Units: m.");
    }

    PBX_REGISTER_MICROSTRUCTURE(Diamonds, "diamonds")
  } // namespace Microstructure
} // namespace pbx
