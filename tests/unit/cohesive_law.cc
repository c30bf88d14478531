// The bilinear cohesive law (doc/theory.md): a separation driven to
// failure in mode I, mode II and mixed mode dissipates Phi0 (the work of the
// tractions, integrated along the path, equals Phi0 and equals the law's
// dissipated_energy); unloading returns along the secant to the origin;
// reloading dissipates nothing until lambda_max is exceeded; compression
// follows the intact stiffness K0. The law's shortcut inside the elastic
// range (no square root) gives the same numbers to the bit as lambda
// compared with eta, right up to lambda = eta.

#include <pbx/cohesive/bilinear_law.h>

#include "../tests.h"

using namespace pbx::Cohesive;
using pbx_tests::check;
using pbx_tests::relative_error;

namespace
{
  /**
   * Drive the separation along a straight path from (dn0, dt0) to (dn1,
   * dt1) in n steps; return the work of the tractions (trapezoidal rule,
   * exact to O(1/n^2) for the piecewise linear traction).
   */
  double
  drive(const BilinearLaw &law,
        double            &lambda_max,
        const double       dn0,
        const double       dt0,
        const double       dn1,
        const double       dt1,
        const unsigned int n)
  {
    double work = 0, tn_old, tt_old;
    law.traction(dn0, dt0, lambda_max, tn_old, tt_old);
    for (unsigned int i = 1; i <= n; ++i)
      {
        const double s  = double(i) / n;
        const double dn = dn0 + s * (dn1 - dn0), dt = dt0 + s * (dt1 - dt0);
        double       tn, tt;
        law.traction(dn, dt, lambda_max, tn, tt);
        work += 0.5 * (tn + tn_old) * (dn1 - dn0) / n +
                0.5 * (tt + tt_old) * (dt1 - dt0) / n;
        tn_old = tn;
        tt_old = tt;
      }
    return work;
  }

