// Time-temperature superposition: a load history run at temperature T2 with
// every time step scaled by A_T(T2)/A_T(T1) gives the same stresses, stored
// energy and dissipation as the run at T1 (the law sees only reduced time).
// Also checks the WLF shift factor itself.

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
  /**
   * F at load parameter u in [0, 1]: loading with stretch, shear and a
   * volume change to u = 0.4, hold to 0.6, unload to 1, all while turning.
   */
  void
  deformation(const double u, double *F)
  {
    const double a     = u < 0.4 ? u / 0.4 : (u < 0.6 ? 1. : (1. - u) / 0.4);
    const double U[4]  = {1 - 0.08 * a, 0.05 * a, 0.05 * a, 1 + 0.03 * a};
    const double theta = 0.7 * u;
    const double c = std::cos(theta), s = std::sin(theta);
    F[0] = c * U[0] - s * U[2];
    F[1] = c * U[1] - s * U[3];
    F[2] = s * U[0] + c * U[2];
    F[3] = s * U[1] + c * U[3];
  }

  struct History
  {
    std::vector<double> P;
    double              stored;
    double              dissipated;
  };

  History
  run(const Viscoelastic &law, const double T, const double duration)
  {
    MaterialPoint      point(law, T);
    History            result;
    const unsigned int n_steps = 2000;
    for (unsigned int k = 1; k <= n_steps; ++k)
      {
        double F[4];
        deformation(double(k) / n_steps, F);
        point.step(duration / n_steps, F);
        result.P.insert(result.P.end(), point.P, point.P + 4);
      }
    result.stored     = point.stored;
    result.dissipated = point.dissipated;
    return result;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(10);
  const auto          law_ptr = make_law();
  const Viscoelastic &law     = dynamic_cast<const Viscoelastic &>(*law_ptr);

  // The shift factor.
  std::cout << "log10 A_T: ";
  for (const double T : {233., 273., 292., 296., 350.})
    std::cout << T << " K: "
              << pbx_tests::rounded(std::log10(law.shift_factor(T)), 6)
              << (T == 350. ? "\n" : ", ");
  pbx_tests::check(law.shift_factor(292.) == 1., "A_T(T0) = 1");
  pbx_tests::check(pbx_tests::relative_error(std::log10(law.shift_factor(296.)),
                                             -6.5 * 4. / 124.) < 1e-14,
                   "log10 A_T(296 K) = -6.5 * 4/124");

  // Reference run at 296 K over 2 us; the same reduced history at other
  // temperatures.
  const double  T1        = 296.;
  const double  duration1 = 2e-6;
  const History reference = run(law, T1, duration1);
  double        P_max     = 0;
  for (const double p : reference.P)
    P_max = std::max(P_max, std::abs(p));
  std::cout << "296 K, 2 us: stored/(dissipated) = "
            << pbx_tests::rounded(reference.stored / reference.dissipated, 6)
            << std::endl;
  for (const double T2 : {233., 260., 320.})
    {
      const double duration2 =
        duration1 * law.shift_factor(T2) / law.shift_factor(T1);
      const History other = run(law, T2, duration2);
      double        diff  = 0;
      for (unsigned int i = 0; i < other.P.size(); ++i)
        diff = std::max(diff, std::abs(other.P[i] - reference.P[i]));
      std::cout << "T = " << T2 << " K, duration/2 us = "
                << pbx_tests::rounded(duration2 / duration1, 6) << std::endl;
      pbx_tests::check(diff < 1e-10 * P_max,
                       "  same stress history",
                       "max |dP|/max |P| = " + std::to_string(diff / P_max));
      pbx_tests::check(
        pbx_tests::relative_error(other.stored, reference.stored) < 1e-10 &&
          pbx_tests::relative_error(other.dissipated, reference.dissipated) <
            1e-10,
        "  same stored and dissipated energy");
      // Without the scaling the curves differ: the check can tell.
      const History unscaled = run(law, T2, duration1);
      double        diff2    = 0;
      for (unsigned int i = 0; i < other.P.size(); ++i)
        diff2 = std::max(diff2, std::abs(unscaled.P[i] - reference.P[i]));
      pbx_tests::check(diff2 > 1e-3 * P_max, "  unscaled run differs");
    }
  return pbx_tests::exit_code();
}
