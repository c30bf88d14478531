#ifndef pbx_material_viscoelastic_h
#define pbx_material_viscoelastic_h

#include <pbx/base/lanes.h>
#include <pbx/material/bulk_law.h>

#include <cmath>
#include <string>
#include <vector>

namespace pbx
{
  namespace Material
  {
    /**
     * Finite-strain generalized Maxwell solid in Jaumann-rate (Kirchhoff)
     * form, the Estane binder of doc/viscoelastic.md (paper eqs. 1-10), in
     * plane strain (F_33 = 1).
     *
     * <h3>Kinematics of a step</h3>
     * From the deformation gradients of the previous and the current step,
     * @f[ L\,\Delta t = (F_{n+1} - F_n)\,F_{n+1/2}^{-1},\qquad
     *     F_{n+1/2} = \tfrac12 (F_n + F_{n+1}),\qquad
     *     D\,\Delta t = \mathrm{sym}(L\,\Delta t),\quad
     *     W\,\Delta t = \mathrm{skew}(L\,\Delta t) @f]
     * (3x3 tensors whose out-of-plane rows and columns vanish). Every stored
     * stress is first rotated objectively with the Hughes-Winget increment
     * @f$ Q = (I - W\Delta t/2)^{-1}(I + W\Delta t/2) @f$,
     * @f$ s \to Q s Q^T @f$; in the plane Q is exactly orthogonal, so the
     * invariants of the stored stresses are kept to round-off.
     *
     * <h3>Stress update</h3>
     * Hydrostatic: @f$ \tau^H \mathrel{+}= K\,\mathrm{tr}(D\Delta t) @f$.
     * Deviatoric, one stress @f$ s_i @f$ per Prony branch, integrated
     * exactly for a constant rate over the step in reduced time
     * @f$ \Delta\xi = \Delta t / A_T(T) @f$:
     * @f[ \gamma_i = e^{-\Delta\xi/\tau_i},\quad
     *     1 - \alpha_i = \frac{\tau_i}{\Delta\xi}(1 - \gamma_i),\quad
     *     s_i \leftarrow \gamma_i s_i + 2 G_i (1 - \alpha_i)
     *     \,\mathrm{dev}(D\Delta t), @f]
     * @f$ s_\infty \leftarrow s_\infty + 2 G_\infty \mathrm{dev}(D\Delta t)
     * @f$, and
     * @f$ \tau = \tau^H I + s_\infty + \sum_i s_i @f$,
     * @f$ \sigma = \tau / J @f$, @f$ P = \tau F^{-T} @f$. The shift factor
     * is WLF, @f$ \log_{10} A_T = -C_1 (T - T_0)/(C_2 + T - T_0) @f$; a cell
     * temperature at or below @f$ T_0 - C_2 + 10 @f$ K is an error.
     *
     * <h3>Energy</h3>
     * Stored energy per reference volume
     * @f$ \psi = (\tau^H)^2/(2K) + \sum_i s_i:s_i/(4G_i)
     *  + s_\infty:s_\infty/(4G_\infty) @f$.
     * The dissipation of a step is the work of the step minus the change of
     * the stored energy, with the work taken by the midpoint rule of the
     * update,
     * @f[ \Delta w = \tau_{mid} : (D\Delta t) = P_{mid} : (F_{n+1} - F_n),
     *     \quad \tau_{mid} = \tfrac12 (Q\tau_n Q^T + \tau_{n+1}),\quad
     *     P_{mid} = \tau_{mid} F_{n+1/2}^{-T}. @f]
     * Then work in = stored + dissipated holds to round-off in every step,
     * the hydrostatic part and G_inf never dissipate, and a rigidly turning
     * cell dissipates exactly what it does at rest. For a smooth history the
     * dissipation converges to
     * @f$ \int \sum_i s_i:s_i/(2 G_i \tau_i A_T)\,dt @f$; the explicit
     * solver's trapezoidal work @f$ \tfrac12 (P_n + P_{n+1}):\Delta F @f$
     * differs from @f$ \Delta w @f$ at second order in the step
     * (doc/viscoelastic.md).
     *
     * <h3>Folding of fast branches</h3>
     * A branch with @f$ \Delta\xi/\tau_i > 40 @f$ has
     * @f$ \gamma_i < 4.3\cdot 10^{-18} @f$: it keeps no memory, and its
     * stress is @f$ 2 G_i \tau_i\,\mathrm{dev}(D\Delta t)/\Delta\xi @f$ to
     * round-off. With folding on, all such branches of a cell are evaluated
     * together from two precomputed sums (no exponential, no stored
     * stresses); the reduced deviatoric rate of the last step is kept so that
     * a branch that becomes slow again (cooling, smaller step) restarts from
     * its exact stress. Branches much slower than the run are not folded: a
     * branch with @f$ \tau_i A_T @f$ = 10^7 s still relaxes by 10^-12 in a
     * 10 us run, far above round-off.
     *
     * <h3>Step coefficients of a cell</h3>
     * gamma_i and 2 G_i (1 - alpha_i) depend on the cell only through its
     * temperature (and the step). The temperature field changes the cell
     * temperatures once per thermal step, i.e. every few tens of mechanical
     * steps, so each cell keeps its coefficients in its history together
     * with the temperature and step they belong to and recomputes them (one
     * exponential per unfolded branch that is neither folded nor slow) only
     * when either changed. The results are bit for bit those of a recompute
     * in every step.
     *
     * <h3>History of a cell</h3>
     * n_history_values() = 13 + 5 N doubles (N Prony branches), no pointers,
     * so the array can be written to and read from a checkpoint as is. The
     * cells are stored in blocks of @p lanes (history_block()), value by
     * value: value j of the cells of a block is one contiguous vector
     * (BulkLaw::history_index()), so that update() integrates the cells of a
     * block side by side in SIMD lanes. The list below gives the index j of
     * each value.
     * A deviatoric stress s (traceless, 3x3 plane strain) is stored as
     * (m, d, q) with s_xx = m + d, s_yy = m - d, s_zz = -2m, s_xy = q.
     * - [0] hydrostatic Kirchhoff stress tau^H (Pa);
     * - [1] dissipation accumulated since initialize_history() (J/m^3);
     * - [2..4] s_inf (Pa);
     * - [5..7] reduced deviatoric rate dev(D dt)/d(xi) of the last step
     *   (1/s), from which the folded branches' stresses follow;
     * - [8] number of branches integrated one by one in the last step
     *   (the others are folded);
     * - [9] temperature (K) and [10] time step (s) the step coefficients
     *   belong to (NaN before the first step), [11] their inverse reduced
     *   step A_T/dt (1/s) and [12] their number of unfolded branches;
     * - then five arrays of N values, one entry per branch, branches in
     *   order of decreasing relaxation time (branch_offset()): the m, d and q
     *   of s_i (Pa), gamma_i, and 2 G_i (1 - alpha_i) (Pa). Branch i's
     *   value k is at branch_offset(k) + i.
     *
     * <h3>Cells side by side</h3>
     * A block's cells are updated together, each in its lane, when all of
     * them integrate the same branches one by one now and did in the last
     * step (the common case: the branches folded change only with the
     * temperature or the step); otherwise one after the other. Each lane
     * does the operations of one cell in the same order, so the results are
     * the same to the bit either way, and do not depend on the other cells
     * of the block. A change of a block cell's temperature recomputes the
     * step coefficients of the whole block (the others' come out the same).
     */
    class Viscoelastic : public BulkLaw
    {
    public:
      /** Largest number of Prony branches. */
      static constexpr unsigned int max_n_branches = 64;

