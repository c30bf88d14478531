// Continuity of the temperature at node junctions (eq. 18):
// 1. frictional heat on the grain|binder faces, split by eq. 17: at every
//    node junction of every face (broken or not, periodic included) the two
//    sides see the same vertex and so one temperature;
// 2. periodicity in x: a pulse centred on the periodic side x = 0 conducts
//    exactly like the same pulse centred at x = L/2, shifted by L/2 (the
//    mesh is invariant under that shift), and the copies of the vertices on
//    x = L carry the temperature of their originals on x = 0;
// 3. hot regions are connected through shared vertices, across the periodic
//    sides too: a hot disc cut by x = 0 is one region on the periodic mesh,
//    two on the non-periodic one.

#include <pbx/cohesive/bilinear_law.h>
#include <pbx/heat/temperature_field.h>

#include <map>

#include "../tests.h"
#include "heat_tools.h"

using pbx_tests::check;
using pbx_tests::rounded;

namespace
{
  const double       L    = 1e-3;
  const unsigned int n    = 16;
  const MPI_Comm     comm = MPI_COMM_WORLD;

  bool
  in_grain(const double x, const double y)
  {
    return (x - 0.45e-3) * (x - 0.45e-3) + (y - 0.5e-3) * (y - 0.5e-3) <
           0.3e-3 * 0.3e-3;
  }

  /** Squared distance in x, periodic or not. */
  double
  dx2(const double x, const double x0, const bool periodic)
  {
    double d = std::abs(x - x0);
    if (periodic)
      d = std::min(d, L - d);
    return d * d;
  }

  class Pulse : public dealii::Function<2>
  {
  public:
    Pulse(const double x0)
      : x0(x0)
    {}
    double
    value(const dealii::Point<2> &p, const unsigned int = 0) const override
    {
      const double s = 0.1e-3;
      return 300 + 50 * std::exp(-(dx2(p[0], x0, true) +
                                   (p[1] - 0.5 * L) * (p[1] - 0.5 * L)) /
                                 (2 * s * s));
    }
    const double x0;
  };

  /** Hot discs: one cut by x = 0 (wrapping), one inside. */
  class Discs : public dealii::Function<2>
  {
  public:
    double
    value(const dealii::Point<2> &p, const unsigned int = 0) const override
    {
      return 300 + 100 * hot(p[0], p[1]);
    }
    static bool
    hot(const double x, const double y)
    {
      const double r2 = 0.18e-3 * 0.18e-3;
      return dx2(x, 0, true) + (y - 0.3e-3) * (y - 0.3e-3) < r2 ||
             dx2(x, 0.55e-3, true) + (y - 0.7e-3) * (y - 0.7e-3) < r2;
    }
  };

  pbx::Heat::Parameters
  parameters(const pbx::Heat::Mode mode)
  {
    pbx::Heat::Parameters prm;
    prm.mode                  = mode;
    prm.thermal_step_interval = 0;
    prm.hot_spot_thresholds   = {399};
    return prm;
  }

