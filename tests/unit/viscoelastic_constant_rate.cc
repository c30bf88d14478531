// Constant deviatoric rate: pure shear with D = rate diag(1, -1, 0) held
// exactly constant; the Kirchhoff stress follows the closed form
// tau_xx = 2 rate [G_inf t + sum G_i tau_i A_T (1 - exp(-t/(tau_i A_T)))]
// for every time step, uniform or not (the update is exact for a constant
// rate).

#include <pbx/material/viscoelastic.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <tests.h>
#include <vector>

#include "viscoelastic_tools.h"

using namespace pbx::Material;
using namespace viscoelastic_tests;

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
