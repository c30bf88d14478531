#ifndef pbx_tests_viscoelastic_tools_h
#define pbx_tests_viscoelastic_tools_h

// The viscoelastic law built from the registry, and one binder cell driven
// through CellBatch by a given F(t) with the work and energy bookkeeping of
// its steps, for the viscoelastic unit tests.

#include <pbx/material/viscoelastic.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace viscoelastic_tests
{
  using namespace pbx::Material;

  /** The viscoelastic law from the registry, with extra prm lines. */
  inline std::unique_ptr<BulkLaw>
  make_law(const std::string &lines = "")
  {
    dealii::ParameterHandler prm;
    BulkLawFactory::declare_parameters(prm, "Binder");
    prm.parse_input_from_string("subsection viscoelastic\n" + lines + "end\n");
    return BulkLawFactory::create("viscoelastic", prm);
  }

  /**
   * A load history of cell @p cell of a batch at time @p t (s) over 4 us:
   * stretch, shear, volume change and rotation, each cell with its own
   * amplitude and rate of rotation; F into @p F (4 values).
   */
  inline void
  cell_deformation(const unsigned int cell, const double t, double *F)
  {
    const double u     = t / 4e-6;
    const double a     = std::sin(3.14159265358979 * u) * (1 + 0.3 * cell);
    const double U[4]  = {1 - 0.1 * a, 0.04 * a, 0.04 * a, 1 + 0.02 * a};
    const double theta = 0.5 * u * (1 + cell);
    const double c = std::cos(theta), s = std::sin(theta);
    F[0] = c * U[0] - s * U[2];
    F[1] = c * U[1] - s * U[3];
    F[2] = s * U[0] + c * U[2];
    F[3] = s * U[1] + c * U[3];
  }

  /** Step @p n of a run: blocks of 50 steps of 0.1, 2, 30 and 0.5 ns, so
   * that branches move in and out of the folded set. */
  inline double
  switching_time_step(const unsigned int n)
  {
    const double steps[] = {0.1e-9, 2e-9, 30e-9, 0.5e-9};
    return steps[(n / 50) % 4];
  }

  /**
   * A batch of binder cells, cell k of it taking the load history
   * cell_deformation(cells[k], t) and the temperature temperature(cells[k],
   * t) at the start of each step, driven through one CellBatch.
   */
  struct Cells
  {
    Cells(const Viscoelastic &law, const std::vector<unsigned int> &cells)
      : law(law)
      , cells(cells)
      , history(law.history_size(cells.size()))
      , F(4 * cells.size())
      , F_old(4 * cells.size())
      , T(cells.size())
      , P(4 * cells.size())
      , psi(cells.size())
      , d(cells.size())
    {
      law.initialize_history(history.data(), cells.size());
      for (unsigned int k = 0; k < cells.size(); ++k)
        cell_deformation(cells[k], 0, &F[4 * k]);
    }

    /** The step from @p t (s) over @p dt (s). */
    template <typename Temperature>
    void
    step(const double t, const double dt, const Temperature &temperature)
    {
      F_old = F;
      for (unsigned int k = 0; k < cells.size(); ++k)
        {
          cell_deformation(cells[k], t + dt, &F[4 * k]);
          T[k] = temperature(cells[k], t);
        }
      CellBatch batch;
      batch.n_cells       = cells.size();
      batch.F             = F.data();
      batch.F_old         = F_old.data();
      batch.temperature   = T.data();
      batch.history       = history.data();
      batch.P             = P.data();
      batch.stored_energy = psi.data();
      batch.dissipation   = d.data();
      law.update(dt, batch);
    }

    /** Branches cell k integrated one by one in its last step. */
    unsigned int
    n_active(const unsigned int k) const
    {
      return history[law.history_index(k, Viscoelastic::n_active_index)];
    }

    const Viscoelastic             &law;
    const std::vector<unsigned int> cells;
    /** History, and per cell F, F of the last step, T, P, the stored
     * energy and the dissipation of the last step. */
    std::vector<double> history, F, F_old, T, P, psi, d;
  };

  /** One binder cell driven through CellBatch by a given F(t). */
  struct MaterialPoint
  {
    MaterialPoint(const Viscoelastic &law, const double temperature)
      : law(law)
      , history(law.history_size(1))
      , temperature(temperature)
    {
      law.initialize_history(history.data(), 1);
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
} // namespace viscoelastic_tests

#endif
