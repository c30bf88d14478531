// Without failure, the energy ledger closes: the external work (reaction
// times prescribed motion) equals kinetic + strain + recoverable cohesive
// energy + viscous dissipation of the binder, with a residual below 0.1 % of
// the external work (also after the first two steps), for a two-phase
// specimen, confined and unconfined, and
// unconfined with the top stuck in x (Loading/Top): the top nodes then do
// not move in x, where the sliding top spreads.

#include <set>

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const std::string case_ :
       {"confined", "unconfined", "unconfined, stuck top"})
    {
      const std::string             sides = case_.substr(0, case_.find(','));
      const bool                    stuck = case_ != sides;
      pbx_tests::SimulationFromText s(
        pbx_tests::two_grain_specimen() +
        "subsection Loading\n set Lateral sides = " + sides +
        "\n set Top = " + (stuck ? "stuck" : "sliding") +
        "\n set Impact velocity = 5\n set Ramp time = 5e-8\nend\n"
        "subsection Output\n set Test mode = true\nend\n");
      // After two steps, within the ramp: the first step's work begins
      // from the reaction that starts the ramp's acceleration (from 0 it
      // was short by m a^2 dt^2 / 4 per top dof, 7 % of W here).
      s->advance_to(1e-9);
      const auto start = s->energies();
      check(std::abs(start.residual()) < 1e-3 * start.external_work,
            case_ + ": after two steps |residual| < 0.1 % of the external "
                    "work",
            std::to_string(start.residual() / start.external_work));
      s->advance_to(3e-7);
      const auto   e      = s->energies();
      const auto   failed = s->failed_faces();
      const double W      = e.external_work;
      std::cout << case_ << ": external work " << rounded(W * 1e3, 4)
                << " mJ/m; kinetic " << rounded(e.kinetic / W, 3) << ", strain "
                << rounded(e.strain_energy / W, 3) << ", cohesive "
                << rounded(e.cohesive_recoverable / W, 3) << ", viscous "
                << rounded(e.viscous / W, 3) << " of it\n";
      check(e.viscous > 0, case_ + ": the binder dissipates");
      check(failed[0] + failed[1] + failed[2] == 0, case_ + ": no face failed");
      check(W > 0, case_ + ": positive external work");
      check(std::abs(e.residual()) < 1e-3 * W,
            case_ + ": |residual| < 0.1 % of the external work",
            std::to_string(e.residual() / W));
      if (sides == "unconfined")
        {
          // the x components of the nodes whose y is driven
          const auto                  &u    = s->get_displacement();
          const auto                  &mesh = s->flat_mesh();
          const std::set<unsigned int> top(mesh.top_dofs.begin(),
                                           mesh.top_dofs.end());
          double                       spread = 0;
          for (unsigned int k = 0; k < 3 * mesh.n_cells; ++k)
            if (top.count(mesh.cell_dofs[2 * k + 1]))
              spread =
                std::max(spread,
                         std::abs(u.local_element(mesh.cell_dofs[2 * k])));
          check(stuck ? spread == 0. : spread > 1e-9,
                case_ + (stuck ? ": the top does not move in x" :
                                 ": the top spreads in x"),
                std::to_string(spread));
        }
    }
  return pbx_tests::exit_code();
}
