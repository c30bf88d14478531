// Energy balance over a loading-unloading cycle with stretch, shear, volume
// change and rotation, driven through F directly with non-uniform steps
// (some branches have tau_i A_T close to the step):
//   work in = stored + dissipated  to 1e-8 relative,
// with the work computed from the law's outputs P_n by the midpoint rule of
// the update, sum_n P_mid : (F_{n+1} - F_n), P_mid = tau_mid F_mid^{-T},
// tau_mid = (Q tau_n Q^T + tau_{n+1})/2 (MaterialPoint::step). The law's
// dissipation of a step is this work minus the change of the stored energy;
// for the hydrostatic part and G_inf the two are equal identically, so only
// the Prony branches dissipate. The test checks that the outputs, the
// history and the test's own bookkeeping agree, that the dissipation
// converges to the physical one (a 16 times finer run), that the plain
// trapezoidal rule 1/2 (P_n + P_{n+1}) : dF of the explicit solver differs
// from it only at second order in the step, and that an end-point rate
// bookkeeping sum dt s:s/(2 G tau A_T) does not close the balance.

#include <pbx/material/viscoelastic.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <tests.h>
#include <vector>

#include "viscoelastic_tools.h"

using namespace pbx::Material;
using namespace viscoelastic_tests;

namespace
{
  /** Load parameter a(t) in [0, 1]: up over 1 us, down over 1 us. */
  void
  deformation(const double t, double *F)
  {
    const double a     = t < 1e-6 ? t / 1e-6 : std::max(0., 2. - t / 1e-6);
    const double U[4]  = {1 - 0.15 * a, 0.1 * a, 0.1 * a, 1 + 0.05 * a};
    const double theta = 0.8 * a + 0.3 * t / 1e-6;
    const double c = std::cos(theta), s = std::sin(theta);
    F[0] = c * U[0] - s * U[2];
    F[1] = c * U[1] - s * U[3];
    F[2] = s * U[0] + c * U[2];
    F[3] = s * U[1] + c * U[3];
  }

  struct Result
  {
    double work, work_trapezoid, stored, dissipated, history_dissipated,
      history_stored, rate_bookkeeping;
  };

  Result
  run(const Viscoelastic &law, const double T, const unsigned int refine)
  {
    MaterialPoint point(law, T);
    const auto   &p           = law.get_parameters();
    const double  A           = law.shift_factor(T);
    double        rate_booked = 0;
    // Steps cycling through 0.3, 0.7, 1.3 and 2.9 ns (divided by refine).
    const double steps[] = {0.3e-9, 0.7e-9, 1.3e-9, 2.9e-9};
    unsigned int n       = 0;
    while (point.time < 2e-6)
      {
        const double dt =
          std::min(steps[(n++ / refine) % 4] / refine, 2e-6 - point.time);
        double F[4];
        deformation(point.time + dt, F);
        point.step(dt, F);
        // End-point rate bookkeeping, branch stresses read from the history
        // (no folding in this run).
        const double *h = point.history.data();
        for (unsigned int i = 0; i < p.moduli.size(); ++i)
          {
            const auto branch = [&](const unsigned int k) {
              return h[law.history_index(0, law.branch_offset(k) + i)];
            };
            const double m = branch(0), d = branch(1), q = branch(2);
            rate_booked += dt * (6 * m * m + 2 * d * d + 2 * q * q) /
                           (2 * p.moduli[i] * p.relaxation_times[i] * A);
          }
      }
    return {point.work,
            point.work_trapezoid,
            point.stored,
            point.dissipated,
            law.accumulated_dissipation(point.history.data(), 0),
            law.stored_energy(point.history.data(), 0),
            rate_booked};
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(10);
  const auto          law_ptr = make_law("set Fold fast branches = false\n");
  const Viscoelastic &law     = dynamic_cast<const Viscoelastic &>(*law_ptr);

  for (const double T : {296., 260.})
    {
      const Result r = run(law, T, 1);
      std::cout << "T = " << T << " K: stored/work = "
                << pbx_tests::rounded(r.stored / r.work, 6)
                << ", dissipated/work = "
                << pbx_tests::rounded(r.dissipated / r.work, 6) << std::endl;
      const double imbalance =
        std::abs(r.work - r.stored - r.dissipated) / r.work;
      pbx_tests::check(imbalance < 1e-8,
                       "  work = stored + dissipated",
                       "relative imbalance " + std::to_string(imbalance));
      pbx_tests::check(pbx_tests::relative_error(r.history_dissipated,
                                                 r.dissipated) < 1e-12 &&
                         pbx_tests::relative_error(r.history_stored, r.stored) <
                           1e-12,
                       "  history agrees with the outputs");
      pbx_tests::check(r.dissipated > 0, "  positive dissipation");

      const Result fine = run(law, T, 16);
      const double change =
        pbx_tests::relative_error(r.dissipated, fine.dissipated);
      pbx_tests::check(change < 1e-3,
                       "  dissipation as with 16x finer steps (0.1 %)",
                       "relative change " + std::to_string(change));

      const double trapezoid_difference =
        std::abs(r.work_trapezoid - r.work) / r.work;
      const double trapezoid_difference_fine =
        std::abs(fine.work_trapezoid - fine.work) / fine.work;
      pbx_tests::check(trapezoid_difference < 1e-3 &&
                         trapezoid_difference_fine < trapezoid_difference / 100,
                       "  trapezoidal work: second order difference");

      const double rate_imbalance =
        std::abs(r.work - r.stored - r.rate_bookkeeping) / r.work;
      std::cout << "  end-point rate bookkeeping: imbalance/work = "
                << pbx_tests::rounded(rate_imbalance, 2) << std::endl;
      pbx_tests::check(rate_imbalance > 1e-6,
                       "  end-point rate bookkeeping does not close");
    }
  return pbx_tests::exit_code();
}
