// Contact module: sticking. The upper nodes (mass m, no bulk) of a periodic
// strip of failed faces are pressed down by q and pulled along by p below
// the Coulomb limit mu q: the block must not move at all, nothing is
// dissipated, and the fixed block takes the whole load, normal and
// tangential (the impulses on the fixed dofs add up to (p, -q) dt per node
// and step; the upper block sticks to what the Jacobi sweeps of the coupled
// node-to-segment constraints leave, below 1e-6 h). The same holds when the
// block has slid by 0.6 face lengths before, so that node-to-segment contact
// holds it. Above the limit (p = 1.2 mu q) it slides.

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
  const unsigned int n = 3;
  const double       h = 30e-6, mu = 0.5, m = 1e-7, q = 1., dt = 1e-9;
  const Strip        strip(n, h, pbx::Cohesive::grain);
  const ContactLaws  laws = laws_with(mu);

  for (const double offset : {0., 0.6 * h})
    for (const double ratio : {0.8, 1.2})
      {
        const std::string name =
          std::string(offset > 0 ? "node-to-segment" : "node pairs") +
          ", p / (mu q) = " + std::to_string(ratio).substr(0, 3);
        ContactSurfaces contact(laws, strip.view);
        Dynamics        run(contact, upper_block_masses(n, m), dt);
        for (unsigned int face = 0; face < n; ++face)
          for (unsigned int pair = 0; pair < 2; ++pair)
            contact.register_failed_pair(face, pair);
        move_upper(run.u, n, offset, 0.);
        const double p = ratio * mu * q;
        load_upper(run.load, n, p, -q);
        // The ledger of the first step books the shadow work of the start
        // from rest; count from the second step on.
        run.step();
        const double       friction_0 = run.friction, loss_0 = run.normal_loss;
        double             support_x = 0, support_y = 0, largest_motion = 0;
        const unsigned int n_steps = 2000;
        for (unsigned int step = 1; step < n_steps; ++step)
          {
            run.step();
            support_x += run.support_x;
            support_y += run.support_y;
          }
        const double impulse = 2 * n * (n_steps - 1) * dt;
        const double worst_support =
          std::max(relative_error(-support_y, q * impulse),
                   relative_error(support_x, p * impulse));
        const double friction = run.friction - friction_0;
        const double loss     = run.normal_loss - loss_0;
        for (unsigned int k = 0; k < n; ++k)
          for (const unsigned int node : {2u, 6u})
            largest_motion = std::max({largest_motion,
                                       std::abs(run.u[8 * k + node] - offset),
                                       std::abs(run.u[8 * k + node + 1])});
        std::cout << name << ": motion / h = " << rounded(largest_motion / h, 1)
                  << ", friction / (mu q u_x) = "
                  << (ratio < 1 ? 0. :
                                  rounded(run.friction / (2 * n * mu * q *
                                                          (run.u[2] - offset)),
                                          4))
                  << "\n";
        if (ratio < 1)
          {
            // (to what the Jacobi sweeps leave of the coupled
            // node-to-segment constraints)
            check(largest_motion < 1e-6 * h,
                  name + ": the block sticks",
                  std::to_string(largest_motion / h));
            // against the work p h of the load over one element: at most
            // the work of the load on the creep of 1e-6 h
            const double scale = 2 * n * p * h;
            const double dissipated =
              (std::abs(friction) + std::abs(loss)) / scale;
            std::cout << name << ": dissipated / (p h) = "
                      << rounded(dissipated < 1e-15 ? 0. : dissipated, 1)
                      << "\n";
            check(dissipated < 1e-6, name + ": nothing dissipated");
            check(worst_support < 1e-6,
                  name + ": the fixed block takes (p, -q) per node",
                  std::to_string(worst_support));
          }
        else
          check(run.u[2] - offset > 0.01 * h &&
                  relative_error(run.friction,
                                 2 * n * mu * q * (run.u[2] - offset)) < 1e-2,
                name + ": slides with friction mu q");
      }
  return pbx_tests::exit_code();
}
