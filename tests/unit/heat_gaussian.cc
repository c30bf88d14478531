// Conduction alone: a Gaussian temperature pulse in the binder spreads as the
// analytic solution of the 2D heat equation,
//   T(r, t) = T_i + A s0^2 / s^2 exp(-r^2 / (2 s^2)),  s^2 = s0^2 + 2 alpha t,
// alpha = k / (rho c), until its variance has doubled. The relative error
// (C-weighted l2 norm of the vertex values of T - T_i) falls as h^2: the P1
// space with lumped capacity is second order, and the explicit step, tied to
// the stability limit tau ~ h^2, adds an O(tau) = O(h^2) error. Per mesh: the
// error and the cost as conduction sub-steps times vertices.

#include "../tests.h"
#include "heat_tools.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

  const double L     = 3e-3;
  const auto   first = pbx_tests::conduct_gaussian_pulse(15, comm);
  if (root)
    std::cout << "alpha = " << rounded(first.alpha, 4)
              << " m^2/s, t_end = " << rounded(first.end_time, 4) << " s\n"
              << "n, h/um, vertices, sub-steps, cost (sub-steps x vertices), "
                 "relative error, rate\n";

  std::vector<double> errors, sizes;
  for (const unsigned int n : {15u, 30u, 60u, 120u})
    {
      const auto run =
        n == 15 ? first : pbx_tests::conduct_gaussian_pulse(n, comm);
      const double error = run.error;
      const double h     = L / n;
      const double rate  = errors.empty() ? 0 :
                                            std::log(errors.back() / error) /
                                             std::log(sizes.back() / h);
      errors.push_back(error);
      sizes.push_back(h);
      if (root)
        std::cout << n << ", " << rounded(h * 1e6, 4) << ", " << run.vertices
                  << ", " << run.sub_steps << ", "
                  << run.sub_steps * run.vertices << ", " << rounded(error, 2)
                  << ", " << (errors.size() > 1 ? rounded(rate, 2) : 0.)
                  << "\n";
      check(pbx_tests::relative_error(run.heat_after, run.heat_before) < 1e-10,
            "  heat conserved by conduction");
    }
  const double last_rate = std::log(errors[2] / errors[3]) / std::log(2.);
  check(last_rate > 1.8 && last_rate < 2.3,
        "error falls as h^2 under refinement",
        "rate " + std::to_string(last_rate));
  check(errors.back() < 2e-3, "error on the finest mesh below 0.2 %");
  return pbx_tests::exit_code();
}
