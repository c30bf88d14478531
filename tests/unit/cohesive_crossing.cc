// Damaged faces crossing Delta_n = 0 in the central-difference step
// (CohesiveForces, doc/theory.md). One binder face of two node pairs with
// a stiff law (eta0 = 1e-5), its nodes thrown apart normal to it so that
// each pair softens to lambda_max of about 0.3-0.6 and then rings between
// the secant K_s = K0 eta0/eta in tension and the penalty K0 in
// compression, crossing zero tens of times. Between crossings each pair is
// linear, so the trapezoidal work of the step is exact and only the
// crossings can make the mechanical energy (kinetic + recoverable +
// fracture) drift. The kinetic energy is the one the central-difference
// step keeps exactly, m v^{n-1/2} . v^{n+1/2} / 2 = m |v^n|^2 / 2 -
// dt^2 |f^n|^2 / (8 m) (with m |v^n|^2 / 2 alone the ledger of a stiff
// pair in compression would be off by (omega dt)^2 / 8 of its energy). With the
// law's tractions alone it grows (the opening crossings create energy); the
// face kernel must never create any, and with its booked crossing loss the
// ledger must close to round-off.

#include <pbx/cohesive/cohesive_forces.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>

#include "../single_face.h"
#include "../tests.h"

using namespace pbx::Cohesive;
using pbx_tests::check;
using pbx_tests::rounded;

namespace
{
  constexpr double       h       = 30e-6;    // face length (m)
  constexpr double       m       = 8.1e-7;   // mass of each node (kg/m)
  constexpr double       v0[2]   = {52, 45}; // speed of the nodes of a pair
  constexpr unsigned int n_steps = 200000;

  using Motion = pbx_tests::FaceMotion;

  // Pairs (a-, a+, b-, b+), x then y: the minus nodes move down, the plus
  // nodes up.
  void
  throw_apart(Motion &s)
  {
    for (unsigned int pair = 0; pair < 2; ++pair)
      {
        s.v[4 * pair + 1] = -v0[pair];
        s.v[4 * pair + 3] = v0[pair];
      }
  }

  double
  kinetic(const Motion &s, const double dt)
  {
    return pbx_tests::shadow_kinetic(s, m, dt);
  }
} // namespace

