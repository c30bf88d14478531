#include <pbx/microstructure/box_index.h>
#include <pbx/microstructure/power_diagram.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>

namespace pbx
{
  namespace Microstructure
  {
    namespace
    {
      using Polygon = std::vector<std::array<double, 2>>;

      /** Keep the part of convex @p polygon where n . x <= b. */
      Polygon
      clip(const Polygon &polygon, const std::array<double, 2> &n, double b)
      {
        Polygon result;
        result.reserve(polygon.size() + 1);
        for (unsigned int k = 0; k < polygon.size(); ++k)
          {
            const auto  &p  = polygon[k];
            const auto  &q  = polygon[(k + 1) % polygon.size()];
            const double fp = n[0] * p[0] + n[1] * p[1] - b;
            const double fq = n[0] * q[0] + n[1] * q[1] - b;
            if (fp <= 0)
              result.push_back(p);
            if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0))
              {
                const double t = fp / (fp - fq);
                result.push_back(
                  {{p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])}});
              }
          }
        return result;
      }
    } // namespace

    std::vector<std::vector<std::array<double, 2>>>
    power_diagram_cells(const std::vector<std::array<double, 2>> &centres,
                        const std::vector<double>                &radii,
                        const double                              period_x,
                        const double                              period_y)
    {
      const unsigned int   n = centres.size();
      std::vector<Polygon> cells(n);
      if (n == 0)
        return cells;
      const double r_max = *std::max_element(radii.begin(), radii.end());

      // Mean spacing of the sites bounds the cells of a packing; the
      // starting square is generous.
      const double spacing = std::sqrt(period_x * period_y / n);
      const double half    = std::min(0.5 * std::min(period_x, period_y),
                                   4 * std::max(r_max, spacing));
      // A site j can cut the starting square of site i only if the
      // bisecting line is closer than the square's corner, which needs
      // (d^2 - r_max^2) / (2 d) < sqrt(2) half.
      const double corner = std::sqrt(2.) * half;
      const double reach  = corner + std::sqrt(corner * corner + r_max * r_max);

      BoxIndex         index;
      std::vector<Box> points;
      for (const auto &c : centres)
        points.push_back({c[0], c[1], c[0], c[1]});
      index.build(points);

      std::vector<unsigned int> found;
      struct Neighbour
      {
        double                distance;
        std::array<double, 2> offset;
        unsigned int          j;
      };
      std::vector<Neighbour> neighbours;
      const double           periods[2] = {period_x, period_y};
      for (unsigned int i = 0; i < n; ++i)
        {
          neighbours.clear();
          for (int a = -1; a <= 1; ++a)
            for (int b = -1; b <= 1; ++b)
              {
                const double sx = a * periods[0], sy = b * periods[1];
                const Box    q{centres[i][0] - reach + sx,
                            centres[i][1] - reach + sy,
                            centres[i][0] + reach + sx,
                            centres[i][1] + reach + sy};
                if (q.x_max < 0 || q.x_min > periods[0] || q.y_max < 0 ||
                    q.y_min > periods[1])
                  continue;
                found.clear();
                index.query(q, found);
                for (const unsigned int j : found)
                  {
                    if (j == i && a == 0 && b == 0)
                      continue;
                    const std::array<double, 2> d{
                      {centres[j][0] - sx - centres[i][0],
                       centres[j][1] - sy - centres[i][1]}};
                    const double distance = std::hypot(d[0], d[1]);
                    if (distance < reach && distance > 0)
                      neighbours.push_back({distance, d, j});
                  }
              }
          std::sort(neighbours.begin(),
                    neighbours.end(),
                    [](const Neighbour &x, const Neighbour &y) {
                      return x.distance < y.distance ||
                             (x.distance == y.distance && x.j < y.j);
                    });

          // The cell relative to its site, clipped by one bisector after
          // the other: 2 x . d <= |d|^2 + r_i^2 - r_j^2.
          Polygon cell{{{-half, -half}},
                       {{half, -half}},
                       {{half, half}},
                       {{-half, half}}};
          for (const Neighbour &nb : neighbours)
            {
              const double b =
                0.5 * (nb.distance * nb.distance + radii[i] * radii[i] -
                       radii[nb.j] * radii[nb.j]);
              cell = clip(cell, nb.offset, b);
              if (cell.size() < 3)
                break;
            }
          for (auto &v : cell)
            {
              v[0] += centres[i][0];
              v[1] += centres[i][1];
            }
          cells[i] = std::move(cell);
        }
      return cells;
    }
  } // namespace Microstructure
} // namespace pbx
