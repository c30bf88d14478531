#include <pbx/microstructure/bimodal_circles.h>

#include <algorithm>
#include <cmath>

namespace pbx
{
  namespace Microstructure
  {
    BimodalCircles::BimodalCircles(dealii::ParameterHandler &prm,
                                   const double              side_length)
      : GeneratedGrains("bimodal circles",
                        side_length,
                        read_common_parameters(prm))
    {
      const SizeDistribution distribution =
        SizeDistribution({{prm.get_double("Coarse mean diameter"),
                           prm.get_double("Coarse diameter SD"),
                           prm.get_double("Coarse area share")},
                          {prm.get_double("Fine mean diameter"),
                           prm.get_double("Fine diameter SD"),
                           1 - prm.get_double("Coarse area share")}},
                         options.minimum_diameter,
                         std::max(prm.get_double("Coarse mean diameter") +
                                    4 * prm.get_double("Coarse diameter SD"),
                                  prm.get_double("Fine mean diameter") +
                                    4 * prm.get_double("Fine diameter SD")),
                         "Microstructure/" + name);
      generate_packing(GrainPacking::Shape::circle,
                       distribution,
                       M_PI / std::sqrt(12.));
    }

    void
    BimodalCircles::declare_parameters(dealii::ParameterHandler &prm)
    {
      declare_common_parameters(prm, 0.69);
      prm.declare_entry("Coarse mean diameter",
                        "2.94e-4",
                        dealii::Patterns::Double(0),
                        "Mean diameter of the coarse mode. Units: m.");
      prm.declare_entry("Coarse diameter SD",
                        "5e-5",
                        dealii::Patterns::Double(0),
                        "Standard deviation of the coarse mode. Units: m.");
      prm.declare_entry("Fine mean diameter",
                        "9.8e-5",
                        dealii::Patterns::Double(0),
                        "Mean diameter of the fine mode. Units: m.");
      prm.declare_entry("Fine diameter SD",
                        "1.6e-5",
                        dealii::Patterns::Double(0),
                        "Standard deviation of the fine mode. Units: m.");
      prm.declare_entry("Coarse area share",
                        "0.7",
                        dealii::Patterns::Double(0, 1),
                        "Share of the grain area (volume) in the coarse mode; "
                        "the rest is fine. Units: none.");
    }

    PBX_REGISTER_MICROSTRUCTURE(
      BimodalCircles,
      "bimodal circles",
      "randomly packed circles from a coarse and a fine normal mode")
  } // namespace Microstructure
} // namespace pbx
