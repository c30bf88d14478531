// Broken faces pressed together at 50 m/s: a confined two-grain specimen
// whose grain-binder interfaces are weak (5 MPa, 0.5 um) debonds early and is
// then compressed across the failed faces. With contact (mu = 0) the
// compression is transmitted with a penetration below 1 % of the element size,
// and the frictionless contact conserves energy: the residual stays below 0.5 %
// of the external work. Run on 1 and 2 processes (contact pairs and segments
// across the partition boundary): the energies agree to six digits.

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    std::cout.setstate(std::ios::failbit); // rank 0 prints
  const double                  h = 30e-6;
  pbx_tests::SimulationFromText s(
    pbx_tests::two_grain_specimen() +
    "subsection Cohesive law\n subsection Interface\n"
    "  set Maximum traction = 5e6\n"
    "  set Critical normal separation = 0.5e-6\n"
    "  set Critical tangential separation = 0.5e-6\n end\nend\n"
    "subsection Loading\n set Lateral sides = confined\n"
    " set Impact velocity = 50\n set Ramp time = 5e-8\nend\n"
    "subsection Heat\n set Mode = off\nend\n" +
    pbx_tests::contact_with_friction("0") +
    "subsection Output\n set Test mode = true\nend\n");
  s->advance_to(4e-7);
  const auto   e           = s->energies();
  const auto   failed      = s->failed_faces();
  const double W           = e.external_work;
  const double penetration = s->max_contact_penetration();
  std::cout << "failed interface faces " << failed[2]
            << ", largest penetration / h = " << rounded(penetration / h, 2)
            << ", residual/W = " << rounded(e.residual() / W, 2) << std::endl
            << "energies (J/m): external " << rounded(W, 6) << ", kinetic "
            << rounded(e.kinetic, 6) << ", strain "
            << rounded(e.strain_energy, 6) << ", recoverable "
            << rounded(e.cohesive_recoverable, 6) << ", fracture "
            << rounded(e.fracture[0] + e.fracture[1] + e.fracture[2], 6)
            << std::endl;
  check(failed[2] > 10, "interfaces debonded");
  check(penetration > 0, "failed faces in contact");
  check(penetration < 0.01 * h,
        "penetration below 1 % of the element size",
        std::to_string(penetration / h));
  check(e.friction[0] + e.friction[1] + e.friction[2] == 0,
        "mu = 0: no frictional work");
  check(std::abs(e.residual()) < 5e-3 * W,
        "mu = 0: |residual| < 0.5 % of the external work",
        std::to_string(e.residual() / W));
  return pbx_tests::exit_code();
}