  void
  frictional_heat_at_junctions()
  {
    pbx_tests::HeatMesh         mesh(L, n, true, in_grain);
    const auto                 &flat = mesh.flat;
    pbx::Heat::TemperatureField field(parameters(pbx::Heat::Mode::adiabatic));
    const auto rho = pbx_tests::densities(), c = pbx_tests::specific_heats();
    field.setup(mesh.tria, flat, rho, c, 300);
    const pbx::Heat::ThermalProperties binder{rho[0], c[0], 0.14},
      grain{rho[1], c[1], 0.40};
    // The same heat given per face and per DG node (as contact reports it).
    pbx::Heat::TemperatureField by_node(parameters(pbx::Heat::Mode::adiabatic));
    by_node.setup(mesh.tria, flat, rho, c, 300);
    unsigned int n_heated = 0;
    for (unsigned int k = 0; k < flat.n_faces; ++k)
      if (flat.face_type[k] == pbx::Cohesive::interface)
        {
          // minus side phase from its cell, the other side is the other phase
          const bool minus_grain =
            flat.face_cells[2 * k] >= static_cast<int>(flat.phase_begin[1]);
          const auto split =
            pbx::Heat::split_frictional_heat(1e-3,
                                             minus_grain ? grain : binder,
                                             minus_grain ? binder : grain);
          field.add_face_heat(k, split.first, split.second);
          for (unsigned int pair = 0; pair < 2; ++pair)
            {
              by_node.add_node_heat(flat.face_dofs[8 * k + 4 * pair],
                                    0.5 * split.first);
              by_node.add_node_heat(flat.face_dofs[8 * k + 4 * pair + 2],
                                    0.5 * split.second);
            }
          ++n_heated;
        }
    field.advance(1e-9);
    by_node.advance(1e-9);
    double node_difference = 0;
    for (unsigned int i = 0; i < field.heat_capacity().locally_owned_size();
         ++i)
      node_difference =
        std::max(node_difference,
                 std::abs(field.temperature_rise().local_element(i) -
                          by_node.temperature_rise().local_element(i)));
    node_difference = dealii::Utilities::MPI::max(node_difference, comm);
    n_heated        = dealii::Utilities::MPI::sum(n_heated, comm);

    // Both sides of every face: the node of each side by its position.
    unsigned int n_junctions = 0, n_different = 0, n_hot = 0;
    for (unsigned int k = 0; k < flat.n_faces; ++k)
      {
        const int minus = flat.face_cells[2 * k],
                  plus  = flat.face_cells[2 * k + 1];
        if (plus < 0)
          continue;
        for (unsigned int pair = 0; pair < 2; ++pair)
          {
            const double *X     = &flat.face_vertices[4 * k + 2 * pair];
            double        T[2]  = {0, 0};
            unsigned int  found = 0;
            for (const int cell : {minus, plus})
              for (unsigned int v = 0; v < 3; ++v)
                {
                  const double *Y = &flat.cell_vertices[6 * cell + 2 * v];
                  if (dx2(Y[0], X[0], true) + (Y[1] - X[1]) * (Y[1] - X[1]) <
                      1e-20)
                    T[cell == plus] =
                      field.temperature(field.cell_dofs()[3 * cell + v]),
                              ++found;
                }
            n_junctions += (found == 2);
            n_different += (found != 2 || T[0] != T[1]);
            n_hot +=
              (flat.face_type[k] == pbx::Cohesive::interface && T[0] > 300);
          }
      }
    n_junctions = dealii::Utilities::MPI::sum(n_junctions, comm);
    n_different = dealii::Utilities::MPI::sum(n_different, comm);
    n_hot       = dealii::Utilities::MPI::sum(n_hot, comm);
    std::cout << "interface faces heated: " << n_heated << "\n";
    check(n_heated > 0 && n_hot > 0, "frictional heat reached the vertices");
    check(n_junctions > 0, "node junctions compared");
    check(n_different == 0,
          "one temperature at every node junction, both sides of every face");
    check(pbx_tests::relative_error(field.total_heat(), n_heated * 1e-3) <
            1e-12,
          "all frictional heat in the field");
    check(node_difference < 1e-12,
          "heat per DG node (either side) = heat per face");
  }

  /** (x, y) -> rise for the vertices with their own value, on every rank. */
  std::map<std::pair<long, long>, double>
  vertex_values(const pbx::Heat::TemperatureField &field, const double shift)
  {
    std::vector<double> local;
    const double        h = L / n;
    for (unsigned int i = 0; i < field.heat_capacity().locally_owned_size();
         ++i)
      if (field.heat_capacity().local_element(i) > 0)
        {
          const auto &p = field.support_point(i);
          local.push_back(p[0]);
          local.push_back(p[1]);
          local.push_back(field.temperature_rise().local_element(i));
        }
    std::map<std::pair<long, long>, double> result;
    for (const auto &part : dealii::Utilities::MPI::all_gather(comm, local))
      for (std::size_t j = 0; j + 2 < part.size(); j += 3)
        {
          const long i = std::lround(2 * (part[j] + shift) / h) % (2 * n);
          result[{i, std::lround(2 * part[j + 1] / h)}] = part[j + 2];
        }
    return result;
  }

