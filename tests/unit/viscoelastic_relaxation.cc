// Step strain in pure shear: the deviatoric Kirchhoff stress relaxes as
// 2 e0 G(t), G(t) = G_inf + sum G_i exp(-t/(tau_i A_T)), at 296 K with the
// default 22-term table (T0 = 292 K), with and without folding, and with a
// long-term modulus. Then WLF constants so extreme (C1 = 400, C2 = 50 K,
// T0 = 300 K) that log A_T leaves the range of the law's SIMD exponential
// (|ln A_T| > 700) and the law takes the library's: at 265 K the binder is
// frozen (G(t) = G_inf + sum G_i), at 600 K wholly relaxed (G(t) = G_inf).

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
  void
  run(const std::string &label, const std::string &lines, const double T = 296.)
  {
    const auto          law_ptr = make_law(lines);
    const Viscoelastic &law     = dynamic_cast<const Viscoelastic &>(*law_ptr);
    MaterialPoint       point(law, T);

    // Pure shear F = diag(lam, 1/lam) applied in one very short step: then
    // D dt = e0 diag(1, -1, 0) exactly, with e0 = 2 (lam - 1)/(lam + 1).
    const double e0     = 1e-3;
    const double lambda = (2. + e0) / (2. - e0);
    const double ramp   = 1e-16;
    const double F1[4]  = {lambda, 0, 0, 1. / lambda};
    point.step(ramp, F1);

    // Hold, with geometric steps (10 per decade), times measured from the
    // middle of the ramp.
    const double times[] = {1e-9, 1e-8, 1e-7, 1e-6, 1e-5};
    double       t       = 0.5 * ramp;
    double       worst   = 0;
    std::cout << label << ":" << std::endl;
    for (const double t_check : times)
      {
        const unsigned int n_steps = 10;
        const double       factor  = std::pow(t_check / t, 1. / n_steps);
        for (unsigned int k = 0; k < n_steps; ++k)
          {
            const double t_next = (k + 1 == n_steps) ? t_check : t * factor;
            point.step(t_next - t, F1);
            t = t_next;
          }
        double tau[4];
        point.kirchhoff(tau);
        const double G     = law.relaxation_modulus(t_check, T);
        const double error = pbx_tests::relative_error(tau[0], 2 * e0 * G);
        worst              = std::max(worst, error);
        std::cout << "  t = " << t_check
                  << " s: G(t) = " << pbx_tests::rounded(G / 1e6)
                  << " MPa, tau_xx/(2 e0 G) = "
                  << pbx_tests::rounded(tau[0] / (2 * e0 * G), 9) << std::endl;
        pbx_tests::check(error < 1e-6,
                         "  stress relaxation to 1e-6",
                         "relative error " + std::to_string(error));
        double tau_full[4];
        law.kirchhoff_stress(point.history.data(), 0, tau_full);
        pbx_tests::check(std::abs(tau[1]) + std::abs(tau[2]) +
                             std::abs(tau[0] + tau[3]) + std::abs(tau_full[3]) <
                           1e-12 * 2 * e0 * law.shear_modulus(),
                         "  pure deviatoric shear, no tau_zz");
      }
    (void)worst;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(10);
  run("default table, folding", "");
  run("default table, no folding", "set Fold fast branches = false\n");
  run("with G_inf = 1 MPa", "set Long-term shear modulus = 1e6\n");
  const std::string extreme = "set Long-term shear modulus = 1e6\n"
                              "set WLF C1 = 400\nset WLF C2 = 50\n"
                              "set WLF reference temperature = 300\n";
  run("extreme WLF constants, 265 K (ln A_T = 2149)", extreme, 265.);
  run("extreme WLF constants, 600 K (ln A_T = -789)", extreme, 600.);

  // The values quoted in the issue.
  const auto          law_ptr = make_law();
  const Viscoelastic &law     = dynamic_cast<const Viscoelastic &>(*law_ptr);
  const double        G1      = law.relaxation_modulus(1e-6, 296.);
  const double        G10     = law.relaxation_modulus(1e-5, 296.);
  std::cout << "G(1 us) = " << pbx_tests::rounded(G1 / 1e6, 4)
            << " MPa, G(10 us) = " << pbx_tests::rounded(G10 / 1e6, 4)
            << " MPa at 296 K" << std::endl;
  pbx_tests::check(std::abs(G1 / 1e6 - 33.3) < 0.05, "G(1 us) = 33.3 MPa");
  pbx_tests::check(std::abs(G10 / 1e6 - 8.06) < 0.005, "G(10 us) = 8.06 MPa");
  return pbx_tests::exit_code();
}
