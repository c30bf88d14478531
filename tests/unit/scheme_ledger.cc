// The ledger closes at every history row where impulses, not forces, stop
// nodes, and where the prescribed acceleration ends within a step
// (theory.md, "Energy ledger").
//
// A confined binder block (0.6 mm, 30 um, heat off) at 50 m/s with 30 % of
// its faces failed at t = 0: the closed cracks are held by contact, whose
// impulses cancel at every step the half-step velocity dt f / (2 m) the
// unbalanced forces of the held nodes give. Counted in the kinetic energy at
// the step (m |v_n|^2 / 2), those velocities were a residual of -6.4e-3 W
// that grew with the load; the kinetic energy of the scheme, m v_{n-1/2}
// v_{n+1/2} / 2, closes it to round-off. The rows come every 20 ns with a
// last step cut short to reach each (a change of the step length every
// row).
//
// The intact block at 500 m/s with a ramp of 1 ns, shorter than a step:
// the trapezoid of the top's m a over the step in which the ramp ends was
// a residual of 4.3e-2 W at 20 ns; with the exact change of the top's
// kinetic energy it is what the bulk's integration leaves.

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

namespace
{
  /** The largest |residual| / W over rows every @p interval up to @p end
   * (rows with less than 1 % of the final work left out). */
  double
  worst_residual(pbx_tests::SimulationFromText &s,
                 const double                   interval,
                 const double                   end,
                 pbx::Solver::Energies         &last)
  {
    std::vector<std::pair<double, double>> rows; // (W, residual)
    for (double t = interval; t < end * (1 + 1e-9); t += interval)
      {
        s->advance_to(t);
        last = s->energies();
        rows.emplace_back(last.external_work, last.residual());
      }
    double worst = 0;
    for (const auto &[W, residual] : rows)
      if (W > 0.01 * last.external_work)
        worst = std::max(worst, std::abs(residual) / W);
    return worst;
  }

  std::string
  block(const std::string &failed,
        const std::string &velocity,
        const std::string &ramp)
  {
    return "subsection Geometry\n set Side length = 0.6e-3\n"
           " set Element size = 30e-6\nend\n"
           "subsection Microstructure\n set Type = uniform\n"
           " subsection uniform\n  set Phase = binder\n end\nend\n"
           "subsection Heat\n set Mode = off\nend\n"
           "subsection Loading\n set Lateral sides = confined\n"
           " set Impact velocity = " +
           velocity + "\n set Ramp time = " + ramp +
           "\nend\n"
           "subsection Cohesive law\n set Initially failed fraction = " +
           failed +
           "\nend\n"
           "subsection Output\n set Test mode = true\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    std::cout.setstate(std::ios::failbit); // rank 0 prints

  {
    pbx_tests::SimulationFromText s(block("0.3", "50", "1e-7"));
    pbx::Solver::Energies         e;
    const double                  worst = worst_residual(s, 2e-8, 8e-7, e);
    const double                  W     = e.external_work;
    std::cout << "30 % failed at t = 0, 0.8 us: failed faces "
              << s->failed_faces()[pbx::Cohesive::matrix]
              << ", energies (J/m): external " << rounded(W, 5) << ", kinetic "
              << rounded(e.kinetic, 5) << ", contact loss "
              << rounded(e.contact_loss / W, 2) << " W" << std::endl;
    check(s->get_contact() != nullptr &&
            s->get_contact()->statistics().closed_pairs > 0,
          "closed cracks held by contact");
    check(worst < 1e-5,
          "closed cracks: |residual| < 1e-5 W at every row",
          std::to_string(worst));
  }
  {
    pbx_tests::SimulationFromText s(block("0", "500", "1e-9"));
    pbx::Solver::Energies         e;
    const double                  worst = worst_residual(s, 2e-8, 2e-7, e);
    std::cout << "intact, 1 ns ramp at 500 m/s, 0.2 us: energies (J/m): "
                 "external "
              << rounded(e.external_work, 5) << ", kinetic "
              << rounded(e.kinetic, 5) << std::endl;
    check(worst < 1e-3,
          "ramp shorter than a step: |residual| < 1e-3 W at every row",
          std::to_string(worst));
  }
  return pbx_tests::exit_code();
}
