// Near-incompressibility of the viscoelastic binder on the crossed mesh: a
// binder block in plane strain under slow unconfined compression (sliding
// bottom, free sides, 100 1/s to 0.5 % strain at 300 K). At these times the
// relaxed shear modulus is ~1e-3 of K, so the block deforms at constant
// area: the lateral strain equals the axial one, and the axial stress is the
// incompressible plane-strain closed form
//   sigma_yy(t) = 4 rate sum_i G_i tau_i A_T (1 - exp(-t/(tau_i A_T))).
// A locking mesh would be far stiffer than this.

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double L = 0.15e-3, rate = 100., t_end = 5e-5, ramp = 1e-6;
  pbx_tests::SimulationFromText s(
    "subsection Geometry\n set Side length = 0.15e-3\n set Element size = "
    "30e-6\nend\nsubsection Microstructure\n set Type = uniform\n"
    " subsection uniform\n  set Phase = binder\n end\nend\n"
    "subsection Loading\n set Lateral sides = unconfined\n set Bottom = "
    "sliding\n set Impact velocity = 0.015\n set Ramp time = 1e-6\nend\n"
    "subsection Output\n set Test mode = true\nend\n");

  // Closed form from the law's own parameters.
  auto &prm = s.prm;
  prm.enter_subsection("Binder");
  prm.enter_subsection("viscoelastic");
  const auto G = dealii::Utilities::string_to_double(
    dealii::Utilities::split_string_list(prm.get("Prony moduli")));
  const auto tau = dealii::Utilities::string_to_double(
    dealii::Utilities::split_string_list(prm.get("Relaxation times")));
  const double C1 = prm.get_double("WLF C1"), C2 = prm.get_double("WLF C2"),
               T0 = prm.get_double("WLF reference temperature");
  prm.leave_subsection();
  prm.leave_subsection();
  const double T   = 300;
  const double A_T = std::pow(10., -C1 * (T - T0) / (C2 + T - T0));
  // The top velocity ramps up over t_ramp: the strain history is
  // rate (t - t_ramp/2) after the ramp; for the branches that matter here
  // (tau A_T between 1e-6 and 1e-3 s) integrate the ramp exactly.
  double sigma = 0;
  for (unsigned int i = 0; i < G.size(); ++i)
    {
      const double r = tau[i] * A_T;
      // int_0^t G e^{-(t-s)/r} strain_rate(s) ds with strain_rate = rate
      // min(s/ramp, 1)
      const double after =
        r * (1 - std::exp(-(t_end - ramp) / r)); // constant-rate part
      // ramp part r (1 - (1 - e^-x)/x), x = ramp/r, without cancellation
      const double x = ramp / r;
      const double g = x < 1e-4 ? x / 2 - x * x / 6 : 1 + std::expm1(-x) / x;
      const double during = r * g * std::exp(-(t_end - ramp) / r);
      sigma += 4 * G[i] * rate * (after + during);
    }

  s->advance_to(t_end);
  const auto  &mesh = s->flat_mesh();
  const auto  &u    = s->get_displacement();
  double       left = 0, right = 0;
  unsigned int n_left = 0, n_right = 0;
  for (unsigned int c = 0; c < mesh.n_cells; ++c)
    for (unsigned int v = 0; v < 3; ++v)
      {
        const double X  = mesh.cell_vertices[6 * c + 2 * v];
        const double ux = u.local_element(mesh.cell_dofs[6 * c + 2 * v]);
        if (X < 1e-9)
          left += ux, ++n_left;
        else if (X > L - 1e-9)
          right += ux, ++n_right;
      }
  const auto   state   = s->nominal_state();
  const double lateral = (right / n_right - left / n_left) / L;
  // constant area: (1 + e_x)(1 - e_y) = 1
  const double expected_lateral = state.strain / (1 - state.strain);
  std::cout << "A_T(300 K) = " << rounded(A_T, 5) << "\n"
            << "axial strain " << rounded(100 * state.strain, 5)
            << " %, lateral strain " << rounded(100 * lateral, 4)
            << " % (constant area: " << rounded(100 * expected_lateral, 4)
            << " %)\n"
            << "axial stress " << rounded(state.stress * 1e-6, 4)
            << " MPa, incompressible closed form " << rounded(sigma * 1e-6, 4)
            << " MPa\n";
  check(std::abs(lateral / expected_lateral - 1) < 5e-3,
        "lateral expansion of an incompressible solid (0.5 %)");
  check(std::abs(state.stress / sigma - 1) < 0.02,
        "axial stress = closed form within 2 % (no locking)");
  return pbx_tests::exit_code();
}
