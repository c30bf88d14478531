// Objectivity: a pre-stressed binder element (stretch, shear and volume
// change, partly relaxed) is then either held at rest or turned rigidly,
// F = R(theta) F_pre, through several turns in small steps and through a few
// single steps of up to 170 degrees, while it keeps relaxing. The turned
// element has the same invariants of the Kirchhoff stress, the same
// stored energy and dissipation, and tau = R tau_rest R^T.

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
  const double pi = 3.14159265358979323846;

  void
  rotated(const double theta, const double *U, double *F)
  {
    const double c = std::cos(theta), s = std::sin(theta);
    F[0] = c * U[0] - s * U[2];
    F[1] = c * U[1] - s * U[3];
    F[2] = s * U[0] + c * U[2];
    F[3] = s * U[1] + c * U[3];
  }

  void
  run(const Viscoelastic &law, const std::vector<double> &angles)
  {
    const double  T = 296., dt = 1e-9;
    MaterialPoint rest(law, T), turned(law, T);
    // Pre-stress over 100 ns.
    const double U_end[4] = {1.12, 0.06, 0.06, 0.93};
    for (unsigned int k = 1; k <= 100; ++k)
      {
        const double a    = k / 100.;
        const double U[4] = {1 + a * (U_end[0] - 1),
                             a * U_end[1],
                             a * U_end[2],
                             1 + a * (U_end[3] - 1)};
        rest.step(dt, U);
        turned.step(dt, U);
      }
    double worst_invariant = 0, worst_component = 0, worst_energy = 0;
    for (const double theta : angles)
      {
        rest.step(dt, U_end);
        double F[4];
        rotated(theta, U_end, F);
        turned.step(dt, F);

        double a[4], b[4];
        law.kirchhoff_stress(rest.history.data(), 0, a);
        law.kirchhoff_stress(turned.history.data(), 0, b);
        const double scale =
          std::abs(a[0]) + std::abs(a[1]) + std::abs(a[2]) + std::abs(a[3]);
        // Invariants: trace, in-plane determinant, norm, tau_zz.
        const double inv_a[4] = {a[0] + a[1] + a[3],
                                 (a[0] * a[1] - a[2] * a[2]) / scale,
                                 std::sqrt(a[0] * a[0] + a[1] * a[1] +
                                           2 * a[2] * a[2] + a[3] * a[3]),
                                 a[3]};
        const double inv_b[4] = {b[0] + b[1] + b[3],
                                 (b[0] * b[1] - b[2] * b[2]) / scale,
                                 std::sqrt(b[0] * b[0] + b[1] * b[1] +
                                           2 * b[2] * b[2] + b[3] * b[3]),
                                 b[3]};
        for (unsigned int i = 0; i < 4; ++i)
          worst_invariant =
            std::max(worst_invariant, std::abs(inv_a[i] - inv_b[i]) / scale);
        // tau_turned = R tau_rest R^T.
        const double c = std::cos(theta), s = std::sin(theta);
        const double xx = c * c * a[0] - 2 * c * s * a[2] + s * s * a[1];
        const double yy = s * s * a[0] + 2 * c * s * a[2] + c * c * a[1];
        const double xy = c * s * (a[0] - a[1]) + (c * c - s * s) * a[2];
        worst_component = std::max({worst_component,
                                    std::abs(xx - b[0]) / scale,
                                    std::abs(yy - b[1]) / scale,
                                    std::abs(xy - b[2]) / scale});
        // The same stress from P: tau = P F^T.
        double tau_P[4];
        turned.kirchhoff(tau_P);
        worst_component = std::max({worst_component,
                                    std::abs(tau_P[0] - b[0]) / scale,
                                    std::abs(tau_P[1] - b[2]) / scale,
                                    std::abs(tau_P[2] - b[2]) / scale,
                                    std::abs(tau_P[3] - b[1]) / scale});
        worst_energy    = std::max(
          {worst_energy,
              pbx_tests::relative_error(turned.stored, rest.stored),
              pbx_tests::relative_error(turned.dissipated, rest.dissipated)});
      }
    pbx_tests::check(worst_invariant < 1e-12, "  invariants kept");
    pbx_tests::check(worst_component < 1e-12, "  tau = R tau_rest R^T");
    pbx_tests::check(worst_energy < 1e-12,
                     "  same stored energy and dissipation");
    // Relaxation went on meanwhile: the stress has changed.
    double a[4];
    law.kirchhoff_stress(rest.history.data(), 0, a);
    std::cout << "  deviatoric tau_xx at the end / at the start of the turn = "
              << pbx_tests::rounded((a[0] - (a[0] + a[1] + a[3]) / 3) /
                                      law.shear_modulus() * 10.,
                                    4)
              << " (in G0/10)" << std::endl;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(10);
  const auto          law_ptr = make_law();
  const Viscoelastic &law     = dynamic_cast<const Viscoelastic &>(*law_ptr);

  std::cout << "three full turns in 600 steps:" << std::endl;
  std::vector<double> angles;
  for (unsigned int k = 1; k <= 600; ++k)
    angles.push_back(6 * pi * k / 600.);
  run(law, angles);

  std::cout << "single steps of 170, 100 and 60 degrees:" << std::endl;
  run(law, {170 * pi / 180, 270 * pi / 180, 330 * pi / 180});
  return pbx_tests::exit_code();
}
