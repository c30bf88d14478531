// Failed pairs held in compression (CohesiveForces::hold_failed_pairs(),
// doc/contact.md "Chains of held pairs"). One binder face failed at t = 0,
// its nodes thrown together normal to it, each pair at its own speed, in
// the central-difference step. Held, a failed pair is the intact faces'
// penalty K0 in compression and nothing in tension: it must push back
// with T_n = K0 Delta_n, penetrate at most 2 v0 / omega (omega^2 = 2 K0 w /
// m, the pair's frequency), rebound with its speed less the booked crossing
// loss, and keep the ledger (kinetic + recoverable + crossing loss) closed
// to round-off at every step. Released at its deepest penetration, it
// carries nothing from the next evaluation on and books the energy it held
// as released: K0 w Delta_n^n Delta_n^{n+1} / 2, its energy at the last
// evaluation less the trapezoidal work of its force over the step (with
// K0 w (Delta_n^{n+1})^2 / 2, the energy at the release, the ledger missed
// 2.6 % of the kinetic energy at a tenth of the stable step). Without
// hold_failed_pairs() (contact off) a failed pair carries nothing: the nodes
// pass through each other.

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
  constexpr double       h       = 30e-6;  // face length (m)
  constexpr double       m       = 8.1e-7; // mass of each node (kg/m)
  constexpr double       v0[2]   = {5, 3}; // speed of the nodes of a pair
  constexpr unsigned int n_steps = 40;     // at the stable step

  using Motion = pbx_tests::FaceMotion;

  double
  kinetic(const Motion &s, const double dt)
  {
    return pbx_tests::shadow_kinetic(s, m, dt);
  }

  double
  gap(const Motion &s, const unsigned int pair)
  {
    return s.u[4 * pair + 3] - s.u[4 * pair + 1];
  }

  double
  gap_rate(const Motion &s, const unsigned int pair)
  {
    return s.v[4 * pair + 3] - s.v[4 * pair + 1];
  }

  struct Result
  {
    double deepest[2]       = {0, 0}; //!< largest penetration (m)
    double rate_after[2]    = {0, 0}; //!< gap rate at the end (m/s)
    double worst_ledger     = 0;      //!< |ledger - E0| / E0
    double crossing_loss    = 0;      //!< J/m
    double released         = 0;      //!< J/m
    double held_at_release  = 0;      //!< K0 Delta_n^2 w / 2 summed (J/m)
    double first_force      = 0;      //!< f_y of a+ at the first contact
    double first_expected   = 0;      //!< K0 |Delta_n| w there
    double force_after_free = 0;      //!< largest |f| after the release
  };

  /** Throw the nodes together and step at @p safety times the stable step
   * of a pair in compression; @p hold: hold_failed_pairs(); @p release:
   * release both pairs at the deepest penetration of pair 0. */
  Result
  run(const CohesiveLaws &laws,
      const double        safety,
      const bool          hold,
      const bool          release)
  {
    const BilinearLaw        &law   = laws.law(matrix);
    const pbx::Mesh::FlatMesh mesh  = pbx_tests::single_face_mesh(h, matrix);
    const double              w     = 0.5 * h;
    const double              k0    = law.compression_stiffness();
    const double              omega = std::sqrt(2 * k0 * w / m);
    const double              dt    = safety * 2 / omega;

    CohesiveForces faces;
    faces.initialize(mesh, laws);
    if (hold)
      faces.hold_failed_pairs();
    Motion s;
    for (unsigned int pair = 0; pair < 2; ++pair)
      {
        s.v[4 * pair + 1] = v0[pair]; // minus up
        s.v[4 * pair + 3] = -v0[pair];
      }
    Result     r;
    double     recoverable = 0;
    const auto evaluate    = [&]() {
      std::fill(std::begin(s.f), std::end(s.f), 0.);
      const auto e = faces.add_forces<true>(mesh, laws, s.u, s.f);
      r.crossing_loss += e.crossing_loss;
      r.released += e.released;
      recoverable = e.recoverable;
    };
    evaluate();
    const double e0       = kinetic(s, dt);
    bool         released = false, touched = false;
    for (unsigned int n = 0; n < n_steps / safety; ++n)
      {
        for (unsigned int i = 0; i < 8; ++i)
          {
            s.v[i] += 0.5 * dt * s.f[i] / m;
            s.u[i] += dt * s.v[i];
          }
        // The deepest penetration of pair 0: it stops approaching.
        if (release && !released && gap(s, 0) < 0 && gap_rate(s, 0) >= 0)
          {
            released = true;
            for (unsigned int pair = 0; pair < 2; ++pair)
              {
                faces.release_pair(0, pair);
                r.held_at_release += w * law.compression_energy(gap(s, pair));
              }
          }
        evaluate();
        if (!touched && gap(s, 0) < 0)
          {
            touched          = true;
            r.first_force    = s.f[3];
            r.first_expected = -k0 * gap(s, 0) * w;
          }
        if (released)
          for (unsigned int i = 0; i < 8; ++i)
            r.force_after_free = std::max(r.force_after_free, std::abs(s.f[i]));
        for (unsigned int i = 0; i < 8; ++i)
          s.v[i] += 0.5 * dt * s.f[i] / m;
        for (unsigned int pair = 0; pair < 2; ++pair)
          r.deepest[pair] = std::max(r.deepest[pair], -gap(s, pair));
        const double e =
          kinetic(s, dt) + recoverable + r.crossing_loss + r.released;
        r.worst_ledger = std::max(r.worst_ledger, std::abs(e - e0) / e0);
      }
    for (unsigned int pair = 0; pair < 2; ++pair)
      r.rate_after[pair] = gap_rate(s, pair);
    return r;
  }
} // namespace

