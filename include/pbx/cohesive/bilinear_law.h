#ifndef pbx_cohesive_bilinear_law_h
#define pbx_cohesive_bilinear_law_h

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace pbx
{
  namespace Cohesive
  {
    /** Interface types (paper Table 2), from the phases on the two sides. */
    enum InterfaceType : unsigned char
    {
      grain     = 0, //!< grain | grain
      matrix    = 1, //!< binder | binder
      interface = 2  //!< grain | binder
    };

    constexpr unsigned int n_interface_types = 3;

    /** Name of an interface type as used in the prm and output columns. */
    std::string
    type_name(const unsigned int type);

    /** The interface type between two phases (material ids 0 binder, 1 grain).
     */
    inline InterfaceType
    interface_type(const unsigned int phase_a, const unsigned int phase_b)
    {
      if (phase_a != phase_b)
        return interface;
      return phase_a == 1 ? grain : matrix;
    }

    /**
     * Parameters of the bilinear law of one interface type.
     */
    struct BilinearParameters
    {
      double critical_normal_separation;     //!< Delta_nc (m)
      double critical_tangential_separation; //!< Delta_tc (m)
      double maximum_traction;               //!< T_max (Pa)
      double eta0;                           //!< initial stiffness parameter

      /** Phi0 = T_max Delta_nc / 2 (J/m^2). */
      double
      fracture_energy() const
      {
        return 0.5 * maximum_traction * critical_normal_separation;
      }

      /** K0 = T_max / (eta0 Delta_nc) (Pa/m). */
      double
      initial_stiffness() const
      {
        return maximum_traction / (eta0 * critical_normal_separation);
      }

      /** Initial tangential stiffness T_max Delta_nc / (eta0 Delta_tc^2). */
      double
      initial_tangential_stiffness() const
      {
        return maximum_traction * critical_normal_separation /
               (eta0 * critical_tangential_separation *
                critical_tangential_separation);
      }
    };

    /**
     * The bilinear cohesive law of Zhai & Zhou (doc/theory.md).
     *
     * With a = Delta_n/Delta_nc and b = Delta_t/Delta_tc, the effective
     * separation is lambda = sqrt(a^2 + b^2) for Delta_n >= 0 and |b| for
     * Delta_n < 0, and eta = max(eta0, lambda_max):
     * @f{align*}{
     *  \sigma &= T_{max}\frac{\lambda}{\eta}\frac{1-\eta}{1-\eta_0},
     *     && \lambda \le \eta \quad\text{(elastic: loading, unloading)}\\
     *  \sigma &= T_{max}\frac{1-\lambda}{1-\eta_0},
     *     && \eta < \lambda < 1 \quad\text{(softening, } \lambda_{max}
     *        := \lambda)\\
     *  \sigma &= 0, && \lambda \ge 1\quad\text{(failed for good)}
     * @f}
     * T_n = (sigma/lambda) a, T_t = (sigma/lambda)(Delta_nc/Delta_tc) b, and
     * for Delta_n < 0 before failure T_n = K0 Delta_n (compression penalty
     * continuing the intact stiffness). sigma/lambda is evaluated without
     * dividing by lambda on the elastic branch.
     *
     * Since T . dDelta = Delta_nc sigma d lambda for every path, the work
     * per unit area splits exactly into the recoverable part (T . Delta)/2
     * and the dissipated part Phi0 (eta - eta0)/(1 - eta0).
     */
    class BilinearLaw
    {
    public:
      explicit BilinearLaw(const BilinearParameters &parameters);

      const BilinearParameters &
      parameters() const
      {
        return p;
      }

      /**
       * Traction (Pa) at separation (@p dn, @p dt) (m). @p lambda_max is the
       * state of the integration point and is updated.
       */
      inline void
      traction(const double dn,
               const double dt,
               double      &lambda_max,
               double      &tn,
               double      &tt) const
      {
        if (lambda_max >= 1.)
          {
            tn = 0;
            tt = 0;
            return;
          }
        const double a   = dn * inv_dnc;
        const double b   = dt * inv_dtc;
        const double s2  = dn >= 0 ? a * a + b * b : b * b;
        const double eta = lambda_max > p.eta0 ? lambda_max : p.eta0;
        // Inside the elastic range by more than round-off, lambda itself
        // is not needed (0 stands for it): no square root.
        const double lambda = s2 < eta * eta * inside_by_round_off ? 0. :
                              dn >= 0 ? std::sqrt(s2) :
                                        std::abs(b);
        double       sigma_over_lambda;
        if (lambda <= eta) // an undamaged pair's is a constant: no division
          sigma_over_lambda =
            lambda_max > p.eta0 ?
              p.maximum_traction * (1. - eta) / (eta * (1. - p.eta0)) :
              undamaged_secant;
        else if (lambda < 1.)
          {
            lambda_max = lambda;
            sigma_over_lambda =
              p.maximum_traction * (1. - lambda) / (lambda * (1. - p.eta0));
          }
        else
          {
            lambda_max = lambda;
            tn         = 0;
            tt         = 0;
            return;
          }
        tn = dn >= 0 ? sigma_over_lambda * a : k0 * dn;
        tt = sigma_over_lambda * dnc_over_dtc * b;
      }

      /**
       * The constants of the law's elastic branch, for loops that evaluate
       * many pairs side by side (undamaged_traction(), branch_traction()).
       */
      struct ElasticRange
      {
        double inv_dnc;          //!< 1 / Delta_nc (1/m)
        double inv_dtc;          //!< 1 / Delta_tc (1/m)
        double k0;               //!< compression penalty K0 (Pa/m)
        double maximum_traction; //!< T_max (Pa)
        double dnc_over_dtc;     //!< Delta_nc / Delta_tc (1)
        double eta0;             //!< initial stiffness parameter (1)
        double undamaged_secant; //!< sigma / lambda while undamaged (Pa)
      };

      ElasticRange
      elastic_range() const
      {
        return {inv_dnc,
                inv_dtc,
                k0,
                p.maximum_traction,
                dnc_over_dtc,
                p.eta0,
                undamaged_secant};
      }

      /**
       * The tractions (@p tn, @p tt) (Pa) of traction() at separation
       * (@p dn, @p dt) (m) for a pair that has not been damaged
       * (@p lambda_max <= eta0), and whether it is inside its elastic branch
       * by more than round-off: where it is, the tractions are traction()'s
       * to the bit, by the same operations, and the state does not change.
       * Without branches or divisions, so that a loop over pairs can run in
       * SIMD lanes. A damaged pair is never inside (branch_traction()).
       */
      static inline bool
      undamaged_traction(const ElasticRange &r,
                         const double        lambda_max,
                         const double        dn,
                         const double        dt,
                         double             &tn,
                         double             &tt)
      {
        const double a  = dn * r.inv_dnc;
        const double b  = dt * r.inv_dtc;
        const double s2 = dn >= 0 ? a * a + b * b : b * b;
        tn              = dn >= 0 ? r.undamaged_secant * a : r.k0 * dn;
        tt              = r.undamaged_secant * r.dnc_over_dtc * b;
        return (s2 < r.eta0 * r.eta0 * inside_by_round_off) &
               (lambda_max <= r.eta0);
      }

      /**
       * traction() without branches, so that a loop over pairs can run in
       * SIMD lanes, for a pair on the elastic branch or softening: the
       * tractions (@p tn, @p tt) (Pa) at separation (@p dn, @p dt) (m) for
       * state @p lambda_max, the state traction() leaves
       * (@p new_lambda_max; a failed pair keeps its own), and whether the
       * pair is on one of those branches (not failed, and not failing at
       * this separation). Where it is, tractions and state are traction()'s
       * to the bit, by the same operations; elsewhere the tractions mean
       * nothing.
       */
      static inline bool
      branch_traction(const ElasticRange &r,
                      const double        lambda_max,
                      const double        dn,
                      const double        dt,
                      double             &tn,
                      double             &tt,
                      double             &new_lambda_max)
      {
        const double a   = dn * r.inv_dnc;
        const double b   = dt * r.inv_dtc;
        const double s2  = dn >= 0 ? a * a + b * b : b * b;
        const double eta = lambda_max > r.eta0 ? lambda_max : r.eta0;
        // traction()'s lambda where it is not 0 by the round-off test; there
        // the branch is the elastic one either way
        const double lambda = dn >= 0 ? std::sqrt(s2) : std::abs(b);
        const bool   elastic =
          (s2 < eta * eta * inside_by_round_off) | (lambda <= eta);
        // sigma / lambda at eta on the elastic branch and at lambda on
        // softening, each by traction()'s expression (and at eta = eta0
        // that of undamaged_secant)
        const double x = elastic ? eta : lambda;
        const double sigma_over_lambda =
          r.maximum_traction * (1. - x) / (x * (1. - r.eta0));
        // (a failed pair's state stays, as in traction())
        new_lambda_max = elastic | !(lambda_max < 1.) ? lambda_max : lambda;
        tn             = dn >= 0 ? sigma_over_lambda * a : r.k0 * dn;
        tt             = sigma_over_lambda * r.dnc_over_dtc * b;
        return (lambda_max < 1.) & (elastic | (lambda < 1.));
      }

      /** Dissipated energy per unit area for a state lambda_max (J/m^2). */
      inline double
      dissipated_energy(const double lambda_max) const
      {
        if (lambda_max <= p.eta0)
          return 0;
        const double eta = lambda_max < 1. ? lambda_max : 1.;
        return phi0 * (eta - p.eta0) / (1. - p.eta0);
      }

      /**
       * Elastic energy per unit area (J/m^2) of the compression penalty at
       * @p dn (m): K0 min(Delta_n, 0)^2 / 2. At failure it is all that is
       * left of the recoverable energy (the softened shear part vanishes).
       */
      inline double
      compression_energy(const double dn) const
      {
        return dn < 0 ? 0.5 * k0 * dn * dn : 0.;
      }

      /** Compression penalty K0 (Pa/m). */
      inline double
      compression_stiffness() const
      {
        return k0;
      }

      /** Secant normal stiffness in tension of a state, T_max (1 - eta) /
       * (eta (1 - eta0) Delta_nc) with eta = max(eta0, lambda_max) (Pa/m):
       * K0 while intact, K0 eta0/eta once damaged. */
      inline double
      tension_secant_stiffness(const double lambda_max) const
      {
        if (lambda_max >= 1.)
          return 0;
        const double eta = lambda_max > p.eta0 ? lambda_max : p.eta0;
        return p.maximum_traction * (1. - eta) * inv_dnc /
               (eta * (1. - p.eta0));
      }

      /** Damage of a state, (lambda_max - eta0) / (1 - eta0) within [0, 1]:
       * the softened fraction of the strength. */
      inline double
      damage(const double lambda_max) const
      {
        return std::min(1., std::max(0., (lambda_max - p.eta0) / (1 - p.eta0)));
      }

      /** Whether a state has failed for good. */
      static bool
      failed(const double lambda_max)
      {
        return lambda_max >= 1.;
      }

    private:
      BilinearParameters p;
      double             inv_dnc;
      double             inv_dtc;
      double             dnc_over_dtc;
      double             k0;
      double             phi0;
      /** sigma / lambda of a pair that has not been damaged (Pa), the
       * expression of traction() at eta = eta0. */
      double undamaged_secant;
      /** s^2 < eta^2 (1 - 1e-15) in floating point implies sqrt(s^2) < eta
       * for s^2 = a^2 + b^2 and for s^2 = b^2, |b| (each rounding is at
       * most 1.1e-16 relative). */
      static constexpr double inside_by_round_off = 1 - 1e-15;
    };


    /**
     * The cohesive laws of the three interface types, with their parameters
     * (subsection "Cohesive law").
     */
    class CohesiveLaws
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      explicit CohesiveLaws(dealii::ParameterHandler &prm);

      const BilinearLaw &
      law(const unsigned int type) const
      {
        return laws[type];
      }

      /**
       * Whether the face with reference mid-point (@p x, @p y) (m) is failed
       * at t = 0 ("Initially failed fraction", "Failure seed"): a hash of
       * the mid-point and the seed against the fraction, so every process
       * and every partition picks the same faces.
       */
      bool
      initially_failed(const double x, const double y) const;

      /** Fraction of the faces failed at t = 0 (0 to 1). */
      double initially_failed_fraction = 0;

    private:
      std::array<BilinearLaw, n_interface_types> laws;
      unsigned int                               failure_seed = 1;
    };
  } // namespace Cohesive
} // namespace pbx

#endif
