// The viscous dissipation of a whole impact run (two-phase specimen, 20 m/s,
// viscoelastic binder, no failure) changes by less than 0.1 % when the time
// step is halved, and the energy ledger closes in both runs.

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  double                                   viscous[2];
  for (unsigned int run = 0; run < 2; ++run)
    {
      pbx_tests::SimulationFromText s(
        pbx_tests::two_grain_specimen() +
        "subsection Loading\n set Impact velocity = 20\n"
        " set Ramp time = 5e-8\nend\nsubsection Time\n set End time = 3e-7\n"
        " set Safety factor = " +
        std::string(run == 0 ? "0.8" : "0.4") +
        "\nend\nsubsection Output\n set Test mode = true\nend\n");
      s->advance_to(3e-7);
      const auto e      = s->energies();
      const auto failed = s->failed_faces();
      viscous[run]      = e.viscous;
      std::cout << "step " << rounded(s->time_step() * 1e9, 4)
                << " ns: viscous/external work = "
                << rounded(e.viscous / e.external_work, 5) << "\n";
      check(failed[0] + failed[1] + failed[2] == 0, "no face failed");
      check(std::abs(e.residual()) < 1e-3 * e.external_work,
            "|residual| < 0.1 % of the external work");
    }
  const double change = std::abs(viscous[1] / viscous[0] - 1);
  check(change < 1e-3,
        "viscous dissipation changes < 0.1 % on halving the step",
        std::to_string(change));
  return pbx_tests::exit_code();
}
