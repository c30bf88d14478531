// Step-size independence of the viscous dissipation of an impact history:
// the material point of a confined specimen (uniaxial strain) whose top moves
// at v(t) = V0 min(t/t_ramp, 1), V0 = 50 m/s, L = 3 mm, t_ramp = 1 us, for
// 6 us; also with the load reversed at 3 us (the velocity ramps to -V0 over
// 1 us). The total dissipation changes by less than 0.1 % when the step is
// halved, with the default table (at 296 K branch 17 has tau A_T = 0.93 ns)
// and with a table whose relaxation times straddle the step; also with a
// ringing of period 200 ns on top (strain amplitude 1e-4, rate amplitude
// 3100 1/s), as a cell sees it in an explicit run.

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
  const double V0 = 50., L = 3e-3, t_ramp = 1e-6, t_end = 6e-6;

  /** Strain at time t: exact integral of the piecewise linear v(t)/L. */
  double
  strain(const double t, const bool reverse, const bool ringing)
  {
    const double pi = 3.14159265358979323846;
    if (ringing)
      return strain(t, reverse, false) + 1e-4 * std::sin(2 * pi * t / 2e-7);
    // Knots (time, velocity) of v.
    std::vector<std::pair<double, double>> knots = {{0., 0.}, {t_ramp, V0}};
    if (reverse)
      {
        knots.push_back({3e-6, V0});
        knots.push_back({4e-6, -V0});
      }
    knots.push_back({1., knots.back().second});
    double e = 0;
    for (unsigned int k = 0; k + 1 < knots.size(); ++k)
      {
        const double t0 = knots[k].first, t1 = knots[k + 1].first;
        if (t <= t0)
          break;
        const double v0 = knots[k].second, v1 = knots[k + 1].second;
        const double tt = std::min(t, t1) - t0;
        e += (v0 * tt + 0.5 * (v1 - v0) / (t1 - t0) * tt * tt) / L;
      }
    return e;
  }

  double
  run(const Viscoelastic &law,
      const double        T,
      const bool          reverse,
      const bool          ringing,
      const double        dt,
      double             &work)
  {
    MaterialPoint      point(law, T);
    const unsigned int n_steps = static_cast<unsigned int>(t_end / dt + 0.5);
    for (unsigned int k = 1; k <= n_steps; ++k)
      {
        const double F[4] = {1, 0, 0, 1 - strain(k * dt, reverse, ringing)};
        point.step(dt, F);
      }
    work = point.work;
    return point.dissipated;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(10);
  struct Case
  {
    std::string name, lines;
    double      T;
    bool        reverse;
    bool        ringing;
  };
  const std::string close_table =
    "set Prony moduli = 1e8, 1e8, 1e8, 1e8\n"
    "set Relaxation times = 0.5e-9, 1e-9, 2e-9, 4e-9\n";
  const Case cases[] = {
    {"default table, 296 K", "", 296., false, false},
    {"default table, 296 K, reversed", "", 296., true, false},
    {"default table, 250 K, reversed", "", 250., true, false},
    {"default table, 296 K, reversed, no folding",
     "set Fold fast branches = false\n",
     296.,
     true,
     false},
    {"default table, 296 K, reversed, ringing", "", 296., true, true},
    {"tau = 0.5-4 ns, 292 K, reversed", close_table, 292., true, false},
    {"tau = 0.5-4 ns, 292 K, reversed, ringing",
     close_table,
     292.,
     true,
     true}};

  for (const Case &c : cases)
    {
      const auto          law_ptr = make_law(c.lines);
      const Viscoelastic &law = dynamic_cast<const Viscoelastic &>(*law_ptr);
      std::cout << c.name << ":" << std::endl;
      double previous = 0, work = 0;
      for (const double dt : {2e-9, 1e-9, 0.5e-9})
        {
          const double d = run(law, c.T, c.reverse, c.ringing, dt, work);
          if (previous > 0)
            {
              const double change = pbx_tests::relative_error(d, previous);
              pbx_tests::check(change < 1e-3,
                               "  dissipation changes < 0.1 % from " +
                                 std::to_string(int(2 * dt * 1e10)) +
                                 "e-10 s to half",
                               "relative change " + std::to_string(change));
            }
          previous = d;
        }
      std::cout << "  dissipated/work = "
                << pbx_tests::rounded(previous / work, 4) << std::endl;
    }
  return pbx_tests::exit_code();
}
