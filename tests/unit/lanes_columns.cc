// The moves between rows and SIMD lanes (pbx/base/lanes.h): eight rows of
// four values, contiguous or each at its own address, and eight rows of two
// values, as one Lanes per column; and the lanes back to contiguous rows.
// Only data moves, so each value must arrive at its lane to the bit: the
// rows are distinct values (with a negative zero, a subnormal, an infinity
// and a NaN among them) read from scattered, unaligned addresses in an
// order unlike their storage.

#include <pbx/base/lanes.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <tests.h>
#include <vector>

using pbx::Lanes;
using pbx::n_lanes;
using pbx_tests::check;
using pbx_tests::same_bits;

int
main()
{
  // 41 rows of four values from an odd offset: row r at pool[1 + 4 r]
  std::vector<double> pool(1 + 4 * 41 + 3);
  for (unsigned int i = 0; i < pool.size(); ++i)
    pool[i] = 1000. * i + 0.125 * (i % 7) - 3.5;
  pool[1 + 4 * 5 + 2]  = -0.;
  pool[1 + 4 * 17 + 1] = std::numeric_limits<double>::denorm_min();
  pool[1 + 4 * 23]     = -std::numeric_limits<double>::infinity();
  pool[1 + 4 * 31 + 3] = std::numeric_limits<double>::quiet_NaN();
  const auto same      = [](const double a, const double b) {
    return same_bits(a, b) || (std::isnan(a) && std::isnan(b));
  };

  // contiguous rows 0-7 (of the pool from offset 1)
  {
    Lanes out[4];
    pbx::load_columns(pool.data() + 1, out);
    bool ok = true;
    for (unsigned int l = 0; l < n_lanes; ++l)
      for (unsigned int k = 0; k < 4; ++k)
        ok = ok && same(out[k][l], pool[1 + 4 * l + k]);
    check(ok, "load_columns: out[k][l] = p[4 l + k]");

    std::vector<double> back(4 * n_lanes + 1);
    pbx::store_columns(out, back.data() + 1);
    bool back_ok = true;
    for (unsigned int i = 0; i < 4 * n_lanes; ++i)
      back_ok = back_ok && same(back[1 + i], pool[1 + i]);
    check(back_ok, "store_columns: the inverse of load_columns");
  }

  // rows at their own addresses, in a scattered order (one repeated, as the
  // lanes past the last candidate repeat it)
  const unsigned int order[n_lanes] = {23, 5, 40, 17, 0, 31, 9, 9};
  {
    const double *rows[n_lanes];
    for (unsigned int l = 0; l < n_lanes; ++l)
      rows[l] = pool.data() + 1 + 4 * order[l];
    Lanes out[4];
    pbx::load_row_columns(rows, out);
    bool ok = true;
    for (unsigned int l = 0; l < n_lanes; ++l)
      for (unsigned int k = 0; k < 4; ++k)
        ok = ok && same(out[k][l], rows[l][k]);
    check(ok, "load_row_columns: out[k][l] = rows[l][k]");
  }

  // rows of two values at their own addresses (every other pair: odd and
  // even offsets in the pool)
  {
    const double *rows[n_lanes];
    for (unsigned int l = 0; l < n_lanes; ++l)
      rows[l] = pool.data() + 2 * order[l] + (l % 2);
    Lanes out[2];
    pbx::load_pair_columns(rows, out);
    bool ok = true;
    for (unsigned int l = 0; l < n_lanes; ++l)
      for (unsigned int k = 0; k < 2; ++k)
        ok = ok && same(out[k][l], rows[l][k]);
    check(ok, "load_pair_columns: out[k][l] = rows[l][k]");
  }

  return pbx_tests::exit_code();
}
