// Cost of the viscoelastic binder law per cell and step (the default
// 22-term Estane table, folding on) for 12,000 cells at the default step of
// the 30 um mesh, for the three temperature situations of a run:
// - uniform: one temperature for all cells (heat off);
// - held: a different temperature per cell, unchanged between steps (the
//   steps between two thermal steps);
// - changing: a different temperature per cell, new in every step (a
//   thermal step after every mechanical step).
// Each case is timed five times over 200 steps; the fastest is printed
// (ns per cell and step), so a busy machine shows least. A smaller number
// of cells, whose history fits the caches, shows what the law costs when
// it does not wait for memory.
//
// Usage: benchmark_binder [CELLS]

#include <pbx/material/viscoelastic.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <vector>

namespace
{
  constexpr unsigned int n_steps = 200;
  constexpr double       dt      = 5.318e-10; // s

  enum class Temperatures
  {
    uniform,
    held,
    changing
  };

  double
  time_per_cell_step(const pbx::Material::Viscoelastic &law,
                     const std::size_t                  n_cells,
                     const Temperatures                 case_)
  {
    std::vector<double> history(law.history_size(n_cells)), F(4 * n_cells),
      F_old(4 * n_cells), P(4 * n_cells), psi(n_cells), dissipation(n_cells),
      T(n_cells);
    law.initialize_history(history.data(), n_cells);
    double best = 1e300;
    for (unsigned int repeat = 0; repeat < 5; ++repeat)
      {
        double seconds = 0;
        for (unsigned int step = 0; step < n_steps; ++step)
          {
            // a slow compression with shear, different in every cell
            const double s = 1e-5 * (repeat * n_steps + step + 1);
            for (std::size_t c = 0; c < n_cells; ++c)
              {
                for (unsigned int k = 0; k < 4; ++k)
                  F_old[4 * c + k] = F[4 * c + k];
                const double a = s * (1 + 1e-4 * (c % 97));
                F[4 * c + 0]   = 1 + 0.2 * a;
                F[4 * c + 1]   = 0.3 * a;
                F[4 * c + 2]   = 0;
                F[4 * c + 3]   = 1 - a;
                T[c]           = case_ == Temperatures::uniform ?
                                   300. :
                                   300. + 1e-3 * (c % 1000) +
                           (case_ == Temperatures::changing ? 1e-6 * step : 0.);
              }
            if (repeat == 0 && step == 0)
              for (std::size_t c = 0; c < n_cells; ++c)
                for (unsigned int k = 0; k < 4; ++k)
                  F_old[4 * c + k] = k == 0 || k == 3 ? 1. : 0.;
            pbx::Material::CellBatch batch;
            batch.n_cells       = n_cells;
            batch.F             = F.data();
            batch.F_old         = F_old.data();
            batch.temperature   = T.data();
            batch.history       = history.data();
            batch.P             = P.data();
            batch.stored_energy = psi.data();
            batch.dissipation   = dissipation.data();
            const auto start    = std::chrono::steady_clock::now();
            law.update(dt, batch);
            seconds += std::chrono::duration<double>(
                         std::chrono::steady_clock::now() - start)
                         .count();
          }
        best = std::min(best, seconds);
      }
    return 1e9 * best / (double(n_cells) * n_steps);
  }
} // namespace

int
main(int argc, char **argv)
{
  const long n_cells = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 12000;
  if (argc > 2 || n_cells < 1 || n_cells > 10000000)
    {
      std::cerr << "Usage: benchmark_binder [CELLS] (1 to 10,000,000 cells; "
                   "default 12000)\n";
      return 1;
    }
  const pbx::Material::Viscoelastic law(
    pbx::Material::Viscoelastic::default_parameters());
  std::cout << "viscoelastic binder law, " << n_cells << " cells ("
            << std::fixed << std::setprecision(2)
            << 8e-6 * law.n_history_values() * n_cells
            << " MB of history), step " << std::setprecision(3) << dt * 1e9
            << " ns (ns per cell and step, fastest of 5):\n";
  const char *names[] = {"uniform temperature",
                         "per-cell temperature, held",
                         "per-cell temperature, new every step"};
  for (const Temperatures t :
       {Temperatures::uniform, Temperatures::held, Temperatures::changing})
    std::cout << "  " << std::left << std::setw(38)
              << names[static_cast<int>(t)] << std::fixed
              << std::setprecision(1) << time_per_cell_step(law, n_cells, t)
              << "\n";
  return 0;
}
