// Time-temperature superposition: a load history run at temperature T2 with
// every time step scaled by A_T(T2)/A_T(T1) gives the same stresses, stored
// energy and dissipation as the run at T1 (the law sees only reduced time).
// Also checks the WLF shift factor itself.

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
