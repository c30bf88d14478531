// Stiff and extreme: a 500 m/s impact on a two-phase specimen with eta0 =
// 1e-4 (cohesive stiffness 10x the default) runs on the automatic step
// without NaN and with an energy residual below 1 % of the external work
// (mechanics alone, heat off), without contact and with contact at mu = 0
// and mu = 1, confined and unconfined. With heat conduction and the WLF
// coupling it stays finite, the heat in the field equals the viscous work,
// and the residual stays below 2 %.

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  struct Case
  {
    std::string sides, heat_mode, mu; // mu empty: contact off
  };
  const Case cases[] = {{"confined", "off", ""},
                        {"unconfined", "off", ""},
                        {"confined", "conduction", ""},
                        {"confined", "off", "0"},
                        {"unconfined", "off", "0"},
                        {"confined", "off", "1"},
                        {"unconfined", "off", "1"}};
  for (const auto &[sides, heat_mode, mu] : cases)
    {
      const std::string contact =
        mu.empty() ? "subsection Contact\n set Enabled = false\nend\n" :
                     pbx_tests::contact_with_friction(mu);
      pbx_tests::SimulationFromText s(
        pbx_tests::two_grain_specimen() +
        "subsection Cohesive law\n set Eta0 = 1e-4\nend\n"
        "subsection Loading\n set Lateral sides = " +
        sides +
        "\n set Impact velocity = 500\n set Ramp time = 2e-8\nend\n"
        "subsection Heat\n set Mode = " +
        heat_mode + "\nend\n" + contact +
        "subsection Output\n set Test mode = true\nend\n");
      s->advance_to(1.2e-7);
      const auto        e      = s->energies();
      const auto        state  = s->nominal_state();
      const auto        failed = s->failed_faces();
      const double      W      = e.external_work;
      const std::string name =
        sides + ", heat " + heat_mode +
        (mu.empty() ? std::string() : ", contact mu = " + mu);
      std::cout << name << ": strain " << rounded(100 * state.strain, 4)
                << " %, failed faces " << failed[0] + failed[1] + failed[2]
                << ", residual/W = " << rounded(e.residual() / W, 2) << "\n";
      check(std::isfinite(state.stress) && std::isfinite(e.kinetic) &&
              std::isfinite(e.strain_energy),
            name + ": finite");
      if (heat_mode == "off")
        check(std::abs(e.residual()) < 0.01 * W,
              name + ": |residual| < 1 % of the external work");
      else
        {
          check(std::abs(e.thermal - e.viscous) < 1e-9 * e.viscous,
                name + ": the heat in the field is the viscous work");
          check(std::abs(e.residual()) < 0.02 * W,
                name + ": |residual| < 2 % of the external work");
        }
    }
  return pbx_tests::exit_code();
}
