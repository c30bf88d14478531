// What the machine gives right now, independent of pbx-cfem's code, so that
// figures of contrib/benchmark from different days (or machines) can be
// told apart from changes of the code: the step is bound partly by memory
// bandwidth (the binder's history, the face loop's copies), partly by
// memory latency (contact's scattered reads) and partly by the core.
// - bandwidth: a[i] = b[i] + s c[i] over three arrays of 64 MB each, far
//   beyond the caches (GB/s of the 24 bytes read and written per entry);
// - latency: a chase of dependent loads through a random cycle over 64 MB
//   (ns per load);
// - core: a chain of dependent multiplications and additions (ns per step
//   of the chain: the latency of the two in cycles over the clock speed).
// Each figure is the best of five repeats, so a busy machine shows least;
// the spread of the five is printed too.
//
// Usage: benchmark_probe

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <random>
#include <vector>

namespace
{
  using Clock = std::chrono::steady_clock;

  double
  seconds_since(const Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  // Best and worst of five runs of f, each returning its own figure.
  template <typename F>
  std::pair<double, double>
  five(const F &f, const bool larger_is_better)
  {
    std::vector<double> figures;
    for (unsigned int r = 0; r < 5; ++r)
      figures.push_back(f());
    std::sort(figures.begin(), figures.end());
    return larger_is_better ? std::make_pair(figures.back(), figures.front()) :
                              std::make_pair(figures.front(), figures.back());
  }
} // namespace

int
main()
{
  const std::size_t   n = (64u << 20) / sizeof(double);
  std::vector<double> a(n, 0.), b(n, 1.), c(n, 2.);
  const auto          triad = [&]() {
    const double s     = 1.0000001;
    const auto   start = Clock::now();
    for (unsigned int pass = 0; pass < 4; ++pass)
      {
        double *const       x = a.data();
        const double *const y = b.data();
        const double *const z = c.data();
        for (std::size_t i = 0; i < n; ++i)
          x[i] = y[i] + s * z[i];
      }
    const double t = seconds_since(start);
    b[n / 2]       = a[n / 3]; // keep the passes
    return 4 * 3 * sizeof(double) * double(n) / t / 1e9;
  };
  triad(); // the pages touched once
  const auto bandwidth = five(triad, true);

  // A random cycle through every entry: next[i] is the entry after i.
  const std::size_t          m = (64u << 20) / sizeof(std::uint32_t);
  std::vector<std::uint32_t> order(m), next(m);
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937 random(1);
  std::shuffle(order.begin(), order.end(), random);
  for (std::size_t i = 0; i < m; ++i)
    next[order[i]] = order[(i + 1) % m];
  std::uint32_t position = 0;
  const auto    chase    = [&]() {
    const std::size_t loads = 1u << 22;
    const auto        start = Clock::now();
    std::uint32_t     p     = position;
    for (std::size_t i = 0; i < loads; ++i)
      p = next[p];
    const double t = seconds_since(start);
    position       = p;
    return t / loads * 1e9;
  };
  const auto latency = five(chase, false);

  double     x     = 0.5;
  const auto chain = [&]() {
    const std::size_t steps = 1u << 26;
    const auto        start = Clock::now();
    double            y     = x;
    for (std::size_t i = 0; i < steps; ++i)
      y = y * 0.999999 + 1e-7;
    const double t = seconds_since(start);
    x              = y;
    return t / steps * 1e9;
  };
  const auto core = five(chain, false);

  std::cout << std::setprecision(3)
            << "machine probe (best of 5, worst in brackets): memory "
               "bandwidth "
            << bandwidth.first << " GB/s (" << bandwidth.second
            << "), memory latency " << latency.first << " ns per load ("
            << latency.second << "), multiply and add chain " << core.first
            << " ns per step (" << core.second
            << ")"
            // (the loops' results are used, so that none is left out)
            << (position == ~0u || x < 0 ? " " : "") << std::endl;
}
