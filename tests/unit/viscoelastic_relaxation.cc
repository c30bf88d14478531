// Step strain in pure shear: the deviatoric Kirchhoff stress relaxes as
// 2 e0 G(t), G(t) = G_inf + sum G_i exp(-t/(tau_i A_T)), at 296 K with the
// default 22-term table (T0 = 292 K), with and without folding, and with a
// long-term modulus.

#include <pbx/material/viscoelastic.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <tests.h>
#include <vector>

namespace
{
  using namespace pbx::Material;

  /** The viscoelastic law from the registry, with extra prm lines. */
  std::unique_ptr<BulkLaw>
  make_law(const std::string &lines = "")
  {
    dealii::ParameterHandler prm;
    BulkLawFactory::declare_parameters(prm, "Binder");
    prm.parse_input_from_string("subsection viscoelastic\n" + lines + "end\n");
    return BulkLawFactory::create("viscoelastic", prm);
  }

  /** One binder cell driven through CellBatch by a given F(t). */
  struct MaterialPoint
  {
    MaterialPoint(const Viscoelastic &law, const double temperature)
      : law(law)
      , history(law.n_history_values())
      , temperature(temperature)
    {
      law.initialize_history(history.data());
    }

    /**
     * Advance to @p F_new over @p dt and book the work of the step with the
     * midpoint rule of the update: P_mid : (F_new - F) with
     * P_mid = tau_mid F_mid^{-T}, tau_mid = (Q tau_n Q^T + tau_{n+1})/2,
     * i.e. tau_mid : (L dt) with L dt = (F_new - F) F_mid^{-1} and Q the
     * Hughes-Winget rotation of L; tau = P F^T from the law's output. The
     * plain trapezoidal rule 1/2 (P_n + P_{n+1}) : (F_new - F) is booked too.
     */
    void
    step(const double dt, const double *F_new)
    {
      double    P_new[4], psi = 0, d = 0;
      CellBatch batch;
      batch.n_cells       = 1;
      batch.F             = F_new;
      batch.F_old         = F;
      batch.temperature   = &temperature;
      batch.history       = history.data();
      batch.P             = P_new;
      batch.stored_energy = &psi;
      batch.dissipation   = &d;
      law.update(dt, batch);

      double Fm[4], dF[4], t0[4], t1[4];
      for (unsigned int i = 0; i < 4; ++i)
        {
          Fm[i] = 0.5 * (F[i] + F_new[i]);
          dF[i] = F_new[i] - F[i];
        }
      kirchhoff(P, F, t0);
      kirchhoff(P_new, F_new, t1);
      const double Jm    = Fm[0] * Fm[3] - Fm[1] * Fm[2];
      const double Fi[4] = {Fm[3] / Jm, -Fm[1] / Jm, -Fm[2] / Jm, Fm[0] / Jm};
      double       L[4];
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          L[2 * i + j] = dF[2 * i] * Fi[j] + dF[2 * i + 1] * Fi[2 + j];
      const double h = 0.25 * (L[1] - L[2]);
      const double c = (1 - h * h) / (1 + h * h), s = 2 * h / (1 + h * h);
      const double Q[4]  = {c, s, -s, c};
      double       QT[4] = {0, 0, 0, 0}, t0r[4] = {0, 0, 0, 0};
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          for (unsigned int k = 0; k < 2; ++k)
            QT[2 * i + j] += Q[2 * i + k] * t0[2 * k + j];
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          for (unsigned int k = 0; k < 2; ++k)
            t0r[2 * i + j] += QT[2 * i + k] * Q[2 * j + k];
      const double D[4] = {L[0],
                           0.5 * (L[1] + L[2]),
                           0.5 * (L[1] + L[2]),
                           L[3]};
      for (unsigned int i = 0; i < 4; ++i)
        {
          work += 0.5 * (t0r[i] + t1[i]) * D[i];
          work_trapezoid += 0.5 * (P[i] + P_new[i]) * dF[i];
          P[i] = P_new[i];
          F[i] = F_new[i];
        }
      stored = psi;
      dissipated += d;
      last_dissipation = d;
      time += dt;
    }

    /** tau = P F^T, in-plane (xx, xy, yx, yy). */
    static void
    kirchhoff(const double *P, const double *F, double *tau)
    {
      tau[0] = P[0] * F[0] + P[1] * F[1];
      tau[1] = P[0] * F[2] + P[1] * F[3];
      tau[2] = P[2] * F[0] + P[3] * F[1];
      tau[3] = P[2] * F[2] + P[3] * F[3];
    }

    /** Kirchhoff stress of the current state, in-plane (xx, xy, yx, yy). */
    void
    kirchhoff(double *tau) const
    {
      kirchhoff(P, F, tau);
    }

    const Viscoelastic &law;
    std::vector<double> history;
    double              temperature;
    double              F[4]             = {1, 0, 0, 1};
    double              P[4]             = {0, 0, 0, 0};
    double              time             = 0;
    double              work             = 0;
    double              work_trapezoid   = 0;
    double              stored           = 0;
    double              dissipated       = 0;
    double              last_dissipation = 0;
  };
} // namespace

namespace
{
  void
  run(const std::string &label, const std::string &lines)
  {
    const auto          law_ptr = make_law(lines);
    const Viscoelastic &law     = dynamic_cast<const Viscoelastic &>(*law_ptr);
    const double        T       = 296.;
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
        law.kirchhoff_stress(point.history.data(), tau_full);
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