      /** Cells per block of the history, updated side by side. */
      static constexpr unsigned int lanes = n_lanes;

      /** Offsets into the history of a cell. */
      static constexpr unsigned int hydrostatic_index             = 0;
      static constexpr unsigned int dissipation_index             = 1;
      static constexpr unsigned int long_term_index               = 2;
      static constexpr unsigned int rate_index                    = 5;
      static constexpr unsigned int n_active_index                = 8;
      static constexpr unsigned int coefficient_temperature_index = 9;
      static constexpr unsigned int coefficient_step_index        = 10;
      static constexpr unsigned int inverse_reduced_step_index    = 11;
      static constexpr unsigned int coefficient_n_active_index    = 12;
      static constexpr unsigned int branch_index                  = 13;
      /** History values per Prony branch: s_i (3), gamma_i, stiffness. */
      static constexpr unsigned int values_per_branch = 5;

      /** A branch is folded when the reduced step exceeds this many tau_i. */
      static constexpr double fold_threshold = 40.;

      /** Parameters of the law, all in SI units. */
      struct Parameters
      {
        /** Prony moduli G_i (Pa). */
        std::vector<double> moduli;
        /** Relaxation times tau_i at T0 (s). */
        std::vector<double> relaxation_times;
        /** Long-term shear modulus G_inf (Pa). */
        double long_term_modulus = 0;
        /** Bulk modulus K (Pa). */
        double bulk_modulus = 3.65e9;
        /** WLF constant C1 (dimensionless). */
        double C1 = 6.5;
        /** WLF constant C2 (K). */
        double C2 = 120.;
        /** WLF reference temperature T0 (K). */
        double reference_temperature = 292.;
        /** Whether fast branches are folded. */
        bool fold = true;
      };

      /** doc/viscoelastic.md values (22-term Prony series of Estane). */
      static Parameters
      default_parameters();

      explicit Viscoelastic(const Parameters &parameters);

      explicit Viscoelastic(dealii::ParameterHandler &prm);

      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const std::string        &phase);

