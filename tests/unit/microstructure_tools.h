#ifndef pbx_tests_microstructure_tools_h
#define pbx_tests_microstructure_tools_h

// Helpers shared by the microstructure unit tests.

#include <pbx/microstructure/generated_grains.h>
#include <pbx/microstructure/mesh_samples.h>
#include <pbx/microstructure/microstructure.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "../tests.h"

namespace pbx_tests
{
  namespace ms = pbx::Microstructure;

  /** Create a microstructure of @p type through the registry. */
  inline std::unique_ptr<ms::Microstructure>
  make_microstructure(const std::string                        &type,
                      const std::map<std::string, std::string> &settings,
                      const double                              side_length)
  {
    dealii::ParameterHandler prm;
    ms::Factory::declare_parameters(prm);
    prm.enter_subsection("Microstructure");
    prm.set("Type", type);
    prm.enter_subsection(type);
    for (const auto &s : settings)
      prm.set(s.first, s.second);
    prm.leave_subsection();
    prm.leave_subsection();
    const auto h = settings.find("Mesh element size");
    return ms::Factory::create(prm,
                               side_length,
                               h == settings.end() ? 3e-5 :
                                                     std::stod(h->second));
  }

  /**
   * Largest overlap between two grains of a generated microstructure,
   * relative to the smaller one, by checking every pair (no spatial index):
   * 0 if no two grains overlap. Circles and diamonds only.
   */
  inline double
  largest_overlap(const ms::GeneratedGrains &m)
  {
    const ms::GrainSet &g     = m.grain_set();
    const double        scale = g.scale();
    double              worst = 0;
    for (unsigned int i = 0; i < g.size(); ++i)
      for (unsigned int j = i + 1; j < g.size(); ++j)
        {
          const auto   a  = g.centre(i);
          const auto   b  = g.centre(j);
          const double dx = g.periodic_difference(a[0], b[0], 0);
          const double dy = g.periodic_difference(a[1], b[1], 1);
          const double s  = scale * (g.size_parameter(i) + g.size_parameter(j));
          double       overlap = 0;
          if (g.shape(i) == ms::GrainSet::Shape::circle)
            overlap = s - std::hypot(dx, dy);
          else
            {
              const double du = std::abs(dx + dy) / std::sqrt(2.);
              const double dv = std::abs(dy - dx) / std::sqrt(2.);
              overlap         = std::min(s - du, s - dv);
            }
          const double smaller =
            scale * std::min(g.size_parameter(i), g.size_parameter(j));
          worst = std::max(worst, overlap / smaller);
        }
    return worst;
  }

  /** Number of points of a fine grid covered by more than one grain. */
  inline unsigned int
  n_multiply_covered(const ms::GeneratedGrains &m,
                     const double               side_length,
                     const unsigned int         n)
  {
    unsigned int count = 0;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i)
        if (m.grain_set().n_grains_containing((i + 0.5) * side_length / n,
                                              (j + 0.5) * side_length / n) > 1)
          ++count;
    return count;
  }

  /**
   * Generate @p type at each volume fraction of @p etas on a 30 um mesh of
   * a 3 mm square, and check the fraction measured on the mesh and that no
   * grains overlap.
   */
  inline void
  check_generator(const std::string                        &type,
                  const std::vector<double>                &etas,
                  const std::map<std::string, std::string> &settings)
  {
    const double L = 3e-3, h = 3e-5;
    for (const double eta : etas)
      {
        auto s                  = settings;
        s["Volume fraction"]    = std::to_string(eta);
        s["Mesh element size"]  = std::to_string(h);
        const auto            m = make_microstructure(type, s, L);
        const auto           &g = dynamic_cast<const ms::GeneratedGrains &>(*m);
        const ms::MeshSamples mesh(L, h);
        const double          measured = mesh.volume_fraction(*m);
        std::cout << type << " eta " << eta << ": measured "
                  << std::round(measured * 100) / 100 << std::endl;
        check(std::abs(measured - eta) <= 0.01,
              "  within 0.01 of the target",
              "measured " + std::to_string(measured));
        if (g.grain_set().shape(0) == ms::GrainSet::Shape::polygon)
          check(n_multiply_covered(g, L, 500) == 0, "  no overlap");
        else
          {
            const double overlap = largest_overlap(g);
            check(overlap <= 0,
                  "  no overlap",
                  "relative overlap " + std::to_string(overlap));
          }
        check(g.grain_set().size() > 20, "  many grains");
      }
  }
} // namespace pbx_tests

#endif
