// Thermomechanical coupling through the binder: a binder block compressed at
// 2200 1/s and 253 K (glassy, strongly dissipative) to 5 % strain.
// - Adiabatic: the heat in the temperature field equals the viscous
//   dissipation to 1e-10, and the mean temperature rise is the dissipation
//   over rho c V.
// - The heating lowers A_T (WLF), so the stress at 5 % is lower than with
//   heat off.
// - Thermal steps after every mechanical step instead of the default
//   interval and lag change the stress and the heat by less than 1e-4
//   relative (the splitting lag is small).

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

namespace
{
  std::string
  scene(const std::string &mode, const std::string &interval = "1e-8")
  {
    return "subsection Geometry\n set Side length = 0.3e-3\n"
           " set Element size = 30e-6\nend\n"
           "subsection Microstructure\n set Type = uniform\n"
           " subsection uniform\n  set Phase = binder\n end\nend\n"
           "subsection Loading\n set Lateral sides = unconfined\n"
           " set Bottom = sliding\n set Impact velocity = 0.66\n"
           " set Ramp time = 1e-8\n set Initial temperature = 253\nend\n"
           "subsection Cohesive law\n subsection Matrix\n"
           "  set Maximum traction = 1e9\n"
           "  set Critical normal separation = 2.604e-4\n"
           "  set Critical tangential separation = 2.604e-4\n end\nend\n"
           "subsection Heat\n set Mode = " +
           mode + "\n set Thermal step interval = " + interval +
           "\nend\nsubsection Output\n set Test mode = true\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                             t_end = 0.05 / 2200;
  double                                   stress[2];
  double                                   thermal_adiabatic = 0;
  for (const std::string mode : {"off", "adiabatic"})
    {
      pbx_tests::SimulationFromText s(scene(mode));
      s->advance_to(t_end);
      const auto e                = s->energies();
      const auto state            = s->nominal_state();
      stress[mode == "adiabatic"] = state.stress;
      if (mode == "adiabatic")
        thermal_adiabatic = e.thermal;
      std::cout << mode << ": stress at " << rounded(100 * state.strain, 4)
                << " % = " << rounded(state.stress * 1e-6, 4)
                << " MPa, viscous " << rounded(e.viscous * 1e3, 5)
                << " mJ/m, thermal " << rounded(e.thermal * 1e3, 5)
                << " mJ/m\n";
      if (mode == "adiabatic")
        {
          check(std::abs(e.thermal - e.viscous) <= 1e-10 * e.viscous,
                "heat in the field = viscous dissipation (1e-10)");
          const double rho_c = 900. * 1500., volume = 0.3e-3 * 0.3e-3;
          const double rise = e.viscous / (rho_c * volume);
          std::cout << "mean temperature rise " << rounded(rise, 4) << " K\n";
          check(rise > 0.5, "the binder heats by more than 0.5 K");
        }
      else
        check(e.thermal == 0, "heat off: no thermal energy");
    }
  std::cout << "softening by heating: "
            << rounded(100 * (1 - stress[1] / stress[0]), 3) << " %\n";
  check(stress[1] < 0.99 * stress[0],
        "WLF softening: stress with heating at least 1 % lower");

  pbx_tests::SimulationFromText every_step(scene("adiabatic", "0"));
  every_step->advance_to(t_end);
  const double stress_every_step = every_step->nominal_state().stress;
  const double heat_every_step   = every_step->energies().thermal;
  const double heat_default      = thermal_adiabatic;
  std::cout << "thermal step after every mechanical step: stress changes by "
            << rounded(std::abs(stress_every_step / stress[1] - 1), 1)
            << ", heat by "
            << rounded(std::abs(heat_every_step / heat_default - 1), 1)
            << " (relative)\n";
  check(std::abs(stress_every_step / stress[1] - 1) < 1e-4 &&
          std::abs(heat_every_step / heat_default - 1) < 1e-4,
        "splitting lag: stress and heat within 1e-4 of every-step coupling");
  return pbx_tests::exit_code();
}