int
main()
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  prm.enter_subsection("Cohesive law");
  prm.set("Initially failed fraction", "1");
  prm.leave_subsection();
  const CohesiveLaws laws(prm);
  const double       k0 = laws.law(matrix).compression_stiffness();
  const double       w  = 0.5 * h;
  const double omega = std::sqrt(2 * k0 * w / m); // Delta'' = -2 w K0 Delta/m

  // Held, at a tenth of the stable step: an elastic rebound.
  const Result held = run(laws, 0.1, true, false);
  std::cout << "held: first force / (K0 |Delta_n| w) "
            << rounded(held.first_force / held.first_expected, 12) << "\n";
  check(std::abs(held.first_force / held.first_expected - 1) < 1e-12,
        "a held failed pair in compression pushes back with K0 Delta_n w");
  double e0 = 0;
  for (unsigned int pair = 0; pair < 2; ++pair)
    {
      const double bound = 2 * v0[pair] / omega;
      std::cout << "  pair " << pair << ": deepest penetration / (2 v0/omega) "
                << rounded(held.deepest[pair] / bound, 3)
                << ", gap rate after / before "
                << rounded(held.rate_after[pair] / (2 * v0[pair]), 3) << "\n";
      check(held.deepest[pair] > 0.9 * bound &&
              held.deepest[pair] < 1.1 * bound,
            "pair " + std::to_string(pair) +
              " penetrates as deep as the penalty lets it");
      check(held.rate_after[pair] > 0.9 * 2 * v0[pair] &&
              held.rate_after[pair] <= 2 * v0[pair] * (1 + 1e-12),
            "pair " + std::to_string(pair) +
              " rebounds, with no more than its speed");
      e0 += m * v0[pair] * v0[pair] * 2;
    }
  std::cout << "  crossing loss " << rounded(100 * held.crossing_loss / e0, 2)
            << " % of the kinetic energy; ledger "
            << (held.worst_ledger < 1e-12 ? "closes to below 1e-12" :
                                            "does not close to 1e-12")
            << "\n";
  check(held.crossing_loss >= 0, "the crossings lose energy, create none");
  check(held.worst_ledger < 1e-12, "the ledger closes at every step");

  // At 0.8 of the stable step (the solver's default) the pair is in
  // compression for about two steps and the crossings lose much more, but
  // never create energy.
  const Result coarse = run(laws, 0.8, true, false);
  std::cout << "held at 0.8 of the stable step: crossing loss "
            << rounded(100 * coarse.crossing_loss / e0, 2)
            << " % of the kinetic energy, gap rate after / before "
            << rounded(coarse.rate_after[0] / (2 * v0[0]), 2) << ", "
            << rounded(coarse.rate_after[1] / (2 * v0[1]), 2) << "; ledger "
            << (coarse.worst_ledger < 1e-12 ? "closes to below 1e-12" :
                                              "does not close to 1e-12")
            << "\n";
  check(coarse.crossing_loss >= 0 && coarse.rate_after[0] > 0 &&
          coarse.rate_after[0] <= 2 * v0[0] && coarse.rate_after[1] > 0 &&
          coarse.rate_after[1] <= 2 * v0[1] && coarse.worst_ledger < 1e-12,
        "at the solver's step: a rebound with loss, the ledger closed");

  // Released at the deepest penetration.
  const Result freed = run(laws, 0.1, true, true);
  std::cout << "released: energy booked / held at the release "
            << rounded(freed.released / freed.held_at_release, 12)
            << ", largest force after it " << freed.force_after_free
            << " N/m\n";
  check(freed.held_at_release > 0 &&
          std::abs(freed.released / freed.held_at_release - 1) < 0.05,
        "the release books the compression energy it held, within one step's "
        "motion");
  check(freed.force_after_free == 0, "a released pair carries nothing");
  check(freed.worst_ledger < 1e-12,
        "the ledger closes at every step with the release (the force dropped "
        "books K0 w Delta_n^n Delta_n^{n+1} / 2)",
        std::to_string(freed.worst_ledger));

  // Not held (contact off): the nodes pass through each other.
  const Result free = run(laws, 0.1, false, false);
  std::cout << "not held: gap rate after / before "
            << rounded(free.rate_after[0] / (-2 * v0[0]), 12) << ", "
            << rounded(free.rate_after[1] / (-2 * v0[1]), 12) << "\n";
  check(free.rate_after[0] == -2 * v0[0] && free.rate_after[1] == -2 * v0[1],
        "without hold_failed_pairs() a failed pair carries nothing");
  return pbx_tests::exit_code();
}
