// Conduction alone: a Gaussian temperature pulse in the binder spreads as the
// analytic solution of the 2D heat equation,
//   T(r, t) = T_i + A s0^2 / s^2 exp(-r^2 / (2 s^2)),  s^2 = s0^2 + 2 alpha t,
// alpha = k / (rho c), until its variance has doubled. The relative error
// (C-weighted l2 norm of the vertex values of T - T_i) falls as h^2: the P1
// space with lumped capacity is second order, and the explicit step, tied to
// the stability limit tau ~ h^2, adds an O(tau) = O(h^2) error. Per mesh: the
// error and the cost as conduction sub-steps times vertices.

#include <pbx/heat/temperature_field.h>

#include "../tests.h"
#include "heat_tools.h"

using pbx_tests::check;
using pbx_tests::rounded;

namespace
{
  const double L = 3e-3, s0 = 200e-6, amplitude = 100, T_i = 300;

  class Pulse : public dealii::Function<2>
  {
  public:
    Pulse(const double variance)
      : variance(variance)
    {}

    double
    value(const dealii::Point<2> &p, const unsigned int = 0) const override
    {
      const double r2 = (p - dealii::Point<2>(0.5 * L, 0.5 * L)).norm_square();
      return T_i +
             amplitude * s0 * s0 / variance * std::exp(-r2 / (2 * variance));
    }

    const double variance;
  };
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

  pbx::Heat::Parameters prm;
  prm.mode                  = pbx::Heat::Mode::conduction;
  prm.thermal_step_interval = 0;
  const double alpha        = prm.conductivity[0] / (pbx_tests::densities()[0] *
                                              pbx_tests::specific_heats()[0]);
  const double t_end        = s0 * s0 / (2 * alpha);
  if (root)
    std::cout << "alpha = " << rounded(alpha, 4)
              << " m^2/s, t_end = " << rounded(t_end, 4) << " s\n"
              << "n, h/um, vertices, sub-steps, cost (sub-steps x vertices), "
                 "relative error, rate\n";

  std::vector<double> errors, sizes;
  for (const unsigned int n : {15u, 30u, 60u, 120u})
    {
      pbx_tests::HeatMesh         mesh(L, n, false, [](double, double) {
        return false;
      });
      pbx::Heat::TemperatureField field(prm);
      field.setup(mesh.tria,
                  mesh.flat,
                  pbx_tests::densities(),
                  pbx_tests::specific_heats(),
                  T_i);
      field.interpolate(Pulse(s0 * s0));
      const double heat_before = field.total_heat();
      field.advance(t_end);
      const double heat_after = field.total_heat();

      const Pulse  exact(2 * s0 * s0);
      const double error = pbx_tests::capacity_weighted_error(
        field,
        [&](const dealii::Point<2> &p) { return exact.value(p) - T_i; },
        comm);
      const double h    = L / n;
      const double rate = errors.empty() ? 0 :
                                           std::log(errors.back() / error) /
                                             std::log(sizes.back() / h);
      errors.push_back(error);
      sizes.push_back(h);
      if (root)
        std::cout << n << ", " << rounded(h * 1e6, 4) << ", "
                  << field.n_vertices() << ", " << field.n_conduction_steps()
                  << ", " << field.n_conduction_steps() * field.n_vertices()
                  << ", " << rounded(error, 2) << ", "
                  << (errors.size() > 1 ? rounded(rate, 2) : 0.) << "\n";
      check(pbx_tests::relative_error(heat_after, heat_before) < 1e-10,
            "  heat conserved by conduction");
    }
  const double last_rate = std::log(errors[2] / errors[3]) / std::log(2.);
  check(last_rate > 1.8 && last_rate < 2.3,
        "error falls as h^2 under refinement",
        "rate " + std::to_string(last_rate));
  check(errors.back() < 2e-3, "error on the finest mesh below 0.2 %");
  return pbx_tests::exit_code();
}
