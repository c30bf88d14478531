#ifndef pbx_base_lanes_h
#define pbx_base_lanes_h

#include <cstring>

namespace pbx
{
  /** Values processed side by side in one vector. */
  constexpr unsigned int n_lanes = 8;

  /**
   * n_lanes doubles as one vector (GCC's vector extensions: one AVX-512
   * instruction where the processor has it, two AVX2 or four SSE2
   * instructions otherwise). Each lane's arithmetic is IEEE double
   * precision, the operations written in the order written, so a loop
   * over cells in lanes gives every cell the numbers of the same loop one
   * cell at a time, to the bit (no fused multiply-adds: the build turns
   * contraction off where it compiles for the machine, and the x86-64
   * baseline has none).
   */
  using Lanes = double __attribute__((vector_size(n_lanes * sizeof(double))));

  /** n_lanes contiguous doubles from @p p (any alignment). */
  inline Lanes
  load_lanes(const double *p)
  {
    Lanes v;
    std::memcpy(&v, p, sizeof(v));
    return v;
  }

  /** @p v to n_lanes contiguous doubles at @p p (any alignment). */
  inline void
  store_lanes(double *p, const Lanes &v)
  {
    std::memcpy(p, &v, sizeof(v));
  }

  /** Index vectors of __builtin_shuffle() on Lanes. */
  using LaneIndices =
    long long __attribute__((vector_size(n_lanes * sizeof(long long))));

  namespace internal
  {
    /** Rows 0-1, 2-3, 4-5 and 6-7 of four values each (@p a0 to @p a3) as
     * four Lanes, one per column (the shuffles of load_columns()). */
    inline void
    rows_to_columns(const Lanes &a0,
                    const Lanes &a1,
                    const Lanes &a2,
                    const Lanes &a3,
                    Lanes        out[4])
    {
      static_assert(n_lanes == 8, "written for 8 lanes");
      const LaneIndices even = {0, 4, 8, 12, 1, 5, 9, 13},
                        odd  = {2, 6, 10, 14, 3, 7, 11, 15},
                        low  = {0, 1, 2, 3, 8, 9, 10, 11},
                        high = {4, 5, 6, 7, 12, 13, 14, 15};
      // columns 0 and 1 (2 and 3) of rows 0-3 and of rows 4-7
      const Lanes t0 = __builtin_shuffle(a0, a1, even),
                  t1 = __builtin_shuffle(a0, a1, odd),
                  t2 = __builtin_shuffle(a2, a3, even),
                  t3 = __builtin_shuffle(a2, a3, odd);
      out[0]         = __builtin_shuffle(t0, t2, low);
      out[1]         = __builtin_shuffle(t0, t2, high);
      out[2]         = __builtin_shuffle(t1, t3, low);
      out[3]         = __builtin_shuffle(t1, t3, high);
    }

    /** Four and two doubles as one vector. */
    using Quad = double __attribute__((vector_size(4 * sizeof(double))));
    using Pair = double __attribute__((vector_size(2 * sizeof(double))));
  } // namespace internal

  /**
   * The n_lanes rows of four values at @p p (4 n_lanes contiguous doubles,
   * row by row) as four Lanes, one per column: out[k][l] = p[4 l + k].
   * Only moves data (four loads and eight shuffles instead of a gather per
   * column).
   */
  inline void
  load_columns(const double *p, Lanes out[4])
  {
    internal::rows_to_columns(load_lanes(p),
                              load_lanes(p + 8),
                              load_lanes(p + 16),
                              load_lanes(p + 24),
                              out);
  }

  /**
   * The same for n_lanes rows of four contiguous values, each row at its
   * own address: out[k][l] = rows[l][k]. Each row is one load, so nothing
   * waits on stores just made (as lanes loaded from a scratch array filled
   * value by value would), and no gathers.
   */
  inline void
  load_row_columns(const double *const rows[n_lanes], Lanes out[4])
  {
    static_assert(n_lanes == 8, "written for 8 lanes");
    internal::Quad q[n_lanes];
    for (unsigned int l = 0; l < n_lanes; ++l)
      std::memcpy(&q[l], rows[l], sizeof(q[l]));
    internal::rows_to_columns(
      __builtin_shufflevector(q[0], q[1], 0, 1, 2, 3, 4, 5, 6, 7),
      __builtin_shufflevector(q[2], q[3], 0, 1, 2, 3, 4, 5, 6, 7),
      __builtin_shufflevector(q[4], q[5], 0, 1, 2, 3, 4, 5, 6, 7),
      __builtin_shufflevector(q[6], q[7], 0, 1, 2, 3, 4, 5, 6, 7),
      out);
  }

  /** The same for n_lanes rows of two contiguous values:
   * out[k][l] = rows[l][k], k = 0, 1. */
  inline void
  load_pair_columns(const double *const rows[n_lanes], Lanes out[2])
  {
    static_assert(n_lanes == 8, "written for 8 lanes");
    internal::Pair p[n_lanes];
    for (unsigned int l = 0; l < n_lanes; ++l)
      std::memcpy(&p[l], rows[l], sizeof(p[l]));
    const internal::Quad q01 = __builtin_shufflevector(p[0], p[1], 0, 1, 2, 3),
                         q23 = __builtin_shufflevector(p[2], p[3], 0, 1, 2, 3),
                         q45 = __builtin_shufflevector(p[4], p[5], 0, 1, 2, 3),
                         q67 = __builtin_shufflevector(p[6], p[7], 0, 1, 2, 3);
    const Lanes a = __builtin_shufflevector(q01, q23, 0, 1, 2, 3, 4, 5, 6, 7),
                b = __builtin_shufflevector(q45, q67, 0, 1, 2, 3, 4, 5, 6, 7);
    const LaneIndices even = {0, 2, 4, 6, 8, 10, 12, 14},
                      odd  = {1, 3, 5, 7, 9, 11, 13, 15};
    out[0]                 = __builtin_shuffle(a, b, even);
    out[1]                 = __builtin_shuffle(a, b, odd);
  }

  /** The inverse of load_columns(): p[4 l + k] = in[k][l]. */
  inline void
  store_columns(const Lanes in[4], double *p)
  {
    static_assert(n_lanes == 8, "written for 8 lanes");
    const LaneIndices first  = {0, 8, 1, 9, 2, 10, 3, 11},
                      second = {4, 12, 5, 13, 6, 14, 7, 15},
                      low    = {0, 1, 8, 9, 2, 3, 10, 11},
                      high   = {4, 5, 12, 13, 6, 7, 14, 15};
    // (column 0, column 1) and (2, 3) pairs of rows 0-3 and of rows 4-7
    const Lanes t0 = __builtin_shuffle(in[0], in[1], first),
                t1 = __builtin_shuffle(in[2], in[3], first),
                t2 = __builtin_shuffle(in[0], in[1], second),
                t3 = __builtin_shuffle(in[2], in[3], second);
    store_lanes(p, __builtin_shuffle(t0, t1, low));
    store_lanes(p + 8, __builtin_shuffle(t0, t1, high));
    store_lanes(p + 16, __builtin_shuffle(t2, t3, low));
    store_lanes(p + 24, __builtin_shuffle(t2, t3, high));
  }
} // namespace pbx

#endif
