#include <pbx/microstructure/mesh_samples.h>
#include <pbx/microstructure/microstructure.h>

#include <deal.II/base/exceptions.h>

#include <cmath>

namespace pbx
{
  namespace Microstructure
  {
    MeshSamples::MeshSamples(const double side_length,
                             const double element_size)
      : length(side_length)
    {
      AssertThrow(side_length > 0 && element_size > 0 &&
                    element_size <= side_length,
                  dealii::ExcMessage(
                    "Mesh samples: the side length and element size must be "
                    "positive and the element size at most the side length "
                    "(m)."));
      n = std::max<long>(1, std::lround(side_length / element_size));
      h = side_length / n;
      centroids.reserve(4 * std::size_t(n) * n);
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int i = 0; i < n; ++i)
          {
            const double cx = (i + 0.5) * h;
            const double cy = (j + 0.5) * h;
            centroids.push_back({{cx - h / 3, cy}});
            centroids.push_back({{cx + h / 3, cy}});
            centroids.push_back({{cx, cy - h / 3}});
            centroids.push_back({{cx, cy + h / 3}});
          }
    }

    double
    MeshSamples::volume_fraction(const Microstructure &m) const
    {
      std::size_t n_grain = 0;
      for (const auto &p : centroids)
        if (m.phase_at(p[0], p[1]) == grain)
          ++n_grain;
      return static_cast<double>(n_grain) / centroids.size();
    }
  } // namespace Microstructure
} // namespace pbx