  void
  periodic_conduction()
  {
    pbx_tests::HeatMesh mesh(L, n, true, [](double, double) { return false; });
    std::map<std::pair<long, long>, double> values[2];
    double                                  copy_difference = 0;
    unsigned int                            n_copies        = 0;
    for (const unsigned int run : {0u, 1u})
      {
        pbx::Heat::TemperatureField field(
          parameters(pbx::Heat::Mode::conduction));
        field.setup(mesh.tria,
                    mesh.flat,
                    pbx_tests::densities(),
                    pbx_tests::specific_heats(),
                    300);
        field.interpolate(Pulse(run == 0 ? 0. : 0.5 * L));
        field.advance(0.05);
        // centred at x = 0: shift by L/2 onto the other run's positions
        values[run] = vertex_values(field, run == 0 ? 0.5 * L : 0.);
        if (run == 0)
          {
            std::cout << "vertices " << field.n_vertices() << " (of "
                      << field.get_dof_handler().n_dofs()
                      << " dofs), conduction sub-steps "
                      << field.n_conduction_steps() << "\n";
            // copies on x = L against their originals on x = 0
            const auto                  &T = field.temperature_rise();
            std::map<long, unsigned int> left;
            const unsigned int           n_local =
              T.locally_owned_size() + T.get_partitioner()->n_ghost_indices();
            for (unsigned int i = 0; i < n_local; ++i)
              if (field.support_point(i)[0] < 1e-9 * L)
                left[std::lround(field.support_point(i)[1] / L * 1e6)] = i;
            for (unsigned int i = 0; i < n_local; ++i)
              if (field.support_point(i)[0] > L * (1 - 1e-9))
                {
                  const auto it =
                    left.find(std::lround(field.support_point(i)[1] / L * 1e6));
                  copy_difference =
                    std::max(copy_difference,
                             it == left.end() ?
                               1e300 :
                               std::abs(T.local_element(i) -
                                        T.local_element(it->second)));
                  ++n_copies;
                }
          }
      }
    double difference = 0, peak = 0;
    bool   same_keys = values[0].size() == values[1].size();
    for (const auto &entry : values[1])
      {
        const auto it = values[0].find(entry.first);
        if (it == values[0].end())
          same_keys = false;
        else
          difference =
            std::max(difference, std::abs(it->second - entry.second));
        peak = std::max(peak, entry.second);
      }
    copy_difference = dealii::Utilities::MPI::max(copy_difference, comm);
    n_copies        = dealii::Utilities::MPI::sum(n_copies, comm);
    std::cout << "pulse peak after conduction " << rounded(peak, 5)
              << " K above T_i\n";
    check(same_keys && peak > 5 && peak < 45 && difference < 1e-10 * peak,
          "pulse across x = 0 conducts as the pulse at L/2, shifted",
          std::to_string(difference));
    check(n_copies > 0 && copy_difference == 0,
          "vertices on x = L carry the temperature of x = 0");
  }

  void
  hot_regions(const bool periodic)
  {
    pbx_tests::HeatMesh         mesh(L, n, periodic, [](double, double) {
      return false;
    });
    pbx::Heat::TemperatureField field(parameters(pbx::Heat::Mode::adiabatic));
    field.setup(mesh.tria,
                mesh.flat,
                pbx_tests::densities(),
                pbx_tests::specific_heats(),
                300);
    field.interpolate(Discs());
    // expected area: the cells whose three vertices are hot
    double area = 0;
    for (unsigned int c = 0; c < mesh.flat.n_cells; ++c)
      {
        const double *X   = &mesh.flat.cell_vertices[6 * c];
        bool          all = true;
        for (unsigned int v = 0; v < 3; ++v)
          all = all && Discs::hot(X[2 * v], X[2 * v + 1]);
        area += all ? mesh.flat.cell_area[c] : 0;
      }
    area             = dealii::Utilities::MPI::sum(area, comm);
    const auto  stat = field.hot_spot_statistics();
    const auto &r    = stat.regions[0];
    std::cout << (periodic ? "periodic" : "not periodic")
              << ": max temperature " << rounded(stat.max_temperature, 5)
              << " K, area above 399 K " << rounded(r.area * 1e6, 5)
              << " mm^2, regions " << r.n_regions << ", largest "
              << rounded(r.largest_region * 1e6, 5) << " mm^2\n";
    check(pbx_tests::relative_error(r.area, area) < 1e-12,
          "area above the threshold");
    check(r.n_regions == (periodic ? 2u : 3u),
          periodic ? "the disc cut by x = 0 is one region" :
                     "the disc cut by x = 0 is two regions");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
    std::cout.setstate(std::ios::failbit); // rank 0 prints
  frictional_heat_at_junctions();
  periodic_conduction();
  hot_regions(true);
  hot_regions(false);
  return pbx_tests::exit_code();
}
