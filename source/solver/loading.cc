#include <pbx/solver/loading.h>

namespace pbx
{
  namespace Solver
  {
    void
    Loading::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      prm.declare_entry(
        "Lateral sides",
        "confined",
        dealii::Patterns::Selection("confined|unconfined"),
        "confined: the left and right sides are periodic (nominally "
        "uniaxial strain); unconfined: they are traction-free (nominally "
        "uniaxial stress). The bottom is fixed; the top moves down.");
      prm.declare_entry(
        "Bottom",
        "fixed",
        dealii::Patterns::Selection("fixed|sliding"),
        "fixed: the bottom nodes are held in x and y (the paper's rigid "
        "boundary); sliding: held in y only (and in x at x = 0), a "
        "frictionless support for a uniform uniaxial state.");
      prm.declare_entry(
        "Top",
        "sliding",
        dealii::Patterns::Selection("sliding|stuck"),
        "sliding: the top nodes are driven in y and free in x (a "
        "frictionless impactor); stuck: also held in x (an impactor that "
        "grips the top surface). The paper prescribes the top velocity and "
        "says nothing of x.");
      prm.declare_entry("Impact velocity",
                        "50",
                        dealii::Patterns::Double(),
                        "V0: downward velocity of the top surface after the "
                        "ramp (a negative value pulls the top up). Units: "
                        "m/s.");
      prm.declare_entry("Ramp time",
                        "1e-6",
                        dealii::Patterns::Double(1e-15),
                        "t_ramp: the top velocity rises linearly from 0 to "
                        "V0 over this time. Units: s.");
      prm.declare_entry("Initial temperature",
                        "300",
                        dealii::Patterns::Double(0),
                        "T_i: uniform initial temperature. Units: K.");
      prm.leave_subsection();
    }

    void
    Loading::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      confined            = prm.get("Lateral sides") == "confined";
      sliding_bottom      = prm.get("Bottom") == "sliding";
      stuck_top           = prm.get("Top") == "stuck";
      impact_velocity     = prm.get_double("Impact velocity");
      ramp_time           = prm.get_double("Ramp time");
      initial_temperature = prm.get_double("Initial temperature");
      prm.leave_subsection();
      AssertThrow(initial_temperature > 0,
                  dealii::ExcMessage(
                    "Loading: Initial temperature must be positive (K)."));
    }
  } // namespace Solver
} // namespace pbx