int
main()
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  prm.enter_subsection("Cohesive law");
  prm.set("Eta0", "1e-5");
  prm.leave_subsection();
  const CohesiveLaws laws(prm);
  const BilinearLaw &law = laws.law(matrix);

  const pbx::Mesh::FlatMesh mesh = pbx_tests::single_face_mesh(h, matrix);

  // Stable step of a pair in compression: omega^2 = K0 w / (m/2).
  const double omega = std::sqrt(2 * law.compression_stiffness() * 0.5 * h / m);
  const double dt    = 0.8 * 2 / omega;

  // The law's tractions alone, each pair on its own (the same motion:
  // normal only, so the face does not turn and the pairs do not couple).
  double law_gain = 0;
  {
    double e0 = 0, e_max = 0;
    for (unsigned int pair = 0; pair < 2; ++pair)
      {
        // relative motion: Delta'' = -2 w T_n(Delta) / m
        double       lambda = 0, delta = 0, rate = 2 * v0[pair], tn, tt;
        const double w = 0.5 * h;
        law.traction(delta, 0, lambda, tn, tt);
        double e_start = 0.25 * m * rate * rate, e_end = e_start;
        bool   settled = false;
        for (unsigned int n = 0; n < n_steps; ++n)
          {
            rate += 0.5 * dt * (-2 * w * tn / m);
            delta += dt * rate;
            const double lambda_old = lambda;
            law.traction(delta, 0, lambda, tn, tt);
            rate += 0.5 * dt * (-2 * w * tn / m);
            const double e =
              0.25 * m * rate * rate - dt * dt * w * w * tn * tn / (4 * m) +
              w * (0.5 * tn * delta + law.dissipated_energy(lambda));
            if (!settled && delta < 0 && lambda == lambda_old)
              {
                settled = true; // damage is done: the ringing starts
                e_start = e;
              }
            e_end = e;
          }
        e0 += e_start;
        e_max += e_end;
      }
    law_gain = (e_max - e0) / e0;
  }

  // The face kernel.
  CohesiveForces faces;
  faces.initialize(mesh, laws);
  Motion s;
  throw_apart(s);
  const double w             = 0.5 * h;
  double       crossing_loss = 0, recoverable = 0;
  const auto   evaluate = [&]() {
    std::fill(std::begin(s.f), std::end(s.f), 0.);
    const auto e = faces.add_forces<true>(mesh, laws, s.u, s.f);
    crossing_loss += e.crossing_loss;
    recoverable = e.recoverable;
  };
  evaluate();
  double reference = -1, reference_loss = 0, worst_gain = 0, worst_ledger = 0;
  double last_gap[2]                      = {0, 0};
  unsigned int          opening_crossings = 0, closing_crossings = 0;
  std::array<double, 2> state_before  = {{0, 0}};
  bool                  compressed[2] = {false, false};
  for (unsigned int n = 0; n < n_steps; ++n)
    {
      for (unsigned int i = 0; i < 8; ++i)
        {
          s.v[i] += 0.5 * dt * s.f[i] / m;
          s.u[i] += dt * s.v[i];
        }
      evaluate();
      for (unsigned int i = 0; i < 8; ++i)
        s.v[i] += 0.5 * dt * s.f[i] / m;
      const auto  &states   = faces.states();
      const auto   fracture = w * (law.dissipated_energy(states[0]) +
                                 law.dissipated_energy(states[1]));
      const double e        = kinetic(s, dt) + recoverable + fracture;
      for (unsigned int pair = 0; pair < 2; ++pair)
        {
          const double gap = s.u[4 * pair + 3] - s.u[4 * pair + 1];
          if (n > 0 && (gap < 0) != (last_gap[pair] < 0))
            ++(gap < 0 ? closing_crossings : opening_crossings);
          last_gap[pair] = gap;
        }
      // From the step at which both pairs have been in compression with
      // the damage done on.
      for (unsigned int pair = 0; pair < 2; ++pair)
        compressed[pair] = compressed[pair] || last_gap[pair] < 0;
      const bool settled = states[0] == state_before[0] &&
                           states[1] == state_before[1] && compressed[0] &&
                           compressed[1];
      state_before = {{states[0], states[1]}};
      if (reference < 0 && settled)
        {
          reference      = e;
          reference_loss = crossing_loss;
        }
      if (reference > 0)
        {
          worst_gain = std::max(worst_gain, (e - reference) / reference);
          worst_ledger =
            std::max(worst_ledger,
                     std::abs(e + crossing_loss - reference_loss - reference) /
                       reference);
        }
    }
  const auto &states = faces.states();
  std::cout << "lambda_max of the pairs: " << rounded(states[0], 3) << ", "
            << rounded(states[1], 3) << "\n"
            << "crossings: "
            << (std::min(opening_crossings, closing_crossings) > 1000 ?
                  "over 1000" :
                  "at most 1000")
            << " each way\n"
            << "law's tractions alone: energy gain after the damage "
            << rounded(100 * law_gain, 2) << " %\n"
            << "face kernel: largest gain over the energy after the damage "
            << (worst_gain < 1e-12 ? "below 1e-12" : "above 1e-12")
            << ", ledger with the crossing loss closes to "
            << (worst_ledger < 1e-11 ? "below 1e-11" : "above 1e-11") << "\n"
            << "crossing loss booked: "
            << rounded(100 * (crossing_loss - reference_loss) / reference, 2)
            << " % of the energy after the damage\n";
  check(states[0] > 0.1 && states[0] < 0.9 && states[1] > 0.1 &&
          states[1] < 0.9,
        "both pairs damaged, neither failed");
  check(opening_crossings >= 10 && closing_crossings >= 10,
        "at least ten crossings each way");
  check(law_gain > 1e-3, "the law's tractions alone create energy");
  check(worst_gain < 1e-12, "the face kernel creates none");
  check(worst_ledger < 1e-11, "the ledger closes with the crossing loss");
  return pbx_tests::exit_code();
}
