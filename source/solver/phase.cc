#include <pbx/base/parameter_file.h>
#include <pbx/solver/phase.h>

namespace pbx
{
  namespace Solver
  {
    void
    Phase::declare_parameters(dealii::ParameterHandler &prm,
                              const std::string        &name)
    {
      const bool grain = (name == "Grain");
      prm.enter_subsection(name);
      prm.declare_entry(
        "Bulk law",
        grain ? "saint venant-kirchhoff" : "viscoelastic",
        dealii::Patterns::Selection(Material::BulkLawFactory::names()),
        "Constitutive law of the phase; each law reads the subsection of its "
        "name. " +
          Material::BulkLawFactory::registry().descriptions());
      prm.declare_entry("Density",
                        grain ? "1580" : "900",
                        dealii::Patterns::Double(0),
                        "Mass density rho (paper Table 1). Units: kg/m^3.");
      prm.declare_entry("Specific heat",
                        grain ? "1254" : "1500",
                        dealii::Patterns::Double(0),
                        "Specific heat c (paper Table 1), used by the "
                        "temperature field. Units: J/(kg K).");
      Material::BulkLawFactory::declare_parameters(prm, name);
      prm.leave_subsection();
    }

    void
    Phase::parse_parameters(dealii::ParameterHandler &prm,
                            const std::string        &phase_name)
    {
      name = phase_name;
      prm.enter_subsection(phase_name);
      density       = prm.get_double("Density");
      specific_heat = prm.get_double("Specific heat");
      AssertThrow(density > 0,
                  dealii::ExcMessage(phase_name +
                                     "/Density must be positive (kg/m^3)."));
      AssertThrow(specific_heat > 0,
                  dealii::ExcMessage(
                    phase_name +
                    "/Specific heat must be positive (J/(kg K))."));
      const std::string law_name = prm.get("Bulk law");
      try
        {
          law = Material::BulkLawFactory::create(law_name, prm);
        }
      catch (const dealii::ExceptionBase &e)
        {
          // Say which phase's law refused its parameters.
          AssertThrow(false,
                      dealii::ExcMessage(phase_name + " (Bulk law = " +
                                         law_name + "): " + message_of(e)));
        }
      prm.leave_subsection();
    }
  } // namespace Solver
} // namespace pbx