      std::string
      name() const override;

      /** K + 4/3 G_0 with G_0 = G_inf + sum G_i. */
      double
      dilatational_modulus() const override;

      /** 9 K G_0 / (3 K + G_0). */
      double
      youngs_modulus() const override;

      /** G_0 = G_inf + sum G_i. */
      double
      shear_modulus() const override;

      unsigned int
      n_history_values() const override;

      /** Blocks of @p lanes cells. */
      unsigned int
      history_block() const override
      {
        return lanes;
      }

      void
      initialize_history(double           *history,
                         const std::size_t n_cells) const override;

      void
      update(const double time_step, const CellBatch &batch) const override;

      /** The parameters in use (branches sorted by decreasing tau_i). */
      const Parameters &
      get_parameters() const;

      /**
       * WLF shift factor A_T(T). Throws dealii::ExcMessage naming the limit
       * if @p temperature is at or below lowest_temperature() (or NaN).
       */
      double
      shift_factor(const double temperature) const;

      /** T0 - C2 + 10 K: the lowest admissible temperature (K). */
      double
      lowest_temperature() const;

      /** Throws as shift_factor() does at or below lowest_temperature(). */
      void
      check_temperature(const double temperature) const override
      {
        shift_factor(temperature);
      }

      /**
       * Shear relaxation modulus G(t) = G_inf + sum G_i exp(-t/(tau_i A_T))
       * (Pa) at @p time (s) after a step, at @p temperature (K).
       */
      double
      relaxation_modulus(const double time, const double temperature) const;

      /**
       * Kirchhoff stress of cell @p c from the history of its batch:
       * tau_xx, tau_yy, tau_xy, tau_zz (Pa).
       */
      void
      kirchhoff_stress(const double     *history,
                       const std::size_t c,
                       double           *tau) const;

      /** Stored energy density of cell @p c from the history of its batch
       * (J/m^3). */
      double
      stored_energy(const double *history, const std::size_t c) const;

      /** Dissipation accumulated in the history of cell @p c of a batch
       * (J/m^3). */
      double
      accumulated_dissipation(const double *history, const std::size_t c) const;

      /**
       * Offset in a cell's history of the array of value @p k of every
       * branch: k = 0, 1, 2 the deviator (m, d, q) of s_i (Pa), 3 gamma_i,
       * 4 the stiffness 2 G_i (1 - alpha_i) (Pa). Branch i's value is at
       * branch_offset(k) + i.
       */
      unsigned int
      branch_offset(const unsigned int k) const
      {
        return branch_index + k * n_branches;
      }

    private:
      /**
       * -ln A_T = ln(10) C1 dT / (C2 + dT) at dT = T - T0 (K), for one
       * temperature (V = double) or a block's (V = Lanes): the one formula
       * of shift_factor() and of the step coefficients.
       */
      template <typename V>
      V
      minus_log_shift(const V dT) const
      {
        return std::log(10.) * parameters.C1 * dT / (parameters.C2 + dT);
      }

      /**
       * Step coefficients of the cells of a block at their temperatures
       * @p temperature (one per lane) for @p time_step into the block's
       * history @p h (values 9-12, and gamma_i and the stiffness of every
       * branch integrated one by one).
       */
      void
      compute_step_coefficients(const double  time_step,
                                const double *temperature,
                                double       *h) const;

      /**
       * Advance one cell (V = double) or all cells of a block side by side
       * (V a vector of @p lanes doubles) over a step: deformation gradients
       * @p F and @p F_old (4 values each), history @p h (values read and
       * written by get() and set()), @p k_old branches integrated one by one
       * in the last step and @p n_active now; the stress P (4 values), the
       * stored energy and the dissipation of the step come out. Each lane does
       * the same operations in the same order.
       */
      template <typename V, typename Values>
      void
      integrate(const V           *F,
                const V           *F_old,
                const Values      &h,
                const unsigned int k_old,
                const unsigned int n_active,
                V                 *P,
                V                 &stored_energy,
                V                 &dissipation) const;

      Parameters   parameters;
      unsigned int n_branches;
      /** G_0 = G_inf + sum G_i (Pa). */
      double instantaneous_shear_modulus;
      /** 1/tau_i (1/s). */
      std::vector<double> inverse_times;
      /** 2 G_i (Pa). */
      std::vector<double> two_moduli;
      /** 1/(4 G_i) (1/Pa). */
      std::vector<double> inverse_four_moduli;
      /** sum_{j >= i} G_j tau_j (Pa s), N + 1 entries. */
      std::vector<double> fold_viscosity;
      /** sum_{j >= i} G_j tau_j^2 (Pa s^2), N + 1 entries. */
      std::vector<double> fold_energy;

      void
      check_and_prepare();
    };
  } // namespace Material
} // namespace pbx

#endif
