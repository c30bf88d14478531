// The binder law updates the cells of a history block side by side in SIMD
// lanes when they integrate the same branches, and one by one otherwise.
// Both must give, for every cell, the same numbers to the bit as that cell
// alone in a batch of its own. 19 cells (two full blocks and one of three),
// each with its own temperature and load history (stretch, shear, volume
// change, rotation; viscoelastic_tools.h) and time steps switching between
// 0.1 and 30 ns, so that the cells of a block fold different numbers of
// branches at some steps and the same at others (the second block's cells
// share one temperature history); the stresses, stored energies,
// dissipations and accumulated dissipations of the batch are compared with
// those of the lone cells, exactly.

#include <pbx/material/viscoelastic.h>

#include <cmath>
#include <iostream>
#include <tests.h>
#include <vector>

#include "viscoelastic_tools.h"

using namespace pbx::Material;
using namespace viscoelastic_tests;

namespace
{
  const unsigned int n_cells = 19;

  double
  temperature(const unsigned int cell, const double t)
  {
    const double u = t / 4e-6;
    // the cells of the second block heat and cool alike; the others each
    // at its own amplitude and phase, or stay at 300 K
    if (cell >= 8 && cell < 16)
      return 296. + 40. * std::sin(6.2831853 * u) - 20. * u * u;
    if (cell % 5 == 0)
      return 300.;
    return 296. + (20. + 4. * cell) * std::sin(6.2831853 * u + 0.3 * cell) -
           20. * u * u;
  }
} // namespace

int
main()
{
  const auto          law_ptr = make_law();
  const Viscoelastic &law     = dynamic_cast<const Viscoelastic &>(*law_ptr);

  std::vector<unsigned int> all(n_cells);
  for (unsigned int c = 0; c < n_cells; ++c)
    all[c] = c;
  Cells              batch(law, all);
  std::vector<Cells> alone;
  for (unsigned int c = 0; c < n_cells; ++c)
    alone.emplace_back(law, std::vector<unsigned int>{c});

  // Block-steps whose cells integrate the same branches now and in the last
  // step (side by side), and the others (one by one).
  const unsigned int n_blocks =
    (n_cells + Viscoelastic::lanes - 1) / Viscoelastic::lanes;
  unsigned int side_by_side = 0, one_by_one = 0, differences = 0;
  double       t = 0;
  unsigned int n = 0;
  while (t < 4e-6)
    {
      const double              dt = switching_time_step(n++);
      std::vector<unsigned int> before(n_cells);
      for (unsigned int c = 0; c < n_cells; ++c)
        before[c] = batch.n_active(c);
      batch.step(t, dt, temperature);
      for (Cells &b : alone)
        b.step(t, dt, temperature);
      t += dt;

      for (unsigned int block = 0; block < n_blocks; ++block)
        {
          const unsigned int first = block * Viscoelastic::lanes;
          bool               same  = true;
          for (unsigned int c = first;
               c < std::min(n_cells, first + Viscoelastic::lanes);
               ++c)
            same = same && before[c] == before[first] &&
                   batch.n_active(c) == batch.n_active(first) &&
                   batch.n_active(c) == before[c];
          // the lanes that round the last block up are at rest at its first
          // cell's temperature: they may differ from its other cells
          if (same && first + Viscoelastic::lanes <= n_cells)
            ++side_by_side;
          else if (!same)
            ++one_by_one;
        }
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          const Cells &b  = alone[c];
          bool         ok = pbx_tests::same_bits(batch.psi[c], b.psi[0]) &&
                    pbx_tests::same_bits(batch.d[c], b.d[0]) &&
                    pbx_tests::same_bits(
                      law.accumulated_dissipation(batch.history.data(), c),
                      law.accumulated_dissipation(b.history.data(), 0));
          for (unsigned int k = 0; k < 4; ++k)
            ok = ok && pbx_tests::same_bits(batch.P[4 * c + k], b.P[k]);
          differences += !ok;
        }
    }

  std::cout << "steps: " << n << ", cells: " << n_cells << std::endl;
  pbx_tests::check(side_by_side > 50,
                   "full blocks updated side by side at many steps");
  pbx_tests::check(one_by_one > 50, "blocks updated one by one at many steps");
  pbx_tests::check(differences == 0,
                   "every cell of the batch as alone, to the bit",
                   std::to_string(differences) + " cell-steps differ");
  return pbx_tests::exit_code();
}
