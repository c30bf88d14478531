// The Coulomb bound of a failed pair held in compression by its penalty
// (ContactSurfaces::set_pair_penalty(), doc/contact.md "Closed cracks carry
// compression"). One failed face of length h, both pairs penetrated by
// delta at the start of the step and not approaching, their plus nodes
// sliding at V along the face; nodes of mass m. The normal load is the
// penalty's, K0 w delta per pair over the step, so the friction impulse is
// bounded by F = mu dt w K0 delta whether or not the corrector pushes:
// - V below 2 F / m: the relative sliding is stopped exactly (stick), the
//   frictional heat is the relative kinetic energy m V^2 / 4 per pair;
// - V above: the relative velocity falls by exactly 2 F / m (slip), the
//   heat is F (V - F / m) per pair;
// - without a penalty (contact on its own) a pair that does not approach
//   is no constraint: nothing changes, nothing is heated.
// No normal impulse in any case.

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <string>

#include "../tests.h"
#include "contact_tools.h"

using namespace contact_tests;
using pbx_tests::check;
using pbx_tests::rounded;

namespace
{
  constexpr double h     = 30e-6;  // face length (m)
  constexpr double m     = 8.1e-7; // node mass (kg/m)
  constexpr double dt    = 1e-9;   // s
  constexpr double mu    = 0.5;
  constexpr double k0    = 3.84e15; // Pa/m
  constexpr double delta = 1e-8;    // penetration (m)

  struct Outcome
  {
    double rate[2]; //!< relative tangential velocity of each pair after (m/s)
    double heat;    //!< J/m
    double normal_loss;
  };

  Outcome
  slide(const double V, const bool penalty)
  {
    const Strip     strip(1, h, pbx::Cohesive::grain);
    ContactSurfaces contact(laws_with(mu), strip.view);
    if (penalty)
      contact.set_pair_penalty({{k0, k0, k0}});
    contact.register_failed_pair(0, 0);
    contact.register_failed_pair(0, 1);
    OneCorrection step(8, m, dt);
    // plus nodes (a+: 2, 3; b+: 6, 7) delta below their partners, sliding
    for (const unsigned int i : {3u, 7u})
      step.u[i] = -delta;
    for (const unsigned int i : {2u, 6u})
      {
        step.v[i] = V;
        step.u[i] = dt * V;
      }
    step.correct(contact);
    const auto &ledger = contact.step_ledger();
    return {{step.v[2] - step.v[0], step.v[6] - step.v[4]},
            ledger.friction.total(),
            ledger.normal_loss};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double F     = mu * dt * 0.5 * h * k0 * delta; // N s/m per pair
  const double limit = 2 * F / m; // the largest velocity change (m/s)

  const double  slow  = 0.5 * limit;
  const Outcome stick = slide(slow, true);
  std::cout << "V = 0.5 x 2F/m: sliding after / before "
            << rounded(stick.rate[0] / slow, 9) << ", "
            << rounded(stick.rate[1] / slow, 9) << "; heat / (m V^2 / 2) "
            << rounded(stick.heat / (0.5 * m * slow * slow), 9) << "\n";
  check(std::abs(stick.rate[0]) < 1e-12 * slow &&
          std::abs(stick.rate[1]) < 1e-12 * slow,
        "below the penalty's Coulomb bound the sliding stops");
  check(std::abs(stick.heat / (0.5 * m * slow * slow) - 1) < 1e-9,
        "the heat is the relative kinetic energy, m V^2 / 4 per pair");

  const double  fast = 3 * limit;
  const Outcome slip = slide(fast, true);
  std::cout << "V = 3 x 2F/m: velocity change / (2F/m) "
            << rounded((fast - slip.rate[0]) / limit, 9) << ", "
            << rounded((fast - slip.rate[1]) / limit, 9)
            << "; heat / (2 F (V - F/m)) "
            << rounded(slip.heat / (2 * F * (fast - F / m)), 9) << "\n";
  check(std::abs((fast - slip.rate[0]) / limit - 1) < 1e-9 &&
          std::abs((fast - slip.rate[1]) / limit - 1) < 1e-9,
        "above it the sliding slows by exactly mu dt w K0 delta x 2/m");
  check(std::abs(slip.heat / (2 * F * (fast - F / m)) - 1) < 1e-9,
        "the heat is F (V - F/m) per pair");

  const Outcome none = slide(fast, false);
  std::cout << "without a penalty: sliding after / before "
            << rounded(none.rate[0] / fast, 9) << ", heat " << none.heat
            << "\n";
  check(none.rate[0] == fast && none.rate[1] == fast && none.heat == 0,
        "without a penalty a pair that does not approach is left alone");
  check(stick.normal_loss == 0 && slip.normal_loss == 0 &&
          none.normal_loss == 0,
        "no normal impulse");
  return pbx_tests::exit_code();
}
