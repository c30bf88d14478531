// Constant deviatoric rate: pure shear with D = rate diag(1, -1, 0) held
// exactly constant; the Kirchhoff stress follows the closed form
// tau_xx = 2 rate [G_inf t + sum G_i tau_i A_T (1 - exp(-t/(tau_i A_T)))]
// for every time step, uniform or not (the update is exact for a constant
// rate).

#include <pbx/material/viscoelastic.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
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
  std::string
  format(const double x)
  {
    std::ostringstream s;
    s << x;
    return s.str();
  }

  double
  closed_form(const Viscoelastic &law,
              const double        rate,
              const double        t,
              const double        T)
  {
    const auto  &p = law.get_parameters();
    const double A = law.shift_factor(T);
    double       s = p.long_term_modulus * t;
    for (unsigned int i = 0; i < p.moduli.size(); ++i)
      {
        const double tau = p.relaxation_times[i] * A;
        s += p.moduli[i] * tau * -std::expm1(-t / tau);
      }
    return 2 * rate * s;
  }

  /**
   * Drive to the check times with steps from @p next_step; return the
   * largest relative error against the closed form.
   */
  template <typename StepFunction>
  double
  run(const Viscoelastic &law,
      const double        T,
      const double        rate,
      StepFunction        next_step)
  {
    MaterialPoint point(law, T);
    double        lambda  = 1;
    double        worst   = 0;
    const double  times[] = {1e-9, 1e-8, 1e-7, 1e-6, 1e-5};
    unsigned int  n       = 0;
    for (const double t_check : times)
      {
        while (point.time < t_check * (1 - 1e-12))
          {
            const double dt = std::min(next_step(n++), t_check - point.time);
            // D dt = 2 r diag(1, -1) exactly for this stretch increment.
            const double r = 0.5 * rate * dt;
            lambda *= (1 + r) / (1 - r);
            const double F[4] = {lambda, 0, 0, 1. / lambda};
            point.step(dt, F);
          }
        double tau[4];
        point.kirchhoff(tau);
        worst = std::max(
          worst,
          pbx_tests::relative_error(tau[0],
                                    closed_form(law, rate, point.time, T)));
      }
    return worst;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(10);
  const double rate = 1e3; // 1/s, to 1 % strain at 10 us

  for (const std::string lines : {"",
                                  "set Fold fast branches = false\n",
                                  "set Long-term shear modulus = 2e6\n"})
    {
      const auto          law_ptr = make_law(lines);
      const Viscoelastic &law = dynamic_cast<const Viscoelastic &>(*law_ptr);
      std::cout << "parameters: "
                << (lines.empty() ? std::string("default\n") : lines);
      for (const double T : {296., 250.})
        {
          std::cout << "  T = " << T << " K, tau_xx(10 us)/(2 rate G0 10 us) = "
                    << pbx_tests::rounded(closed_form(law, rate, 1e-5, T) /
                                            (2 * rate * law.shear_modulus() *
                                             1e-5),
                                          6)
                    << std::endl;
          for (const double dt : {1e-10, 1e-9, 3.7e-8})
            {
              const double error =
                run(law, T, rate, [dt](unsigned int) { return dt; });
              pbx_tests::check(error < 1e-9,
                               "    uniform step " + format(dt * 1e9) + " ns",
                               "relative error " + std::to_string(error));
            }
          // Steps from 0.05 to 50 ns in a fixed pseudo-random sequence.
          const double error = run(law, T, rate, [](unsigned int n) {
            const double u = std::fmod(0.6180339887 * (n + 1), 1.);
            return 5e-11 * std::pow(1e3, u);
          });
          pbx_tests::check(error < 1e-9,
                           "    varying steps 0.05-50 ns",
                           "relative error " + std::to_string(error));
        }
    }
  return pbx_tests::exit_code();
}
