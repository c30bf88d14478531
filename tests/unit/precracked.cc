// A pre-cracked specimen (Cohesive law/Initially failed fraction = 0.1): the
// same faces fail at t = 0 on 1 and 2 processes, about 10 % of each type;
// their fracture energy is not booked, so the ledger starts at zero; with
// contact on they are handed to contact at once, and a 100 m/s impact
// presses them together with the energy balance closing to 1 %.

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
  pbx_tests::SimulationFromText s(
    pbx_tests::two_grain_specimen() +
    "subsection Cohesive law\n set Initially failed fraction = 0.1\n"
    " set Failure seed = 7\nend\n"
    "subsection Loading\n set Lateral sides = confined\n"
    " set Impact velocity = 100\n set Ramp time = 5e-8\nend\n"
    "subsection Heat\n set Mode = off\nend\n"
    "subsection Contact\n set Enabled = true\nend\n"
    "subsection Output\n set Test mode = true\nend\n");
  const auto failed = s->failed_faces();
  // faces per type on this mesh (set-up report): grain 728, matrix 1554,
  // interface 98
  const unsigned int n_faces[3] = {728, 1554, 98};
  std::cout << "failed at t = 0: grain " << failed[0] << ", matrix "
            << failed[1] << ", interface " << failed[2] << std::endl;
  for (unsigned int t = 0; t < 2; ++t)
    check(std::abs(double(failed[t]) / n_faces[t] - 0.1) < 0.03,
          "about 10 % of the " + std::string(t == 0 ? "grain" : "matrix") +
            " faces failed");
  const auto e0 = s->energies();
  check(e0.fracture[0] == 0 && e0.fracture[1] == 0 && e0.fracture[2] == 0,
        "no fracture energy booked for the initial cracks");
  s->advance_to(2e-7);
  const auto   e = s->energies();
  const double W = e.external_work;
  std::cout << "energies at 0.2 us (J/m): external " << rounded(W, 6)
            << ", kinetic " << rounded(e.kinetic, 6) << ", friction "
            << rounded(e.friction[0] + e.friction[1] + e.friction[2], 6)
            << ", residual/W " << rounded(e.residual() / W, 2)
            << "; largest penetration "
            << rounded(s->max_contact_penetration() * 1e9, 3) << " nm"
            << std::endl;
  check(s->max_contact_penetration() > 0, "initial cracks in contact");
  check(e.friction[0] + e.friction[1] + e.friction[2] > 0,
        "frictional work on the initial cracks");
  check(std::abs(e.residual()) < 1e-2 * W,
        "|residual| < 1 % of the external work",
        std::to_string(e.residual() / W));
  return pbx_tests::exit_code();
}
