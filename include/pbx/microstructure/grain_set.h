#ifndef pbx_microstructure_grain_set_h
#define pbx_microstructure_grain_set_h

#include <pbx/microstructure/box_index.h>

#include <array>
#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    class MeshSamples;

    /**
     * Convex grains (circles, diamonds = squares at 45 degrees, convex
     * polygons) on a periodic rectangle [0, P_x) x [0, P_y) (m), seen through
     * the view [0, L]^2 that sits in its middle: view point (x, y) is torus
     * point (x + (P_x - L)/2, y + (P_y - L)/2). With P_x = L the grains wrap
     * across x = 0 and x = L; with P_x > L plus the largest grain the view
     * sees an open, non-periodic cut of the packing.
     *
     * Every grain i has a reference point c_i and a shape at scale 1; the
     * grains drawn are all scaled by one common factor s about their
     * reference points. A point p lies in grain i when the gauge of p - c_i
     * (the scale at which the grain would reach p) is at most s.
     */
    class GrainSet
    {
    public:
      enum class Shape
      {
        circle,
        diamond,
        polygon
      };

      /** An empty set; side of the view and periods in m. */
      GrainSet(const double side_length,
               const double period_x,
               const double period_y);

      /** Circle of @p radius (m) centred at torus point (x, y) (m). */
      void
      add_circle(const double x, const double y, const double radius);

      /**
       * Square at 45 degrees centred at (x, y) with half its side
       * @p half_side (m): |u| <= a and |v| <= a in the frame rotated by 45
       * degrees.
       */
      void
      add_diamond(const double x, const double y, const double half_side);

      /**
       * Convex polygon with vertices (m, counter-clockwise) relative to its
       * reference point (x, y), which must lie strictly inside.
       */
      void
      add_polygon(const double                              x,
                  const double                              y,
                  const std::vector<std::array<double, 2>> &vertices);

      /** Number of grains. */
      unsigned int
      size() const
      {
        return grains.size();
      }

      /** Common scale of all grains. */
      double
      scale() const
      {
        return current_scale;
      }

      /** Set the common scale (rebuilds the spatial index). */
      void
      set_scale(const double s);

      /**
       * Choose the scale s < @p s_max at which the fraction of @p samples
       * covered by grain is as close to @p target as the samples allow.
       * Returns false (and leaves the scale alone) if even s_max does not
       * come within @p tolerance of the target.
       */
      bool
      tune_scale(const double       target,
                 const MeshSamples &samples,
                 const double       s_max,
                 const double       tolerance);

      /** Label of the grain at view point (x, y) (m), or -1. */
      int
      grain_at(const double x, const double y) const;

      /** Number of grains containing view point (x, y) (m). */
      unsigned int
      n_grains_containing(const double x, const double y) const;

      /** Area of grain @p i at the current scale (m^2). */
      double
      area(const unsigned int i) const;

      /** Shape of grain @p i. */
      Shape
      shape(const unsigned int i) const
      {
        return grains[i].shape;
      }

      /** Reference point of grain @p i in torus coordinates (m). */
      std::array<double, 2>
      centre(const unsigned int i) const
      {
        return {{grains[i].x, grains[i].y}};
      }

      /**
       * Size of grain @p i at scale 1: the radius of a circle, the half
       * side of a diamond, 0 for a polygon (m).
       */
      double
      size_parameter(const unsigned int i) const
      {
        return grains[i].size;
      }

      /** Largest distance of any grain's bounding box from its reference
       * point at the current scale (m). */
      double
      max_extent() const;

      /** Periods (m). */
      std::array<double, 2>
      periods() const
      {
        return {{period[0], period[1]}};
      }

      /** Map a view point to the torus, wrapped into [0, P). */
      std::array<double, 2>
      to_torus(const double x, const double y) const;

      /** Shortest periodic difference b - a along @p axis (m). */
      double
      periodic_difference(const double       a,
                          const double       b,
                          const unsigned int axis) const;

    private:
      struct Grain
      {
        Shape  shape;
        double x, y;
        double size;
        /** Polygon edges: outward unit normals and distances from (x, y). */
        std::vector<std::array<double, 2>> normals;
        std::vector<double>                offsets;
        /** Bounding box relative to (x, y) at scale 1. */
        Box box;
        /** Area at scale 1. */
        double area;
      };

      /** Scale at which grain @p i reaches torus point (tx, ty). */
      double
      gauge(const unsigned int i, const double tx, const double ty) const;

      /** Candidate grains near torus point (tx, ty) at the index scale. */
      void
      candidates(const double               tx,
                 const double               ty,
                 std::vector<unsigned int> &result) const;

      void
      build_index(const double s);

      double                length;
      std::array<double, 2> period;
      std::array<double, 2> origin;
      std::vector<Grain>    grains;
      double                current_scale = 1;
      BoxIndex              index;
      double                index_scale  = 0;
      double                index_extent = 0;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