  /** The law as written with lambda (doc/theory.md), for comparison. */
  void
  reference_traction(const BilinearParameters &p,
                     const double              dn,
                     const double              dt,
                     double                   &lambda_max,
                     double                   &tn,
                     double                   &tt)
  {
    tn = tt = 0;
    if (lambda_max >= 1.)
      return;
    const double a      = dn * (1. / p.critical_normal_separation);
    const double b      = dt * (1. / p.critical_tangential_separation);
    const double lambda = dn >= 0 ? std::sqrt(a * a + b * b) : std::abs(b);
    const double eta    = lambda_max > p.eta0 ? lambda_max : p.eta0;
    double       sigma_over_lambda;
    if (lambda <= eta)
      sigma_over_lambda =
        p.maximum_traction * (1. - eta) / (eta * (1. - p.eta0));
    else if (lambda < 1.)
      {
        lambda_max = lambda;
        sigma_over_lambda =
          p.maximum_traction * (1. - lambda) / (lambda * (1. - p.eta0));
      }
    else
      {
        lambda_max = lambda;
        return;
      }
    tn = dn >= 0 ? sigma_over_lambda * a : p.initial_stiffness() * dn;
    tt = sigma_over_lambda *
         (p.critical_normal_separation / p.critical_tangential_separation) * b;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(8);
  BilinearParameters p{5.0e-6, 7.0e-6, 100.0e6, 0.001};
  const BilinearLaw  law(p);
  const double       phi0 = p.fracture_energy();
  std::cout << "Phi0 = " << phi0 << " J/m^2, K0 = " << p.initial_stiffness()
            << " Pa/m\n";

  // Mode I, mode II and mixed mode to failure and beyond. The kink at
  // lambda = eta0 falls between samples, so use enough of them that the
  // trapezoidal error is below 1e-7 relative.
  const unsigned int n = 400000;
  const struct
  {
    const char *name;
    double      dn, dt;
  } paths[] = {{"mode I", 1.2 * p.critical_normal_separation, 0},
               {"mode II", 0, 1.2 * p.critical_tangential_separation},
               {"mode II negative", 0, -1.2 * p.critical_tangential_separation},
               {"mixed 45 deg",
                0.9 * p.critical_normal_separation,
                0.9 * p.critical_tangential_separation}};
  for (const auto &path : paths)
    {
      double       lambda_max = 0;
      const double work = drive(law, lambda_max, 0, 0, path.dn, path.dt, n);
      std::cout << path.name
                << ": work/Phi0 = " << pbx_tests::rounded(work / phi0, 7)
                << ", dissipated/Phi0 = "
                << law.dissipated_energy(lambda_max) / phi0 << "\n";
      check(relative_error(work, phi0) < 1e-6,
            std::string(path.name) + " work = Phi0");
      check(relative_error(law.dissipated_energy(lambda_max), phi0) < 1e-12,
            std::string(path.name) + " dissipated = Phi0");
      check(BilinearLaw::failed(lambda_max),
            std::string(path.name) + " failed");
      double tn, tt;
      law.traction(0.1 * path.dn, 0.1 * path.dt, lambda_max, tn, tt);
      check(tn == 0 && tt == 0,
            std::string(path.name) +
              " failed for good (no traction on return)");
    }

  // Unloading from the softening branch, mode I, to lambda = 0.4.
  {
    double       lambda_max = 0;
    const double dnc        = p.critical_normal_separation;
    const double w_load     = drive(law, lambda_max, 0, 0, 0.4 * dnc, 0, n);
    double       tn, tt;
    law.traction(0.4 * dnc, 0, lambda_max, tn, tt);
    const double secant = tn / (0.4 * dnc);
    // halfway back: traction on the secant through the origin
    double tn_half, tt_half;
    law.traction(0.2 * dnc, 0, lambda_max, tn_half, tt_half);
    check(relative_error(tn_half, secant * 0.2 * dnc) < 1e-12,
          "unloading follows the secant");
    check(relative_error(tn, 100.0e6 * 0.6 / 0.999) < 1e-12,
          "softening traction T_max (1 - lambda)/(1 - eta0)");
    const double w_unload   = drive(law, lambda_max, 0.4 * dnc, 0, 0, 0, n);
    const double dissipated = w_load + w_unload;
    std::cout << "load to 0.4 and unload: dissipated/Phi0 = "
              << pbx_tests::rounded(dissipated / phi0, 7) << " (expected "
              << (0.4 - 0.001) / 0.999 << ")\n";
    check(relative_error(dissipated, law.dissipated_energy(lambda_max)) < 1e-6,
          "work of load-unload cycle = dissipated_energy(lambda_max)");
    // Reloading to lambda_max dissipates nothing, beyond it softening resumes.
    const double lambda_before = lambda_max;
    const double w_reload      = drive(law, lambda_max, 0, 0, 0.4 * dnc, 0, n);
    const double w_back        = drive(law, lambda_max, 0.4 * dnc, 0, 0, 0, n);
    check(std::abs(w_reload + w_back) < 1e-9 * phi0 &&
            lambda_max == lambda_before,
          "reloading up to lambda_max dissipates nothing");
    drive(law, lambda_max, 0, 0, 0.5 * dnc, 0, n);
    check(relative_error(lambda_max, 0.5) < 1e-12,
          "reloading beyond lambda_max softens further");
  }

  // Compression: T_n = K0 dn before failure, also after damage; tangential
  // part uses lambda = |dt/dtc|.
  {
    double lambda_max = 0;
    double tn, tt;
    law.traction(-1e-9, 0, lambda_max, tn, tt);
    check(relative_error(tn, -1e-9 * p.initial_stiffness()) < 1e-12,
          "compression: T_n = K0 dn");
    check(lambda_max == 0, "compression alone does no damage");
    drive(law, lambda_max, 0, 0, 0.3 * p.critical_normal_separation, 0, n);
    law.traction(-2e-9, 0, lambda_max, tn, tt);
    check(relative_error(tn, -2e-9 * p.initial_stiffness()) < 1e-12,
          "compression after damage keeps K0");
    double       lm2 = 0;
    const double dt  = 0.5 * p.critical_tangential_separation;
    law.traction(-1e-7, dt, lm2, tn, tt);
    check(relative_error(lm2, 0.5) < 1e-12 &&
            relative_error(tt,
                           100.0e6 * 0.5 / 0.999 *
                             p.critical_normal_separation /
                             p.critical_tangential_separation) < 1e-12,
          "shear under compression softens with lambda = |dt/dtc|");
  }
  // The elastic shortcut against the law written with lambda: separations
  // within a few rounding errors of lambda = eta (undamaged and damaged),
  // of a lambda halfway to failure and of lambda = 1, in tension
  // (lambda = |(a, b)|) and in compression (lambda = |b|).
  {
    unsigned int n_samples = 0, n_differ = 0, n_elastic = 0;
    unsigned int n_inside = 0, n_inside_differ = 0, n_inside_wrong = 0;
    unsigned int n_softening = 0, n_inside_undamaged = 0;
    for (const double eta : {p.eta0, 0.3, 0.77})
      for (unsigned int k = 0; k < 64; ++k)
        {
          const double angle = 2 * M_PI * (k + 0.37) / 64;
          for (const double target : {eta, 0.5 * (eta + 1), 1.})
            for (int ulps = -60; ulps <= 60; ++ulps)
              {
                const double scale = target * (1 + ulps * 0.5e-16);
                const double dn =
                  scale * std::cos(angle) * p.critical_normal_separation;
                const double dt =
                  scale * std::sin(angle) * p.critical_tangential_separation;
                double lm_law = eta, lm_ref = eta, tn, tt, tn_ref, tt_ref;
                law.traction(dn, dt, lm_law, tn, tt);
                reference_traction(p, dn, dt, lm_ref, tn_ref, tt_ref);
                ++n_samples;
                n_elastic += lm_ref == eta;
                n_differ += !(tn == tn_ref && tt == tt_ref && lm_law == lm_ref);
                // The tractions of the face loop's SIMD blocks: where they
                // claim the elastic branch or softening, traction()'s, with
                // its state.
                double     tn_e, tt_e, lm_e;
                const bool inside =
                  BilinearLaw::branch_traction(law.elastic_range(),
                                               eta,
                                               dn,
                                               dt,
                                               tn_e,
                                               tt_e,
                                               lm_e);
                n_inside += inside;
                n_softening += inside && lm_law != eta;
                n_inside_differ +=
                  inside && !(tn_e == tn && tt_e == tt && lm_e == lm_law);
                n_inside_wrong += inside && lm_law >= 1.;
                // and the variant for undamaged pairs: where it claims the
                // elastic branch, the pair is undamaged and stays so, with
                // traction()'s tractions
                double     tn_u, tt_u;
                const bool inside_undamaged =
                  BilinearLaw::undamaged_traction(law.elastic_range(),
                                                  eta,
                                                  dn,
                                                  dt,
                                                  tn_u,
                                                  tt_u);
                n_inside_undamaged += inside_undamaged;
                n_inside_differ +=
                  inside_undamaged &&
                  !(eta == p.eta0 && lm_law == eta && tn_u == tn && tt_u == tt);
              }
        }
    std::cout << "elastic shortcut: " << n_samples << " separations near "
              << "lambda = eta, (eta + 1) / 2 and 1, " << n_elastic
              << " elastic, " << n_differ
              << " differ from the law written with lambda\n";
    check(n_differ == 0 && n_elastic > 0 && n_elastic < n_samples,
          "the elastic shortcut is the law to the bit, on both sides of "
          "lambda = eta");
    std::cout << "branch_traction(): " << n_inside << " of " << n_samples
              << " on the elastic branch or softening (" << n_softening
              << " softening), " << n_inside_differ << " differ from the law, "
              << n_inside_wrong << " where the law fails; "
              << "undamaged_traction(): " << n_inside_undamaged
              << " on the elastic branch\n";
    double tn_f, tt_f, lm_f;
    // a failed pair, pulled apart beyond lambda = 1: not inside, and its
    // state stays
    const bool failed_inside =
      BilinearLaw::branch_traction(law.elastic_range(),
                                   1.,
                                   2 * p.critical_normal_separation,
                                   0.,
                                   tn_f,
                                   tt_f,
                                   lm_f);
    check(n_inside_differ == 0 && n_inside_wrong == 0 && n_softening > 0 &&
            n_inside > n_softening && n_inside < n_samples &&
            n_inside_undamaged > 0 &&
            n_inside_undamaged < n_inside - n_softening && !failed_inside &&
            lm_f == 1.,
          "branch_traction() and undamaged_traction() are the law to the "
          "bit, tractions and state, where they claim the elastic branch (or "
          "softening); never where the law fails");
  }
  return pbx_tests::exit_code();
}
