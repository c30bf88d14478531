// Closed cracks carry compression (doc/contact.md, "Chains of held pairs").
// A confined binder block (0.6 mm, 30 um, heat off) pressed at 50 m/s to
// 6.25 % strain, once intact and once with every cohesive face failed at
// t = 0. Under uniaxial strain a cell can shorten only by compressing, so
// a block of closed cracks must carry what the intact block carries and
// share no more area between its cells than the intact faces' compression
// under K0 makes: the failed pairs keep that penalty while contact holds
// them. (With the corrector alone, the approach its sweeps left in each
// step was held for good along the columns of failed faces: the rubble
// block carried 21 MPa instead of 221 MPa and its cells shared 5.7 % of
// L^2 instead of 0.84 %.) Its ledger closes, and the rubbing of the
// closed cracks is frictional work.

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
  double stress[2], overlap[2];
  for (const unsigned int failed : {0u, 1u})
    {
      pbx_tests::SimulationFromText s(
        "subsection Geometry\n set Side length = 0.6e-3\n"
        " set Element size = 30e-6\nend\n"
        "subsection Microstructure\n set Type = uniform\n"
        " subsection uniform\n  set Phase = binder\n end\nend\n"
        "subsection Heat\n set Mode = off\nend\n"
        "subsection Loading\n set Lateral sides = confined\n"
        " set Impact velocity = 50\n set Ramp time = 1e-7\nend\n"
        "subsection Cohesive law\n set Initially failed fraction = " +
        std::to_string(failed) +
        "\nend\n"
        "subsection Output\n set Test mode = true\nend\n");
      s->advance_to(8e-7);
      const auto   state     = s->nominal_state();
      const auto   e         = s->energies();
      const double W         = e.external_work;
      const double friction  = e.friction[0] + e.friction[1] + e.friction[2];
      stress[failed]         = state.stress;
      overlap[failed]        = state.overlap();
      const std::string name = failed ? "every face failed" : "intact";
      std::cout << name << ": strain " << rounded(100 * state.strain, 4)
                << " %, stress " << rounded(state.stress / 1e6, 4)
                << " MPa, shared area " << rounded(100 * state.overlap(), 3)
                << " % of L^2, failed faces "
                << s->failed_faces()[pbx::Cohesive::matrix] << ", friction / W "
                << rounded(friction / W, 2) << ", residual / W "
                << rounded(e.residual() / W, 2) << std::endl;
      check(std::abs(e.residual()) < 1e-3 * W,
            name + ": |residual| < 0.1 % of the external work",
            std::to_string(e.residual() / W));
      if (failed)
        check(friction > 0, "the closed cracks rub");
    }
  check(std::abs(stress[1] / stress[0] - 1) < 0.02,
        "the closed cracks carry the intact block's stress within 2 %",
        std::to_string(stress[1] / stress[0]));
  check(overlap[1] < 1.02 * overlap[0],
        "the cells share no more area than the intact faces' compression",
        std::to_string(overlap[1] / overlap[0]));
  return pbx_tests::exit_code();
}
