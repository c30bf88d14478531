// Contact module: a block sliding on a fixed block. The upper nodes (mass m
// each, no bulk) of a periodic strip of four failed horizontal faces are
// pressed down by q and pulled along by p = 2 mu q per node, from rest and in
// touch. The exact solution of Coulomb sliding: the normal impulse per node
// and step is q dt, the friction force mu q, the sliding velocity
// v_x(t) = (p - mu q) t / m and the frictional work mu q x per node. The
// block slides over 2.5 face lengths, so the node pairs hand over to
// node-to-segment contact (after half a face length), which carries it
// across the segment ends and the periodic side. Checked at every step: v_x
// within one friction impulse of the exact value, penetration below 1e-6 h
// (what the Jacobi sweeps leave of the coupled node-to-segment constraints),
// the fixed block takes the load, and the ledger (external work = kinetic
// energy + frictional heat + normal loss) closes to round-off.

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
  const unsigned int n = 4;
  const double       h = 30e-6, mu = 0.5;
  const double       m = 1e-7, q = 1., p = 2 * mu * q, dt = 1e-9;
  const Strip        strip(n, h, pbx::Cohesive::grain);
  const ContactLaws  laws = laws_with(mu);

  ContactSurfaces contact(laws, strip.view);
  Dynamics        run(contact, upper_block_masses(n, m), dt);
  load_upper(run.load, n, p, -q);
  run.step();
  check(!contact.active() && contact.statistics().segments == 0 && run.u[3] < 0,
        "nothing set up before the first failure, and no contact");
  for (unsigned int face = 0; face < n; ++face)
    for (unsigned int pair = 0; pair < 2; ++pair)
      contact.register_failed_pair(face, pair);
  run.u        = 0;
  run.v        = 0;
  run.external = 0;

  const double a        = (p - mu * q) / m;
  double worst_velocity = 0, worst_support = 0, worst_ledger = 0, lowest = 0;
  bool   handed_over = false, nts_closed = true;
  unsigned int steps = 0;
  for (double t = dt; run.u[2] < 2.5 * h; t += dt, ++steps)
    {
      run.step();
      for (unsigned int k = 0; k < n; ++k)
        for (const unsigned int node : {2u, 6u})
          {
            worst_velocity =
              std::max(worst_velocity, std::abs(run.v[8 * k + node] - a * t));
            lowest = std::min(lowest, run.u[8 * k + node + 1]);
          }
      if (steps > 0)
        worst_support =
          std::max(worst_support,
                   relative_error(-run.support_y, 2 * n * q * dt));
      worst_ledger = std::max(worst_ledger,
                              std::abs(run.external - run.kinetic() -
                                       run.friction - run.normal_loss) /
                                run.external);
      if (contact.pair_released(0, 0))
        {
          handed_over = true;
          nts_closed &= contact.statistics().closed_slaves > 0;
        }
    }
  const double x = run.u[2];
  std::cout << "slid " << rounded(x / h, 3) << " h in " << steps << " steps\n"
            << "worst |v_x - a t| / (mu q dt / m) = "
            << rounded(worst_velocity / (mu * q * dt / m), 2) << "\n"
            << "frictional work / (2 n mu q x) = "
            << rounded(run.friction / (2 * n * mu * q * x), 4) << "\n";
  check(worst_velocity <= mu * q * dt / m,
        "v_x = (p - mu q) t / m within one friction impulse");
  check(relative_error(run.friction, 2 * n * mu * q * x) < 1e-3,
        "frictional work = mu q x per node");
  // The coupled node-to-segment constraints are solved by a fixed number of
  // Jacobi sweeps: what they leave is held, not pushed out.
  std::cout << "largest penetration / h = " << rounded(-lowest / h, 1) << "\n";
  check(-lowest < 1e-6 * h, "penetration below 1e-6 h");
  check(worst_support < 1e-5,
        "the fixed block takes the load (to the sweeps' convergence)");
  check(worst_ledger < 1e-10,
        "ledger closes at every step",
        std::to_string(worst_ledger));
  check(handed_over && contact.statistics().closed_pairs == 0 && nts_closed,
        "pairs handed over to node-to-segment contact");
  check(contact.step_ledger().friction.work[pbx::Cohesive::matrix] == 0 &&
          contact.step_ledger().friction.work[pbx::Cohesive::interface] == 0 &&
          contact.step_ledger().friction.work[pbx::Cohesive::grain] > 0,
        "booked as grain");
  return pbx_tests::exit_code();
}
