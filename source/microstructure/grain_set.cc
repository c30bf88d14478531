#include <pbx/microstructure/grain_set.h>
#include <pbx/microstructure/mesh_samples.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pbx
{
  namespace Microstructure
  {
    GrainSet::GrainSet(const double side_length,
                       const double period_x,
                       const double period_y)
      : length(side_length)
      , period{{period_x, period_y}}
      , origin{{(period_x - side_length) / 2, (period_y - side_length) / 2}}
    {
      AssertThrow(period_x >= side_length && period_y >= side_length,
                  dealii::ExcMessage("GrainSet: the periods must be at least "
                                     "the side length of the view."));
    }

    void
    GrainSet::add_circle(const double x, const double y, const double radius)
    {
      Grain g;
      g.shape = Shape::circle;
      g.x     = x;
      g.y     = y;
      g.size  = radius;
      g.box   = {-radius, -radius, radius, radius};
      g.area  = M_PI * radius * radius;
      grains.push_back(g);
      index_scale = 0;
    }

    void
    GrainSet::add_diamond(const double x,
                          const double y,
                          const double half_side)
    {
      Grain g;
      g.shape        = Shape::diamond;
      g.x            = x;
      g.y            = y;
      g.size         = half_side;
      const double e = half_side * std::sqrt(2.0);
      g.box          = {-e, -e, e, e};
      g.area         = 4 * half_side * half_side;
      grains.push_back(g);
      index_scale = 0;
    }

    void
    GrainSet::add_polygon(const double                              x,
                          const double                              y,
                          const std::vector<std::array<double, 2>> &vertices)
    {
      AssertThrow(vertices.size() >= 3,
                  dealii::ExcMessage("GrainSet: a polygon needs at least "
                                     "three vertices."));
      Grain g;
      g.shape = Shape::polygon;
      g.x     = x;
      g.y     = y;
      g.size  = 0;
      g.box   = {std::numeric_limits<double>::max(),
                 std::numeric_limits<double>::max(),
                 std::numeric_limits<double>::lowest(),
                 std::numeric_limits<double>::lowest()};
      g.area  = 0;
      for (unsigned int k = 0; k < vertices.size(); ++k)
        {
          const auto  &a  = vertices[k];
          const auto  &b  = vertices[(k + 1) % vertices.size()];
          const double ex = b[0] - a[0], ey = b[1] - a[1];
          const double len = std::hypot(ex, ey);
          if (len == 0)
            continue;
          const std::array<double, 2> n{{ey / len, -ex / len}};
          const double                offset = n[0] * a[0] + n[1] * a[1];
          AssertThrow(offset > 0,
                      dealii::ExcMessage("GrainSet: the reference point of a "
                                         "polygon must lie strictly inside "
                                         "it (counter-clockwise vertices)."));
          g.normals.push_back(n);
          g.offsets.push_back(offset);
          g.area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
          g.box.x_min = std::min(g.box.x_min, a[0]);
          g.box.y_min = std::min(g.box.y_min, a[1]);
          g.box.x_max = std::max(g.box.x_max, a[0]);
          g.box.y_max = std::max(g.box.y_max, a[1]);
        }
      grains.push_back(g);
      index_scale = 0;
    }

    void
    GrainSet::build_index(const double s)
    {
      std::vector<Box> boxes;
      boxes.reserve(grains.size());
      index_extent = 0;
      for (const Grain &g : grains)
        {
          boxes.push_back({g.x + s * g.box.x_min,
                           g.y + s * g.box.y_min,
                           g.x + s * g.box.x_max,
                           g.y + s * g.box.y_max});
          index_extent = std::max({index_extent,
                                   -g.box.x_min,
                                   -g.box.y_min,
                                   g.box.x_max,
                                   g.box.y_max});
        }
      index_extent *= s;
      AssertThrow(2 * index_extent < std::min(period[0], period[1]),
                  dealii::ExcMessage("GrainSet: a grain is larger than half "
                                     "the period; use smaller grains or a "
                                     "larger domain."));
      index.build(boxes);
      index_scale = s;
    }

    void
    GrainSet::set_scale(const double s)
    {
      current_scale = s;
      build_index(s);
    }

    double
    GrainSet::max_extent() const
    {
      double e = 0;
      for (const Grain &g : grains)
        e = std::max({e, -g.box.x_min, -g.box.y_min, g.box.x_max, g.box.y_max});
      return e * current_scale;
    }

    std::array<double, 2>
    GrainSet::to_torus(const double x, const double y) const
    {
      std::array<double, 2> t{{x + origin[0], y + origin[1]}};
      for (unsigned int d = 0; d < 2; ++d)
        {
          t[d] -= period[d] * std::floor(t[d] / period[d]);
          if (t[d] >= period[d])
            t[d] -= period[d];
        }
      return t;
    }

    double
    GrainSet::periodic_difference(const double       a,
                                  const double       b,
                                  const unsigned int axis) const
    {
      const double d = b - a;
      return d - period[axis] * std::round(d / period[axis]);
    }

    double
    GrainSet::gauge(const unsigned int i,
                    const double       tx,
                    const double       ty) const
    {
      const Grain &g  = grains[i];
      const double dx = periodic_difference(g.x, tx, 0);
      const double dy = periodic_difference(g.y, ty, 1);
      switch (g.shape)
        {
          case Shape::circle:
            return std::sqrt(dx * dx + dy * dy) / g.size;
          case Shape::diamond:
            return std::max(std::abs(dx + dy), std::abs(dy - dx)) /
                   (std::sqrt(2.0) * g.size);
          case Shape::polygon:
            {
              double r = 0;
              for (unsigned int k = 0; k < g.offsets.size(); ++k)
                r = std::max(r,
                             (g.normals[k][0] * dx + g.normals[k][1] * dy) /
                               g.offsets[k]);
              return r;
            }
        }
      return std::numeric_limits<double>::infinity();
    }

    void
    GrainSet::candidates(const double               tx,
                         const double               ty,
                         std::vector<unsigned int> &result) const
    {
      result.clear();
      const double e = index_extent;
      double       sx[3], sy[3];
      unsigned int nx = 0, ny = 0;
      sx[nx++] = 0;
      if (tx < e)
        sx[nx++] = period[0];
      if (tx > period[0] - e)
        sx[nx++] = -period[0];
      sy[ny++] = 0;
      if (ty < e)
        sy[ny++] = period[1];
      if (ty > period[1] - e)
        sy[ny++] = -period[1];
      for (unsigned int a = 0; a < nx; ++a)
        for (unsigned int b = 0; b < ny; ++b)
          {
            const double x = tx + sx[a], y = ty + sy[b];
            index.query({x, y, x, y}, result);
          }
    }

    int
    GrainSet::grain_at(const double x, const double y) const
    {
      Assert(index_scale == current_scale, dealii::ExcInternalError());
      thread_local std::vector<unsigned int> found;
      const auto                             t = to_torus(x, y);
      candidates(t[0], t[1], found);
      int    best       = -1;
      double best_gauge = std::numeric_limits<double>::infinity();
      for (const unsigned int i : found)
        {
          const double g = gauge(i, t[0], t[1]);
          if (g <= current_scale && g < best_gauge)
            {
              best       = static_cast<int>(i);
              best_gauge = g;
            }
        }
      return best;
    }

    unsigned int
    GrainSet::n_grains_containing(const double x, const double y) const
    {
      thread_local std::vector<unsigned int> found;
      const auto                             t = to_torus(x, y);
      candidates(t[0], t[1], found);
      std::sort(found.begin(), found.end());
      found.erase(std::unique(found.begin(), found.end()), found.end());
      unsigned int n = 0;
      for (const unsigned int i : found)
        if (gauge(i, t[0], t[1]) <= current_scale)
          ++n;
      return n;
    }

    double
    GrainSet::area(const unsigned int i) const
    {
      return grains[i].area * current_scale * current_scale;
    }

    bool
    GrainSet::tune_scale(const double       target,
                         const MeshSamples &samples,
                         const double       s_max,
                         const double       tolerance)
    {
      build_index(s_max);
      const double              inf = std::numeric_limits<double>::infinity();
      std::vector<double>       gauges;
      std::vector<unsigned int> found;
      gauges.reserve(samples.size());
      for (const auto &p : samples.points())
        {
          const auto t = to_torus(p[0], p[1]);
          candidates(t[0], t[1], found);
          double g = inf;
          for (const unsigned int i : found)
            g = std::min(g, gauge(i, t[0], t[1]));
          gauges.push_back(g < s_max ? g : inf);
        }
      std::sort(gauges.begin(), gauges.end());

      // With the scale strictly between the (k-1)-th and k-th smallest
      // gauge exactly k samples are covered. Look for the k nearest to the
      // target for which such a gap exists.
      const long n      = gauges.size();
      const long wanted = std::lround(target * n);
      const long spread = std::lround(tolerance * n);
      for (long offset = 0; offset <= spread; ++offset)
        for (const long k : {wanted - offset, wanted + offset})
          {
            if (k < 1 || k > n)
              continue;
            const double below = gauges[k - 1];
            const double above = (k < n ? std::min(gauges[k], s_max) : s_max);
            if (below < above)
              {
                current_scale = 0.5 * (below + above);
                build_index(current_scale);
                return true;
              }
          }
      build_index(current_scale);
      return false;
    }
  } // namespace Microstructure
} // namespace pbx
