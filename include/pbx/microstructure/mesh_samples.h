#ifndef pbx_microstructure_mesh_samples_h
#define pbx_microstructure_mesh_samples_h

#include <array>
#include <vector>

namespace pbx
{
  namespace Microstructure
  {
    class Microstructure;

    /**
     * The points at which the solver samples a microstructure: the centroids
     * of the triangles of the crossed-triangle mesh of [0, L]^2 with n x n
     * squares of side h = L / n, each square split into 4 triangles by its
     * diagonals. Relative to the centre (cx, cy) of a square the centroids
     * are (cx - h/3, cy), (cx + h/3, cy), (cx, cy - h/3), (cx, cy + h/3)
     * (left, right, bottom, top triangle), each triangle of area h^2 / 4.
     * Sample 4 (j n + i) + k is triangle k of square (i, j), i counting in
     * x and j in y.
     */
    class MeshSamples
    {
    public:
      /**
       * Mesh of the square of side @p side_length (m) with element size
       * @p element_size (m): n = round(L / h) squares per side (at least 1),
       * so the actual element size is L / n.
       */
      MeshSamples(const double side_length, const double element_size);

      /** Number of squares per side. */
      unsigned int
      n_squares_per_side() const
      {
        return n;
      }

      /** Side of a square (m). */
      double
      element_size() const
      {
        return h;
      }

      /** Side of the domain (m). */
      double
      side_length() const
      {
        return length;
      }

      /** Area of one triangle (m^2). */
      double
      triangle_area() const
      {
        return h * h / 4;
      }

      /** All centroids (m). */
      const std::vector<std::array<double, 2>> &
      points() const
      {
        return centroids;
      }

      /** Number of centroids (4 n^2). */
      std::size_t
      size() const
      {
        return centroids.size();
      }

      /** The square (i, j) that sample @p k lies in. */
      std::array<unsigned int, 2>
      square_of(const std::size_t k) const
      {
        const unsigned int square = k / 4;
        return {{square % n, square / n}};
      }

      /**
       * Grain volume fraction of @p m on this mesh: the area of the
       * triangles whose centroid lies in grain, over L^2.
       */
      double
      volume_fraction(const Microstructure &m) const;

    private:
      double                             length;
      unsigned int                       n;
      double                             h;
      std::vector<std::array<double, 2>> centroids;
    };
  } // namespace Microstructure
} // namespace pbx

#endif
