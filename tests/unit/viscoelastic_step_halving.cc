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

#include <cmath>
#include <iostream>
#include <memory>
#include <tests.h>
#include <vector>

#include "viscoelastic_tools.h"

using namespace pbx::Material;
using namespace viscoelastic_tests;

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
