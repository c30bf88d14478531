// Saint Venant-Kirchhoff (paper eqs. 11-13) against its closed form for a
// general deformation gradient, a rigid rotation (zero stress), and the
// energy being the potential of P (finite-difference derivative).

#include <pbx/material/saint_venant_kirchhoff.h>

#include "../tests.h"

using pbx_tests::check;
using pbx_tests::relative_error;

int
main()
{
  const double E = 25.325e9, nu = 0.25;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)),
               mu     = E / (2 * (1 + nu));
  const pbx::Material::SaintVenantKirchhoff law(E, nu);
  std::cout << std::setprecision(8) << "lambda = " << lambda * 1e-9
            << " GPa, mu = " << mu * 1e-9 << " GPa\n";
  check(relative_error(law.dilatational_modulus(), lambda + 2 * mu) < 1e-14,
        "P-wave modulus");
  check(relative_error(law.shear_modulus(), mu) < 1e-14, "shear modulus");

  // Closed form: uniaxial stretch F = diag(s, 1): E_xx = (s^2 - 1)/2,
  // S_xx = (lambda + 2 mu) E_xx, S_yy = lambda E_xx, P_xx = s S_xx.
  {
    const double s    = 1.1;
    const double F[4] = {s, 0, 0, 1};
    double       P[4], W;
    law.stress(F, P, W);
    const double Exx = 0.5 * (s * s - 1);
    std::cout << "uniaxial stretch 1.1: P_xx = " << P[0] * 1e-9
              << " GPa, P_yy = " << P[3] * 1e-9 << " GPa\n";
    check(relative_error(P[0], s * (lambda + 2 * mu) * Exx) < 1e-14,
          "P_xx closed form");
    check(relative_error(P[3], lambda * Exx) < 1e-14, "P_yy closed form");
    check(P[1] == 0 && P[2] == 0, "no shear");
    check(relative_error(W, 0.5 * (lambda + 2 * mu) * Exx * Exx) < 1e-14,
          "energy closed form");
  }

  // Rigid rotation by 1 rad: zero stress and energy.
  {
    const double c = std::cos(1.), s = std::sin(1.);
    const double F[4] = {c, -s, s, c};
    double       P[4], W;
    law.stress(F, P, W);
    double norm = 0;
    for (const double p : P)
      norm = std::max(norm, std::abs(p));
    check(norm < 1e-6 * mu * 1e-9 && std::abs(W) < 1e-6,
          "rigid rotation: no stress");
    // Rotated stretch: P(QF) = Q P(F).
    const double G[4]  = {1.05, 0.02, -0.03, 0.97};
    const double QG[4] = {c * G[0] - s * G[2],
                          c * G[1] - s * G[3],
                          s * G[0] + c * G[2],
                          s * G[1] + c * G[3]};
    double       PG[4], PQG[4], W1, W2;
    law.stress(G, PG, W1);
    law.stress(QG, PQG, W2);
    const double QPG[4] = {c * PG[0] - s * PG[2],
                           c * PG[1] - s * PG[3],
                           s * PG[0] + c * PG[2],
                           s * PG[1] + c * PG[3]};
    double       diff   = 0;
    for (unsigned int i = 0; i < 4; ++i)
      diff = std::max(diff, std::abs(PQG[i] - QPG[i]));
    check(diff < 1e-12 * mu && relative_error(W1, W2) < 1e-12,
          "objectivity: P(QF) = Q P(F)");
  }

  // P = dW/dF by central differences.
  {
    const double F[4] = {1.03, 0.04, -0.02, 0.95};
    double       P[4], W;
    law.stress(F, P, W);
    double max_error = 0;
    for (unsigned int i = 0; i < 4; ++i)
      {
        const double h = 1e-6;
        double       Fp[4], Fm[4], Pp[4], Wp, Wm;
        std::copy(F, F + 4, Fp);
        std::copy(F, F + 4, Fm);
        Fp[i] += h;
        Fm[i] -= h;
        law.stress(Fp, Pp, Wp);
        law.stress(Fm, Pp, Wm);
        max_error =
          std::max(max_error,
                   std::abs((Wp - Wm) / (2 * h) - P[i]) / std::abs(P[0]));
      }
    check(max_error < 1e-6, "P is the derivative of W");
  }
  return pbx_tests::exit_code();
}
