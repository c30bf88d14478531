// Folding of fast branches is exact to round-off: three binder cells in one
// batch, each with its own temperature history (heating to 360 K, cooling to
// 240 K), under a load history with stretch, shear, volume change and
// rotation, with time steps switching between 0.1 and 30 ns so that branches
// move in and out of the folded set in both directions. Stresses, stored
// energy and dissipation agree with the full 22-term integration to
// round-off over the whole history. Also: a history copied mid-run (a
// restart) continues identically.

#include <pbx/material/viscoelastic.h>

#include <algorithm>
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
  const unsigned int n_cells = 3;

  double
  temperature(const unsigned int cell, const double t)
  {
    const double u = t / 4e-6;
    return 296. + (60. - 5. * cell) * std::sin(6.2831853 * u) -
           30. * u * u * (1 + 0.1 * cell);
  }

  struct Run
  {
    std::vector<double> P, stored, dissipation;
    unsigned int        n_active_min = 1000, n_active_max = 0;
    unsigned int        n_unfolded = 0, n_folded = 0;
  };

  Run
  run(const Viscoelastic &law, const double t_end)
  {
    Cells        cells(law, {0, 1, 2});
    Run          result;
    double       t = 0;
    unsigned int n = 0;
    while (t < t_end)
      {
        const double              dt = switching_time_step(n++);
        std::vector<unsigned int> before(n_cells);
        for (unsigned int c = 0; c < n_cells; ++c)
          before[c] = cells.n_active(c);
        cells.step(t, dt, temperature);
        t += dt;
        result.P.insert(result.P.end(), cells.P.begin(), cells.P.end());
        result.stored.insert(result.stored.end(),
                             cells.psi.begin(),
                             cells.psi.end());
        for (unsigned int c = 0; c < n_cells; ++c)
          {
            const unsigned int k = cells.n_active(c);
            result.n_active_min  = std::min(result.n_active_min, k);
            result.n_active_max  = std::max(result.n_active_max, k);
            result.n_unfolded += (k > before[c]);
            result.n_folded += (k < before[c]);
            result.dissipation.push_back(
              law.accumulated_dissipation(cells.history.data(), c));
          }
      }
    return result;
  }

  double
  max_difference(const std::vector<double> &a, const std::vector<double> &b)
  {
    double diff = 0, scale = 0;
    for (unsigned int i = 0; i < a.size(); ++i)
      {
        diff  = std::max(diff, std::abs(a[i] - b[i]));
        scale = std::max(scale, std::abs(b[i]));
      }
    return diff / scale;
  }
} // namespace

int
main()
{
  const auto law_folded_ptr = make_law();
  const auto law_full_ptr   = make_law("set Fold fast branches = false\n");
  const Viscoelastic &folded =
    dynamic_cast<const Viscoelastic &>(*law_folded_ptr);
  const Viscoelastic &full = dynamic_cast<const Viscoelastic &>(*law_full_ptr);

  const Run a = run(folded, 4e-6);
  const Run b = run(full, 4e-6);
  std::cout << "steps x cells: " << a.stored.size() << std::endl;
  std::cout << "branches integrated one by one: " << a.n_active_min << " to "
            << a.n_active_max << " of 22 (full: " << b.n_active_min << ")"
            << std::endl;
  pbx_tests::check(a.n_unfolded > 10 && a.n_folded > 10,
                   "branches fold and unfold repeatedly");
  pbx_tests::check(b.n_active_min == 22 && b.n_active_max == 22,
                   "no folding when switched off");
  const double dP = max_difference(a.P, b.P);
  const double dE = max_difference(a.stored, b.stored);
  const double dD = max_difference(a.dissipation, b.dissipation);
  pbx_tests::check(dP < 1e-13,
                   "stress history agrees to round-off",
                   "max |dP|/max |P| = " + std::to_string(dP));
  pbx_tests::check(dE < 1e-13, "stored energy agrees to round-off");
  pbx_tests::check(dD < 1e-13, "dissipation agrees to round-off");

  // Restart: copy the history at the middle and continue from the copy.
  {
    const Viscoelastic &law = folded;
    std::vector<double> h(law.history_size(1)), h_copy;
    law.initialize_history(h.data(), 1);
    double    F_old[4] = {1, 0, 0, 1}, F[4], P[4], P_copy[4], T = 300., psi, d;
    CellBatch batch;
    batch.n_cells       = 1;
    batch.F_old         = F_old;
    batch.F             = F;
    batch.temperature   = &T;
    batch.P             = P;
    batch.stored_energy = &psi;
    batch.dissipation   = &d;
    bool same           = true;
    for (unsigned int n = 0; n < 400; ++n)
      {
        cell_deformation(0, (n + 1) * 1e-8, F);
        if (n == 200)
          h_copy = h;
        if (n >= 200)
          {
            batch.history = h_copy.data();
            batch.P       = P_copy;
            law.update(switching_time_step(n), batch);
            batch.P = P;
          }
        batch.history = h.data();
        law.update(switching_time_step(n), batch);
        if (n >= 200)
          same = same && std::equal(P, P + 4, P_copy);
        std::copy(F, F + 4, F_old);
      }
    pbx_tests::check(same && h == h_copy, "restart from a copied history");
  }
  return pbx_tests::exit_code();
}
