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
} // namespace pbx

#endif
