#include <pbx/base/parameter_file.h>
#include <pbx/microstructure/generated_grains.h>
#include <pbx/microstructure/mesh_samples.h>
#include <pbx/microstructure/power_diagram.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pbx
{
  namespace Microstructure
  {
    namespace
    {
      std::string
      um(const double x)
      {
        std::ostringstream s;
        s << std::round(x * 1e7) / 10 << " um";
        return s.str();
      }

      /** Area fraction of the circle packing under a multifaceted cell. */
      constexpr double cell_packing_fraction = 0.75;
    } // namespace

    void
    GeneratedGrains::declare_common_parameters(
      dealii::ParameterHandler &prm,
      const double              default_volume_fraction)
    {
      prm.declare_entry(
        "Volume fraction",
        exact_string(default_volume_fraction),
        dealii::Patterns::Double(0.01, 0.95),
        "Target grain volume (area) fraction eta, as measured on the "
        "crossed-triangle mesh of element size 'Mesh element size'. Units: "
        "none.");
      prm.declare_entry("Seed",
                        "1",
                        dealii::Patterns::Integer(0),
                        "Seed of the random numbers; the same seed gives the "
                        "same microstructure. Units: none.");
      prm.declare_entry(
        "Wrap in x",
        "false",
        dealii::Patterns::Bool(),
        "Whether grains crossing x = 0 or x = L continue on the other side "
        "(periodic in x, for confined runs with periodic sides). Otherwise "
        "grains are cut by the sides. Units: none.");
      prm.declare_entry(
        "Mesh element size",
        "3e-5",
        dealii::Patterns::Double(1e-9),
        "Element size h of the crossed-triangle mesh (n x n squares, h = L / "
        "n) on which the volume fraction is measured and tuned. pbx-cfem "
        "sets it to Geometry/Element size; it matters only when the "
        "microstructure is built on its own. Units: m.");
      prm.declare_entry(
        "Minimum diameter",
        "6e-5",
        dealii::Patterns::Double(0),
        "Smallest grain diameter generated (the size distribution is "
        "truncated there); at least the mesh element size, so that every "
        "grain is resolved. Units: m.");
    }

    GeneratedGrains::Options
    GeneratedGrains::read_common_parameters(dealii::ParameterHandler &prm)
    {
      Options o;
      o.volume_fraction  = prm.get_double("Volume fraction");
      o.seed             = prm.get_integer("Seed");
      o.wrap_x           = prm.get_bool("Wrap in x");
      o.element_size     = prm.get_double("Mesh element size");
      o.minimum_diameter = prm.get_double("Minimum diameter");
      return o;
    }

    void
    GeneratedGrains::declare_normal_size(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Mean diameter",
                        "1.5e-4",
                        dealii::Patterns::Double(0),
                        "Mean grain diameter (equivalent diameter "
                        "sqrt(4 A / pi) of a grain of area A). Units: m.");
      prm.declare_entry("Diameter SD",
                        "4e-5",
                        dealii::Patterns::Double(0),
                        "Standard deviation of the grain diameter. Units: m.");
    }

    SizeDistribution
    GeneratedGrains::read_normal_size(dealii::ParameterHandler &prm) const
    {
      const double mean = prm.get_double("Mean diameter"),
                   sd   = prm.get_double("Diameter SD");
      return SizeDistribution({{mean, sd, 1.0}},
                              options.minimum_diameter,
                              mean + 4 * sd,
                              "Microstructure/" + name);
    }

    GeneratedGrains::GeneratedGrains(const std::string &name,
                                     const double       side_length,
                                     const Options     &options)
      : name(name)
      , side_length(side_length)
      , options(options)
    {
      AssertThrow(side_length > 0,
                  dealii::ExcMessage("Microstructure/" + name +
                                     ": the side length must be positive."));
      AssertThrow(options.volume_fraction > 0 && options.volume_fraction < 1,
                  dealii::ExcMessage("Microstructure/" + name +
                                     ": Volume fraction must lie strictly "
                                     "between 0 and 1."));
      AssertThrow(options.element_size > 0 &&
                    options.element_size <= side_length / 2,
                  dealii::ExcMessage(
                    "Microstructure/" + name + ": Mesh element size " +
                    um(options.element_size) +
                    " must be positive and at most half the side length."));
      AssertThrow(options.minimum_diameter >= options.element_size,
                  dealii::ExcMessage(
                    "Microstructure/" + name + ": Minimum diameter " +
                    um(options.minimum_diameter) +
                    " is smaller than the mesh element size " +
                    um(options.element_size) +
                    ", so such grains would not be resolved; set it to at "
                    "least the element size (2 elements is a good choice)."));
      requested.volume_fraction = options.volume_fraction;
    }

    void
    GeneratedGrains::check_fits(const SizeDistribution &distribution,
                                const double extent_per_diameter) const
    {
      AssertThrow(distribution.maximum() * extent_per_diameter <
                    0.25 * side_length,
                  dealii::ExcMessage(
                    "Microstructure/" + name + ": grains of diameter up to " +
                    um(distribution.maximum()) +
                    " (mean + 4 SD) are too large for a square of side " +
                    um(side_length) +
                    ": the largest grain must fit several times into the "
                    "square (diameter below about " +
                    um(0.25 * side_length / extent_per_diameter) +
                    "). Use a smaller mean diameter or SD, or a larger "
                    "square."));
    }

    std::array<double, 2>
    GeneratedGrains::periods(const double extent) const
    {
      // Without wrapping, a margin of more than the largest grain keeps the
      // periodic images out of sight.
      const double margin = 1.5 * extent + 2 * options.element_size;
      return {{options.wrap_x ? side_length : side_length + 2 * margin,
               side_length + 2 * margin}};
    }

    bool
    GeneratedGrains::tune(const double s_max, const double tolerance)
    {
      const MeshSamples samples(side_length, options.element_size);
      return grains->tune_scale(options.volume_fraction,
                                samples,
                                s_max,
                                tolerance);
    }

    void
    GeneratedGrains::generate_packing(const GrainPacking::Shape shape,
                                      const SizeDistribution   &distribution,
                                      const double              packing_limit)
    {
      const double eta = options.volume_fraction;
      AssertThrow(
        eta < packing_limit,
        dealii::ExcMessage(
          "Microstructure/" + name + ": a volume fraction of " +
          std::to_string(eta) + " cannot be reached with " +
          (shape == GrainPacking::Shape::circle ? "circles" : "diamonds") +
          ", which cannot fill more than " + std::to_string(packing_limit) +
          " of the plane without overlapping. Use a lower volume "
          "fraction, or 'multifaceted' grains (up to 0.95)."));

      // Half size of a grain of diameter d: radius, or half side of a
      // square of area pi d^2 / 4.
      const double half_per_diameter =
        (shape == GrainPacking::Shape::circle ? 0.5 : std::sqrt(M_PI) / 4);
      const double extent_per_diameter =
        half_per_diameter *
        (shape == GrainPacking::Shape::circle ? 1 : std::sqrt(2.));
      check_fits(distribution, extent_per_diameter);
      const auto P =
        periods(1.2 * extent_per_diameter * distribution.maximum());

      RandomSource random(options.seed);
      const auto   diameters =
        distribution.sample_area(random, eta * P[0] * P[1]);
      std::vector<double> halves;
      for (const double d : diameters)
        halves.push_back(half_per_diameter * d);
      GrainPacking packing(shape,
                           P[0],
                           P[1],
                           halves,
                           options.seed * 0x9E3779B97F4A7C15ull + 1);

      double             scale        = 1;
      const unsigned int max_attempts = 20;
      for (unsigned int attempt = 0; attempt < max_attempts;
           ++attempt, scale *= 1.005)
        {
          AssertThrow(
            packing.grow(scale),
            dealii::ExcMessage(
              "Microstructure/" + name +
              ": the grains jammed at a volume "
              "fraction of " +
              std::to_string(packing.area_fraction()) + ", below the target " +
              std::to_string(eta) +
              "; this size distribution cannot be packed that densely. Use "
              "a lower volume fraction, a wider size distribution (larger "
              "SD, or a bimodal one), or 'multifaceted' grains."));
          grains        = std::make_unique<GrainSet>(side_length, P[0], P[1]);
          const auto &c = packing.centres();
          for (unsigned int i = 0; i < c.size(); ++i)
            if (shape == GrainPacking::Shape::circle)
              grains->add_circle(c[i][0], c[i][1], packing.scale() * halves[i]);
            else
              grains->add_diamond(c[i][0],
                                  c[i][1],
                                  packing.scale() * halves[i]);
          // Hit the target to a triangle if the grains can grow that far,
          // else grow the packing a little and try again; at the last
          // attempt accept what is within 0.005.
          if (tune(packing.separation_ratio(1.2) * (1 - 1e-9),
                   attempt + 1 < max_attempts ? 1e-4 : 5e-3))
            {
              requested.diameter_mean = distribution.mean();
              requested.diameter_sd   = distribution.sd();
              std::ostringstream s;
              s << grains->size() << " grains generated, size factor "
                << std::round(1000 * packing.scale() * grains->scale()) / 1000;
              details = s.str();
              return;
            }
        }
      AssertThrow(false,
                  dealii::ExcMessage(
                    "Microstructure/" + name +
                    ": could not reach the target volume fraction " +
                    std::to_string(eta) +
                    " on the mesh; use a lower volume fraction."));
    }

    void
    GeneratedGrains::generate_cells(const SizeDistribution &distribution)
    {
      const double eta = options.volume_fraction;
      AssertThrow(eta <= 0.95,
                  dealii::ExcMessage(
                    "Microstructure/" + name +
                    ": volume fractions above 0.95 leave binder layers too "
                    "thin to resolve; use at most 0.95."));
      // The cell of a grain of diameter d is about d / sqrt(eta) across,
      // up to twice that in the worst direction.
      const double extent_per_diameter = 1.2 / std::sqrt(eta);
      check_fits(distribution, extent_per_diameter);
      const auto P = periods(extent_per_diameter * distribution.maximum());

      // Circles with the grain sizes, scaled to a loose packing: their
      // power diagram has cells with the same relative sizes.
      RandomSource random(options.seed);
      const auto   diameters =
        distribution.sample_area(random, eta * P[0] * P[1]);
      const double        factor = std::sqrt(cell_packing_fraction / eta) / 2;
      std::vector<double> radii;
      for (const double d : diameters)
        radii.push_back(factor * d);
      GrainPacking packing(GrainPacking::Shape::circle,
                           P[0],
                           P[1],
                           radii,
                           options.seed * 0x9E3779B97F4A7C15ull + 1);
      AssertThrow(packing.grow(1.0),
                  dealii::ExcMessage("Microstructure/" + name +
                                     ": the seed packing jammed; use a "
                                     "wider size distribution."));
      std::vector<double> r;
      for (const double x : radii)
        r.push_back(x * packing.scale());
      const auto cells = power_diagram_cells(packing.centres(), r, P[0], P[1]);

      // Each cell relative to its centroid, with its area.
      struct Cell
      {
        std::array<double, 2>              centroid;
        std::vector<std::array<double, 2>> vertices;
        double                             area;
        double                             wanted;
      };
      std::vector<Cell> shapes;
      for (unsigned int i = 0; i < cells.size(); ++i)
        {
          const auto &cell = cells[i];
          if (cell.size() < 3)
            continue;
          double a = 0, cx = 0, cy = 0;
          for (unsigned int k = 0; k < cell.size(); ++k)
            {
              const auto  &p = cell[k];
              const auto  &q = cell[(k + 1) % cell.size()];
              const double w = p[0] * q[1] - q[0] * p[1];
              a += w;
              cx += (p[0] + q[0]) * w;
              cy += (p[1] + q[1]) * w;
            }
          if (a <= 0)
            continue;
          cx /= 3 * a;
          cy /= 3 * a;
          Cell c;
          c.centroid = {{cx - P[0] * std::floor(cx / P[0]),
                         cy - P[1] * std::floor(cy / P[1])}};
          for (const auto &p : cell)
            c.vertices.push_back({{p[0] - cx, p[1] - cy}});
          c.area   = a / 2;
          c.wanted = diameters[i];
          shapes.push_back(std::move(c));
        }

      // Power cells have a narrower size spread than their circles. Shrink
      // each cell by its own factor toward the diameter drawn for it
      // (within [0.7, 1 / sqrt(eta)] times the common factor), then tune
      // the common factor; if the target cannot be reached so, shrink all
      // cells alike.
      double ratio_sum = 0, area_sum = 0;
      for (const Cell &c : shapes)
        {
          ratio_sum += c.area * c.wanted / std::sqrt(4 * c.area / M_PI);
          area_sum += c.area;
        }
      const double mean_ratio = ratio_sum / area_sum;
      for (const bool individual : {true, false})
        {
          grains         = std::make_unique<GrainSet>(side_length, P[0], P[1]);
          double largest = 0;
          for (const Cell &c : shapes)
            {
              double f = 1;
              if (individual)
                f = std::clamp(c.wanted / std::sqrt(4 * c.area / M_PI) /
                                 mean_ratio,
                               0.7,
                               0.98 / std::sqrt(eta));
              largest                              = std::max(largest, f);
              std::vector<std::array<double, 2>> v = c.vertices;
              for (auto &p : v)
                p = {{f * p[0], f * p[1]}};
              grains->add_polygon(c.centroid[0], c.centroid[1], v);
            }
          if (tune((1 - 1e-9) / largest, 1e-4))
            break;
          AssertThrow(individual,
                      dealii::ExcMessage(
                        "Microstructure/" + name +
                        ": could not reach the target volume fraction " +
                        std::to_string(eta) + " on the mesh."));
        }
      requested.diameter_mean = distribution.mean();
      requested.diameter_sd   = distribution.sd();
      std::ostringstream s;
      s << grains->size() << " grains generated, shrink factor "
        << std::round(1000 * grains->scale()) / 1000;
      details = s.str();
    }

    std::string
    GeneratedGrains::description() const
    {
      std::ostringstream s;
      s << name << ": target volume fraction " << options.volume_fraction
        << " on a " << um(options.element_size) << " mesh, seed "
        << options.seed << (options.wrap_x ? ", wrapped in x" : "") << "; "
        << details;
      return s.str();
    }

    Phase
    GeneratedGrains::phase_at(const double x, const double y) const
    {
      return grains->grain_at(x, y) >= 0 ? grain : binder;
    }

    int
    GeneratedGrains::grain_at(const double x, const double y) const
    {
      return grains->grain_at(x, y);
    }

    Request
    GeneratedGrains::request() const
    {
      return requested;
    }
  } // namespace Microstructure
} // namespace pbx
