// A compressive pulse in a homogeneous HMX column with periodic sides
// (uniaxial strain) travels at the dilatational speed c_d = sqrt((lambda +
// 2 mu)/rho). The top moves with a ramp u_top(t); at depth d the motion is
// u_top(t - d/c), so once the ramp has passed, the mean displacement u_mid of
// the nodes at mid-height gives the delay tau = t - t_ramp/2 - |u_mid|/V0
// and c = d/tau. Three element sizes: error and cost (cells x steps).

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double L = 0.6e-3, V0 = 1.0, ramp = 10e-9, t_end = 100e-9;
  const double E = 25.325e9, nu = 0.25, rho = 1580;
  const double c_d = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho);
  std::cout << "c_d = " << rounded(c_d, 6) << " m/s\n";
  for (const double h : {60e-6, 30e-6, 15e-6})
    {
      pbx_tests::SimulationFromText s(
        "subsection Geometry\n set Side length = 0.6e-3\n set Element size = " +
        std::to_string(h) +
        "\nend\nsubsection Microstructure\n set Type = uniform\nend\n"
        "subsection Cohesive law\n set Eta0 = 1e-5\nend\n"
        "subsection Loading\n set Impact velocity = 1\n set Ramp time = 1e-8\n"
        "end\nsubsection Time\n set End time = 1e-7\nend\n"
        "subsection Output\n set Test mode = true\nend\n");
      s->advance_to(t_end);
      const auto  &mesh = s->flat_mesh();
      const auto  &u    = s->get_displacement();
      double       sum  = 0;
      unsigned int n    = 0;
      for (unsigned int c = 0; c < mesh.n_cells; ++c)
        for (unsigned int v = 0; v < 3; ++v)
          if (std::abs(mesh.cell_vertices[6 * c + 2 * v + 1] - L / 2) < 1e-9)
            {
              sum += u.local_element(mesh.cell_dofs[6 * c + 2 * v + 1]);
              ++n;
            }
      const double u_mid = sum / n;
      const double tau   = s->time() - ramp / 2 - std::abs(u_mid) / V0;
      const double c     = (L / 2) / tau;
      const double error = std::abs(c - c_d) / c_d;
      std::cout << "h = " << h * 1e6 << " um: c = " << rounded(c, 4)
                << " m/s, error " << rounded(100 * error, 2) << " %, cost "
                << mesh.n_cells * s->step_number() << " cell-steps\n";
      // The cohesive surfaces add a compliance ~ M/(K0 h) (1e-3 here at
      // 15 um), so the error does not vanish under refinement at fixed eta0.
      check(error < 0.005, "wave speed within 0.5 % of c_d");
    }
  return pbx_tests::exit_code();
}
