#ifndef pbx_contact_friction_law_h
#define pbx_contact_friction_law_h

#include <pbx/cohesive/bilinear_law.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace pbx
{
  /**
   * Contact and Coulomb friction on failed cohesive faces and on free
   * surfaces (DESIGN.md section 5).
   */
  namespace Contact
  {
    /** Parameters of the contact law of one interface type. */
    struct FrictionParameters
    {
      double friction_coefficient = 0.5; //!< mu (dimensionless)
      double normal_penalty       = 0;   //!< k_n (Pa/m)
      double tangential_penalty   = 0;   //!< k_t (Pa/m)
    };

    /** State of one contact point (node pair or slave node). */
    struct FrictionState
    {
      /** Stored tangential traction tau (Pa), along the current tangent. */
      double tangential_traction = 0;
      /** Tangential separation at the last evaluation (m), node pairs only. */
      double tangential_separation = 0;
    };

    /**
     * Penalty contact with regularized Coulomb friction, per unit area of
     * surface, in the sign convention of Cohesive::BilinearLaw: the
     * separation Delta = x+ - x- has the normal part Delta_n (positive =
     * open) and the tangential part Delta_t, and the returned tractions act
     * on the minus side (the plus side receives the opposite).
     *
     * Closed contact (Delta_n < 0):
     * @f{align*}{
     *   T_n &= k_n \Delta_n,\\
     *   \tau^{trial} &= \tau^{old} + k_t\,\delta\Delta_t,\qquad
     *   \tau = \begin{cases}\tau^{trial}, & |\tau^{trial}| \le \mu|T_n|
     *        \quad\text{(stick)}\\
     *      \mu|T_n|\,\mathrm{sign}\,\tau^{trial}, & \text{otherwise (slip)}
     *   \end{cases}
     * @f}
     * with @f$\delta\Delta_t@f$ the increment of the tangential separation
     * in the step. The plastic slip is
     * @f$\delta s_p = (|\tau^{trial}| - \mu|T_n|)/k_t@f$ and the frictional
     * work per unit area of the step is @f$\mu |T_n|\,\delta s_p@f$: a
     * sticking contact dissipates nothing. The recoverable energy per unit
     * area is @f$\frac12 k_n\Delta_n^2 + \frac12\tau^2/k_t@f$.
     *
     * Open contact (Delta_n >= 0) transmits nothing and forgets tau; the
     * remaining elastic energy @f$\frac12\tau^2/k_t@f$ (bounded by the
     * return map to @f$\frac12\mu^2k_n^2\Delta_n^2/k_t@f$ of the last closed
     * step, so it vanishes with the step) is returned as dissipated, which
     * keeps the energy balance closed.
     *
     * With mu = 0 the law is the conservative normal penalty.
     */
    class FrictionLaw
    {
    public:
      FrictionLaw() = default;

      explicit FrictionLaw(const FrictionParameters &parameters);

      const FrictionParameters &
      parameters() const
      {
        return p;
      }

      /**
       * The update of the equations above from the normal separation @p dn
       * (m) and the increment @p d_dt (m) of the tangential separation since
       * the last evaluation of this contact point. @p tau is the state and is
       * updated; @p tn and @p tt (Pa) are the tractions on the minus side.
       * Returns the dissipated work per unit area of this step (J/m^2).
       */
      inline double
      traction_increment(const double dn,
                         const double d_dt,
                         double      &tau,
                         double      &tn,
                         double      &tt) const
      {
        if (dn >= 0.)
          {
            const double released = 0.5 * tau * tau * inv_kt;
            tau                   = 0;
            tn                    = 0;
            tt                    = 0;
            return released;
          }
        tn                 = p.normal_penalty * dn;
        const double limit = -p.friction_coefficient * tn;
        const double trial = tau + p.tangential_penalty * d_dt;
        if (std::abs(trial) <= limit)
          {
            tau = trial;
            tt  = trial;
            return 0.;
          }
        tau = trial > 0 ? limit : -limit;
        tt  = tau;
        return limit * (std::abs(trial) - limit) * inv_kt;
      }

      /**
       * The same for a node pair of a failed face: @p dt is the current
       * tangential separation and the state keeps the previous one.
       */
      inline double
      traction(const double   dn,
               const double   dt,
               FrictionState &state,
               double        &tn,
               double        &tt) const
      {
        const double d_dt           = dt - state.tangential_separation;
        state.tangential_separation = dt;
        return traction_increment(dn, d_dt, state.tangential_traction, tn, tt);
      }

      /** Recoverable energy per unit area (J/m^2) at (@p dn, @p tau). */
      inline double
      stored_energy(const double dn, const double tau) const
      {
        return dn < 0. ?
                 0.5 * p.normal_penalty * dn * dn + 0.5 * tau * tau * inv_kt :
                 0.;
      }

      /** Elastic energy per unit area (J/m^2) of the stick spring at
       * @p tau. */
      inline double
      tangential_energy(const double tau) const
      {
        return 0.5 * tau * tau * inv_kt;
      }

      /** Largest penalty, the stiffness the stable step has to cover. */
      double
      stiffness() const
      {
        return std::max(p.normal_penalty, p.tangential_penalty);
      }

    private:
      FrictionParameters p;
      double             inv_kt = 0;
    };


    /**
     * The contact laws of the three interface types and the switches of the
     * contact module (subsection "Contact").
     */
    class ContactLaws
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /**
       * Read the parameters; penalties given as "auto" take K0 =
       * T_max/(eta0 Delta_nc) of the type's cohesive law.
       */
      ContactLaws(dealii::ParameterHandler     &prm,
                  const Cohesive::CohesiveLaws &cohesive_laws);

      /** Directly from parameters (for tests). */
      explicit ContactLaws(const std::array<FrictionParameters, 3> &p,
                           const bool   enabled       = true,
                           const double search_margin = 0.25,
                           const double release_slip  = 0.5);

      const FrictionLaw &
      law(const unsigned int type) const
      {
        return laws[type];
      }

      /** Whether contact is computed at all. */
      bool enabled = true;

      /**
       * Margin of the contact search as a fraction of the element size: the
       * segment boxes are inflated by it and the search is rebuilt when a
       * node has moved by half of it.
       */
      double search_margin = 0.25;

      /**
       * Tangential separation, as a fraction of the face length, beyond
       * which the node pair of a failed face hands over to node-to-segment
       * contact.
       */
      double release_slip = 0.5;

      /**
       * Whether every penalty is covered by the cohesive term of the stable
       * step, i.e. max(k_n, k_t) <= max(K0, K0 Delta_nc^2/Delta_tc^2) of the
       * type (true with the default penalties).
       */
      bool
      covered_by_cohesive_step(
        const Cohesive::CohesiveLaws &cohesive_laws) const;

    private:
      std::array<FrictionLaw, Cohesive::n_interface_types> laws;
    };
  } // namespace Contact
} // namespace pbx

#endif
