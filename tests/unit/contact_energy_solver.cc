// Contact in the solver: the energy ledger closes with failed faces in
// contact. A small confined specimen with two grains is impacted at 200 m/s
// so that faces fail under compression and shear and the failed faces rub;
// the residual (external work - kinetic - strain - recoverable - fracture -
// viscous - friction) stays below 1 % of the external work with mu = 0.5,
// where the frictional work is booked, and with mu = 0, where nothing is.

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const std::string mu : {"0.5", "0"})
    {
      pbx_tests::SimulationFromText s(
        pbx_tests::two_grain_specimen() +
        "subsection Loading\n set Lateral sides = confined\n"
        " set Impact velocity = 200\n set Ramp time = 5e-8\nend\n" +
        pbx_tests::contact_with_friction(mu) +
        "subsection Output\n set Test mode = true\nend\n");
      s->advance_to(2.2e-7);
      const auto        e      = s->energies();
      const auto        failed = s->failed_faces();
      const double      W      = e.external_work;
      const double      F      = e.friction[0] + e.friction[1] + e.friction[2];
      const std::string name   = "mu = " + mu;
      std::cout << name << ": external work " << rounded(W, 2) << " J/m"
                << std::endl;
      check(W > 0, name + ": positive external work");
      check(failed[0] + failed[1] + failed[2] > 0, name + ": faces failed");
      if (mu == "0")
        check(F == 0, name + ": no frictional work");
      else
        check(F > 0, name + ": frictional work booked");
      check(std::abs(e.residual()) < 1e-2 * W,
            name + ": |residual| < 1 % of the external work",
            std::to_string(e.residual() / W));
    }
  return pbx_tests::exit_code();
}
