#include <pbx/microstructure/box_index.h>
#include <pbx/microstructure/grain_packing.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pbx
{
  namespace Microstructure
  {
    namespace
    {
      /** Area fraction up to which random sequential addition is used. */
      constexpr double placement_fraction = 0.4;
      /** Largest overlap left, relative to the smaller of the two grains. */
      constexpr double overlap_tolerance = 1e-3;
      /** Gauss-Seidel sweeps allowed per growth step. */
      constexpr unsigned int max_sweeps = 3000;
      /** Monte Carlo sweeps allowed for the compression. */
      constexpr unsigned int max_compression_sweeps = 50000;
      /** The compression stops when the scale has not grown by a relative
       * 1e-5 in this many sweeps. */
      constexpr unsigned int stall_sweeps = 500;
      /** Restarts of a stalled compression. */
      constexpr unsigned int max_restarts = 4;
      /** Overlaps are removed with this over-relaxation factor. */
      constexpr double over_relaxation = 1.2;

      /**
       * Call @p f(shift_x, shift_y) for the periodic shifts under which a
       * box [lo, hi] (which may stick out of [0, P)) can meet boxes of
       * grains centred in [0, P).
       */
      template <typename F>
      void
      for_each_shift(const Box                   &b,
                     const std::array<double, 2> &period,
                     const double                 extent,
                     const F                     &f)
      {
        double       sx[3], sy[3];
        unsigned int nx = 0, ny = 0;
        sx[nx++] = 0;
        if (b.x_min < extent)
          sx[nx++] = period[0];
        if (b.x_max > period[0] - extent)
          sx[nx++] = -period[0];
        sy[ny++] = 0;
        if (b.y_min < extent)
          sy[ny++] = period[1];
        if (b.y_max > period[1] - extent)
          sy[ny++] = -period[1];
        for (unsigned int a = 0; a < nx; ++a)
          for (unsigned int c = 0; c < ny; ++c)
            f(sx[a], sy[c]);
      }
    } // namespace

    GrainPacking::GrainPacking(const Shape                shape,
                               const double               period_x,
                               const double               period_y,
                               const std::vector<double> &half_sizes,
                               const std::uint64_t        seed)
      : shape(shape)
      , period{{period_x, period_y}}
      , size(half_sizes)
      , random(seed)
    {
      for (const double s : size)
        {
          AssertThrow(s > 0,
                      dealii::ExcMessage(
                        "GrainPacking: grain sizes must be positive."));
          area.push_back(shape == Shape::circle ? M_PI * s * s : 4 * s * s);
        }
      position.resize(size.size(), {{0, 0}});
    }

    double
    GrainPacking::area_fraction() const
    {
      const double a = std::accumulate(area.begin(), area.end(), 0.0);
      return a * current_scale * current_scale / (period[0] * period[1]);
    }

    std::array<double, 2>
    GrainPacking::difference(const unsigned int i, const unsigned int j) const
    {
      std::array<double, 2> d{
        {position[j][0] - position[i][0], position[j][1] - position[i][1]}};
      for (unsigned int k = 0; k < 2; ++k)
        d[k] -= period[k] * std::round(d[k] / period[k]);
      return d;
    }

    std::vector<std::pair<unsigned int, unsigned int>>
    GrainPacking::neighbour_pairs(const double scale, const double skin) const
    {
      const double box_factor = (shape == Shape::circle ? 1 : std::sqrt(2.));
      std::vector<Box> boxes;
      boxes.reserve(size.size());
      double extent = 0;
      for (unsigned int i = 0; i < size.size(); ++i)
        {
          const double e = scale * size[i] * box_factor + skin / 2;
          extent         = std::max(extent, e);
          boxes.push_back({position[i][0] - e,
                           position[i][1] - e,
                           position[i][0] + e,
                           position[i][1] + e});
        }
      BoxIndex index;
      index.build(boxes);
      std::vector<std::pair<unsigned int, unsigned int>> pairs;
      std::vector<unsigned int>                          found;
      for (unsigned int i = 0; i < size.size(); ++i)
        {
          found.clear();
          for_each_shift(boxes[i],
                         period,
                         extent,
                         [&](const double sx, const double sy) {
                           const Box &b = boxes[i];
                           index.query({b.x_min + sx,
                                        b.y_min + sy,
                                        b.x_max + sx,
                                        b.y_max + sy},
                                       found);
                         });
          for (const unsigned int j : found)
            if (j > i)
              pairs.emplace_back(i, j);
        }
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      return pairs;
    }

    void
    GrainPacking::place()
    {
      const double phi_1 = std::accumulate(area.begin(), area.end(), 0.0) /
                           (period[0] * period[1]);
      current_scale = std::min(1.0, std::sqrt(placement_fraction / phi_1));

      std::vector<unsigned int> order(size.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(),
                       order.end(),
                       [this](const unsigned int a, const unsigned int b) {
                         return size[a] > size[b];
                       });

      const double box_factor = (shape == Shape::circle ? 1 : std::sqrt(2.));
      const double extent =
        current_scale * box_factor *
        (size.empty() ? 0 : *std::max_element(size.begin(), size.end()));
      BoxIndex                  index;
      std::vector<unsigned int> found;
      for (const unsigned int i : order)
        {
          const double e = current_scale * size[i] * box_factor;
          for (unsigned int attempt = 0; attempt < 200; ++attempt)
            {
              position[i] = {
                {random.uniform(0, period[0]), random.uniform(0, period[1])}};
              const Box b{position[i][0] - e,
                          position[i][1] - e,
                          position[i][0] + e,
                          position[i][1] + e};
              found.clear();
              for_each_shift(b,
                             period,
                             extent,
                             [&](const double sx, const double sy) {
                               index.query({b.x_min + sx,
                                            b.y_min + sy,
                                            b.x_max + sx,
                                            b.y_max + sy},
                                           found);
                             });
              bool free = true;
              for (const unsigned int j : found)
                {
                  const auto   d = difference(i, j);
                  const double s = current_scale * (size[i] + size[j]);
                  if (shape == Shape::circle ?
                        d[0] * d[0] + d[1] * d[1] < s * s :
                        (std::abs(d[0] + d[1]) < std::sqrt(2.) * s &&
                         std::abs(d[1] - d[0]) < std::sqrt(2.) * s))
                    {
                      free = false;
                      break;
                    }
                }
              if (free)
                break;
            }
          index.insert({position[i][0] - e,
                        position[i][1] - e,
                        position[i][0] + e,
                        position[i][1] + e},
                       i);
        }
      placed = true;
    }

    bool
    GrainPacking::relax(const double scale)
    {
      if (size.empty())
        return true;
      const double mean_size =
        std::accumulate(size.begin(), size.end(), 0.0) / size.size();
      const double        skin  = 0.4 * scale * mean_size;
      auto                pairs = neighbour_pairs(scale, skin);
      std::vector<double> moved(size.size(), 0.0);
      const double        s2 = std::sqrt(0.5);

      for (unsigned int sweep = 0; sweep < max_sweeps; ++sweep)
        {
          double largest = 0;
          for (const auto &pair : pairs)
            {
              const unsigned int i = pair.first, j = pair.second;
              const auto         d = difference(i, j);
              const double       s = scale * (size[i] + size[j]);
              double             depth, nx, ny;
              if (shape == Shape::circle)
                {
                  const double r2 = d[0] * d[0] + d[1] * d[1];
                  if (r2 >= s * s)
                    continue;
                  const double r = std::sqrt(r2);
                  depth          = s - r;
                  if (r > 0)
                    {
                      nx = d[0] / r;
                      ny = d[1] / r;
                    }
                  else
                    {
                      const double angle = 2 * M_PI * random.uniform();
                      nx                 = std::cos(angle);
                      ny                 = std::sin(angle);
                    }
                }
              else
                {
                  const double du = s2 * (d[0] + d[1]);
                  const double dv = s2 * (d[1] - d[0]);
                  const double ou = s - std::abs(du);
                  const double ov = s - std::abs(dv);
                  if (ou <= 0 || ov <= 0)
                    continue;
                  if (ou < ov)
                    {
                      depth          = ou;
                      const double g = (du >= 0 ? s2 : -s2);
                      nx             = g;
                      ny             = g;
                    }
                  else
                    {
                      depth          = ov;
                      const double g = (dv >= 0 ? s2 : -s2);
                      nx             = -g;
                      ny             = g;
                    }
                }
              largest =
                std::max(largest, depth / (scale * std::min(size[i], size[j])));
              const double push = over_relaxation * depth;
              const double wi   = area[j] / (area[i] + area[j]);
              position[i][0] -= nx * push * wi;
              position[i][1] -= ny * push * wi;
              position[j][0] += nx * push * (1 - wi);
              position[j][1] += ny * push * (1 - wi);
              moved[i] += push * wi;
              moved[j] += push * (1 - wi);
            }
          for (auto &p : position)
            for (unsigned int k = 0; k < 2; ++k)
              p[k] -= period[k] * std::floor(p[k] / period[k]);
          if (largest < overlap_tolerance)
            return true;
          // Rebuild the neighbour list once two grains may have closed the
          // skin between them.
          if (*std::max_element(moved.begin(), moved.end()) > 0.5 * skin)
            {
              pairs = neighbour_pairs(scale, skin);
              std::fill(moved.begin(), moved.end(), 0.0);
            }
        }
      return false;
    }

    bool
    GrainPacking::grow(const double scale)
    {
      if (!placed)
        {
          place();
          current_scale = std::min(current_scale, scale);
          if (!relax(current_scale))
            return false;
        }
      while (current_scale < scale)
        {
          const double phi  = area_fraction();
          const double step = (phi < 0.7 ? 0.01 : 0.005);
          const double next =
            std::min(scale, current_scale * std::sqrt((phi + step) / phi));
          if (!relax(next))
            {
              // Overlap removal jammed: take the configuration as it is,
              // shrink it until nothing overlaps, and continue with hard
              // particle Monte Carlo compression.
              current_scale = next;
              current_scale *=
                std::min(1.0, separation_ratio(2.0)) * (1 - 1e-9);
              // A stalled compression often gets going again after the
              // grains are given a little room.
              for (unsigned int restart = 0; restart < max_restarts; ++restart)
                {
                  if (compress(scale))
                    return true;
                  if (restart + 1 < max_restarts)
                    current_scale *= 0.99;
                }
              return false;
            }
          current_scale = next;
        }
      return true;
    }

    double
    GrainPacking::pair_ratio(const unsigned int           i,
                             const unsigned int           j,
                             const std::array<double, 2> &xi) const
    {
      // Positions lie within a period of each other (trial moves are
      // small), so one conditional shift gives the nearest image.
      std::array<double, 2> d{{position[j][0] - xi[0], position[j][1] - xi[1]}};
      for (unsigned int k = 0; k < 2; ++k)
        if (d[k] > 0.5 * period[k])
          d[k] -= period[k];
        else if (d[k] < -0.5 * period[k])
          d[k] += period[k];
      const double s = current_scale * (size[i] + size[j]);
      if (shape == Shape::circle)
        return std::sqrt(d[0] * d[0] + d[1] * d[1]) / s;
      const double s2 = std::sqrt(0.5);
      return std::max(std::abs(s2 * (d[0] + d[1])),
                      std::abs(s2 * (d[1] - d[0]))) /
             s;
    }

    bool
    GrainPacking::compress(const double scale)
    {
      const unsigned int n = size.size();
      if (n < 2)
        {
          current_scale = scale;
          return true;
        }
      const double mean_size =
        std::accumulate(size.begin(), size.end(), 0.0) / n;
      const double max_size   = *std::max_element(size.begin(), size.end());
      const double box_factor = (shape == Shape::circle ? 1 : std::sqrt(2.));
      double       amplitude  = 0.01 * mean_size * current_scale;

      std::vector<unsigned int>                          start, neighbours;
      std::vector<std::pair<unsigned int, unsigned int>> pairs;
      double                                             skin = 0, used = 0;
      const auto                                         build = [&]() {
        skin = 0.5 * mean_size * current_scale;
        pairs = neighbour_pairs(current_scale, skin);
        start.assign(n + 1, 0);
        for (const auto &p : pairs)
          {
            ++start[p.first + 1];
            ++start[p.second + 1];
          }
        for (unsigned int i = 0; i < n; ++i)
          start[i + 1] += start[i];
        neighbours.resize(start[n]);
        std::vector<unsigned int> fill(start.begin(), start.end() - 1);
        for (const auto &p : pairs)
          {
            neighbours[fill[p.first]++] = p.second;
            neighbours[fill[p.second]++] = p.first;
          }
        used = 0;
      };
      build();

      double       best       = current_scale;
      unsigned int since_best = 0;
      for (unsigned int sweep = 0; sweep < max_compression_sweeps; ++sweep)
        {
          // The neighbour list stays valid while the moves and the growth
          // since it was built use up less than its skin.
          if (used + 2 * std::sqrt(2.) * amplitude > 0.5 * skin)
            build();
          unsigned int accepted = 0;
          double       largest  = 0;
          for (unsigned int i = 0; i < n; ++i)
            {
              const double                step = amplitude;
              const std::array<double, 2> trial{
                {position[i][0] + step * random.uniform(-1, 1),
                 position[i][1] + step * random.uniform(-1, 1)}};
              bool free = true;
              for (unsigned int k = start[i]; k < start[i + 1]; ++k)
                if (pair_ratio(i, neighbours[k], trial) <= 1)
                  {
                    free = false;
                    break;
                  }
              if (free)
                {
                  position[i] = trial;
                  ++accepted;
                  largest = std::max(largest, step);
                }
            }
          for (auto &p : position)
            for (unsigned int k = 0; k < 2; ++k)
              p[k] -= period[k] * std::floor(p[k] / period[k]);
          used += 2 * std::sqrt(2.) * largest;

          const double rate = static_cast<double>(accepted) / n;
          if (rate < 0.25)
            amplitude *= 0.9;
          else if (rate > 0.45)
            amplitude = std::min(amplitude * 1.1, skin / 12);

          // Grow by half the room the closest pair leaves.
          double ratio = 2;
          for (const auto &p : pairs)
            ratio =
              std::min(ratio, pair_ratio(p.first, p.second, position[p.first]));
          if (used > 0.5 * skin)
            {
              build();
              ratio = 2;
              for (const auto &p : pairs)
                ratio =
                  std::min(ratio,
                           pair_ratio(p.first, p.second, position[p.first]));
            }
          const double grown = std::min(
            {scale,
             current_scale * (1 + 0.5 * (ratio - 1)),
             current_scale + (skin - used) / (2 * box_factor * max_size)});
          used += 2 * box_factor * max_size * (grown - current_scale);
          current_scale = grown;
          if (current_scale >= scale)
            return true;
          if (current_scale > best * (1 + 1e-5))
            {
              best       = current_scale;
              since_best = 0;
            }
          else if (++since_best > stall_sweeps)
            return false;
        }
      return false;
    }

    double
    GrainPacking::separation_ratio(const double cap) const
    {
      const auto   pairs = neighbour_pairs(current_scale * cap, 0);
      double       ratio = cap;
      const double s2    = std::sqrt(0.5);
      for (const auto &pair : pairs)
        {
          const unsigned int i = pair.first, j = pair.second;
          const auto         d = difference(i, j);
          const double       s = current_scale * (size[i] + size[j]);
          const double       r =
            (shape == Shape::circle ? std::sqrt(d[0] * d[0] + d[1] * d[1]) / s :
                                      std::max(std::abs(s2 * (d[0] + d[1])),
                                               std::abs(s2 * (d[1] - d[0]))) /
                                        s);
          ratio = std::min(ratio, r);
        }
      return ratio;
    }
  } // namespace Microstructure
} // namespace pbx
