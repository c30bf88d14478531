// Contact module: an oblique impact on a fixed block. The upper nodes
// (mass m each, no bulk) of a periodic strip of failed faces arrive with
// (v_x, -v_y), v_x = 2.5 v_y, from a gap of a third of a step's travel.
// The kinematic contact is inelastic in the normal direction: the normal
// velocity is stopped, and the normal loss is m v_y^2 / 2 per node. The
// tangential velocity is exact Coulomb: unchanged for mu = 0, reduced by the
// impulse mu m v_y for mu = 0.5 (frictional heat m (v_x^2 - (v_x - mu v_y)^2)
// / 2), stopped for mu = 10 (heat m v_x^2 / 2). The same holds when the
// block arrives offset by 0.6 face lengths, so that node-to-segment contact
// (both sides slave and master) carries the impact. The ledger, kinetic +
// heat + loss, is constant to round-off. With the sweeps run to round-off
// the answers are exact to 1e-6; with the default stopping rule (Tolerance
// 0.05 of the approach velocity, at most 8 sweeps) within that tolerance.

#include <pbx/contact/contact_surfaces.h>

#include <deal.II/base/mpi.h>

#include <vector>

#include "../tests.h"
#include "contact_tools.h"

using namespace pbx::Contact;
using namespace contact_tests;
using pbx_tests::check;
using pbx_tests::relative_error;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::setprecision(6);
  const unsigned int n = 4, n_nodes = 2 * n;
  const double       h = 30e-6, m = 1e-7, dt = 1e-9;
  const double       vy = 10., vx = 25.;
  const Strip        strip(n, h, pbx::Cohesive::grain);

  for (const bool converged : {true, false})
    for (const double offset : {0., 0.6 * h})
      for (const double mu : {0., 0.5, 10.})
        {
          const std::string name =
            std::string(offset > 0 ? "node-to-segment" : "node pairs") +
            ", mu = " +
            (mu == 0.5 ? std::string("0.5") : std::to_string(int(mu))) +
            (converged ? "" : ", default sweeps");
          const ContactLaws laws = laws_with(mu, converged);
          // Converged sweeps give the exact answer to round-off; the default
          // stopping rule leaves at most its tolerance of the approach.
          const double    accuracy = converged ? 1e-6 : laws.tolerance;
          ContactSurfaces contact(laws, strip.view);
          Dynamics        run(contact, upper_block_masses(n, m), dt);
          for (unsigned int face = 0; face < n; ++face)
            for (unsigned int pair = 0; pair < 2; ++pair)
              contact.register_failed_pair(face, pair);
          move_upper(run.u, n, offset, vy * dt / 3);
          for (unsigned int k = 0; k < n; ++k)
            for (const unsigned int node : {2u, 6u})
              {
                run.v[8 * k + node]     = vx;
                run.v[8 * k + node + 1] = -vy;
              }
          const double kinetic_0    = run.kinetic();
          double       worst_ledger = 0;
          for (unsigned int step = 0; step < 40; ++step)
            {
              run.step();
              worst_ledger = std::max(worst_ledger,
                                      std::abs(run.kinetic() + run.friction +
                                               run.normal_loss - kinetic_0) /
                                        kinetic_0);
            }
          double       worst_vy = 0, worst_vx = 0, lowest = 0;
          const double vx_after = mu * vy < vx ? vx - mu * vy : 0.; // Coulomb
          for (unsigned int k = 0; k < n; ++k)
            for (const unsigned int node : {2u, 6u})
              {
                worst_vy =
                  std::max(worst_vy, std::abs(run.v[8 * k + node + 1]));
                worst_vx =
                  std::max(worst_vx, std::abs(run.v[8 * k + node] - vx_after));
                lowest = std::min(lowest, run.u[8 * k + node + 1]);
              }
          const double loss = 0.5 * n_nodes * m * vy * vy;
          const double heat =
            0.5 * n_nodes * m * (vx * vx - vx_after * vx_after);
          std::cout << name << ": normal loss / (m v_y^2 / 2) = "
                    << rounded(run.normal_loss / loss, 6) << ", heat / exact = "
                    << (heat > 0 ? rounded(run.friction / heat, 6) : 0.)
                    << "\n";
          check(worst_vy < accuracy * vy, name + ": normal velocity stopped");
          check(worst_vx < accuracy * vy,
                name + ": tangential velocity by Coulomb");
          check(relative_error(run.normal_loss, loss) < accuracy,
                name + ": normal loss m v_y^2 / 2");
          check(heat == 0 ? std::abs(run.friction) < 1e-12 * kinetic_0 :
                            relative_error(run.friction, heat) < accuracy,
                name + ": frictional heat");
          check(-lowest < accuracy * h,
                name + ": penetration below the "
                       "accuracy times h");
          check(worst_ledger < 1e-12, name + ": ledger constant");
        }
  return pbx_tests::exit_code();
}
