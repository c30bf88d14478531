#include <pbx/microstructure/uniform.h>

namespace pbx
{
  namespace Microstructure
  {
    Uniform::Uniform(dealii::ParameterHandler &prm, const double)
      : phase(prm.get("Phase") == "grain" ? grain : binder)
    {}

    void
    Uniform::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Phase",
                        "grain",
                        dealii::Patterns::Selection("grain|binder"),
                        "The phase that fills the whole square.");
    }

    std::string
    Uniform::description() const
    {
      return phase == grain ? "all grain" : "all binder";
    }

    Phase
    Uniform::phase_at(const double, const double) const
    {
      return phase;
    }

    Request
    Uniform::request() const
    {
      Request r;
      r.volume_fraction = (phase == grain ? 1. : 0.);
      return r;
    }

    PBX_REGISTER_MICROSTRUCTURE(Uniform,
                                "uniform",
                                "the whole square one phase")
  } // namespace Microstructure
} // namespace pbx
