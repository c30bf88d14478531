#ifndef pbx_microstructure_grain_packing_h
#define pbx_microstructure_grain_packing_h

#include <pbx/microstructure/random_source.h>

#include <array>
#include <utility>
#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    /**
     * Dense random packing of circles or of diamonds (squares at 45 degrees,
     * all with the same orientation) on the periodic rectangle
     * [0, P_x) x [0, P_y) (m), in three stages:
     *
     * 1. the grains, largest first, are placed by random sequential addition
     *    at a reduced common scale where that is easy (area fraction 0.4);
     * 2. the scale is raised in small steps; after every step the overlaps
     *    are removed by projecting overlapping pairs apart (Gauss-Seidel
     *    sweeps over a Verlet list of neighbour pairs from a Boost.Geometry
     *    R-tree), each grain moving in inverse proportion to its area;
     * 3. when that jams, hard-particle Monte Carlo compression takes over
     *    (random moves that create no overlap are accepted; after each
     *    sweep all grains grow by half the room left between the closest
     *    pair), restarted with a little room if it stalls.
     *
     * Random sequential addition alone jams near an area fraction of 0.55;
     * stages 2 and 3 rearrange the grains up to the random close packing of
     * the size distribution (about 0.83 for circles with a 25 % SD, about
     * 0.8 for diamonds).
     */
    class GrainPacking
    {
    public:
      enum class Shape
      {
        circle,
        diamond
      };

      /**
       * @p half_sizes: radius of each circle or half side of each diamond
       * at scale 1 (m). @p seed: seed of the random placement.
       */
      GrainPacking(const Shape                shape,
                   const double               period_x,
                   const double               period_y,
                   const std::vector<double> &half_sizes,
                   const std::uint64_t        seed);

      /**
       * Grow from the current scale (or, the first time, from the
       * placement) to @p scale. Returns false if the overlaps could not be
       * removed at some step: the packing is jammed; scale() then says how
       * far it got.
       */
      bool
      grow(const double scale);

      /** Current common scale of the grains. */
      double
      scale() const
      {
        return current_scale;
      }

      /** Area fraction at the current scale. */
      double
      area_fraction() const;

      /** Grain centres (m), in [0, P). */
      const std::vector<std::array<double, 2>> &
      centres() const
      {
        return position;
      }

      /** Half sizes at scale 1 (m). */
      const std::vector<double> &
      half_sizes() const
      {
        return size;
      }

      /**
       * The largest factor by which all grains can be scaled about their
       * centres (from the current scale) without any two overlapping,
       * capped at @p cap.
       */
      double
      separation_ratio(const double cap) const;

    private:
      void
      place();

      /** Pairs whose boxes, enlarged by @p skin, overlap at @p scale. */
      std::vector<std::pair<unsigned int, unsigned int>>
      neighbour_pairs(const double scale, const double skin) const;

      bool
      relax(const double scale);

      /**
       * Hard-particle Monte Carlo compression from a configuration without
       * overlaps: random moves that create no overlap are accepted, and
       * after each sweep all grains grow by half the room left between the
       * closest pair, until @p scale or until the growth stalls.
       */
      bool
      compress(const double scale);

      /** Separation ratio of grains i and j with grain i at @p xi. */
      double
      pair_ratio(const unsigned int           i,
                 const unsigned int           j,
                 const std::array<double, 2> &xi) const;

      std::array<double, 2>
      difference(const unsigned int i, const unsigned int j) const;

      Shape                              shape;
      std::array<double, 2>              period;
      std::vector<double>                size;
      std::vector<double>                area;
      std::vector<std::array<double, 2>> position;
      RandomSource                       random;
      double                             current_scale = 0;
      bool                               placed        = false;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
