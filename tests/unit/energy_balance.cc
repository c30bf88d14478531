// Without failure, the energy ledger closes: the external work (reaction
// times prescribed motion) equals kinetic + strain + recoverable cohesive
// energy + viscous dissipation of the binder, with a residual below 0.1 % of
// the external work, for a two-phase specimen, confined and unconfined.

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const std::string sides : {"confined", "unconfined"})
    {
      pbx_tests::SimulationFromText s(
        pbx_tests::two_grain_specimen() +
        "subsection Loading\n set Lateral sides = " + sides +
        "\n set Impact velocity = 5\n set Ramp time = 5e-8\nend\n"
        "subsection Output\n set Test mode = true\nend\n");
      s->advance_to(3e-7);
      const auto   e      = s->energies();
      const auto   failed = s->failed_faces();
      const double W      = e.external_work;
      std::cout << sides << ": external work " << rounded(W * 1e3, 4)
                << " mJ/m; kinetic " << rounded(e.kinetic / W, 3) << ", strain "
                << rounded(e.strain_energy / W, 3) << ", cohesive "
                << rounded(e.cohesive_recoverable / W, 3) << ", viscous "
                << rounded(e.viscous / W, 3) << " of it\n";
      check(e.viscous > 0, sides + ": the binder dissipates");
      check(failed[0] + failed[1] + failed[2] == 0, sides + ": no face failed");
      check(W > 0, sides + ": positive external work");
      check(std::abs(e.residual()) < 1e-3 * W,
            sides + ": |residual| < 0.1 % of the external work",
            std::to_string(e.residual() / W));
    }
  return pbx_tests::exit_code();
}
