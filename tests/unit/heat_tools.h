#ifndef pbx_tests_heat_tools_h
#define pbx_tests_heat_tools_h

// A mechanical mesh and its flat arrays without the mechanics, for the tests
// of the temperature field: the set-up sequence of Simulation::setup with
// the phase of every triangle from a function of its centroid.

#include <pbx/heat/temperature_field.h>
#include <pbx/mesh/crossed_mesh.h>
#include <pbx/mesh/flat_mesh.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>

#include <cmath>
#include <functional>
#include <memory>

namespace pbx_tests
{
  struct HeatMesh
  {
    dealii::parallel::fullydistributed::Triangulation<2> tria;
    dealii::FESystem<2>                                  fe;
    dealii::DoFHandler<2>                                dof_handler;
    pbx::Mesh::FlatMesh                                  flat;
    double                                               side_length;

    /**
     * n x n crossed squares on [0, L]^2; @p is_grain(x, y) of the centroid
     * gives the phase (material id 1 grain, 0 binder).
     */
    HeatMesh(const double                                           L,
             const unsigned int                                     n,
             const bool                                             periodic,
             const std::function<bool(const double, const double)> &is_grain,
             const MPI_Comm comm = MPI_COMM_WORLD)
      : tria(comm)
      , fe(dealii::FE_SimplexDGP<2>(1), 2)
      , side_length(L)
    {
      dealii::Triangulation<2> serial;
      pbx::Mesh::make_crossed_square(serial, L, n);
      for (const auto &cell : serial.active_cell_iterators())
        {
          const dealii::Point<2> c = cell->center();
          cell->set_material_id(is_grain(c[0], c[1]) ? 1 : 0);
        }
      if (periodic)
        pbx::Mesh::make_periodic_in_x(serial);
      pbx::Mesh::distribute(serial, tria, periodic);
      dof_handler.reinit(tria);
      dof_handler.distribute_dofs(fe);
      flat.build(dof_handler, L, false);
    }

    ~HeatMesh()
    {
      dof_handler.clear();
    }
  };

  /**
   * The relative error of the field's temperature rise against
   * @p exact_rise(point) at the vertices, in the norm weighted by the heat
   * capacity (sum C d^2 / sum C e^2)^(1/2), over all processes.
   */
  inline double
  capacity_weighted_error(
    const pbx::Heat::TemperatureField                     &field,
    const std::function<double(const dealii::Point<2> &)> &exact_rise,
    const MPI_Comm comm = MPI_COMM_WORLD)
  {
    double      sums[2] = {0, 0};
    const auto &C       = field.heat_capacity();
    for (unsigned int i = 0; i < C.locally_owned_size(); ++i)
      if (C.local_element(i) > 0)
        {
          const double e = exact_rise(field.support_point(i));
          const double d = field.temperature_rise().local_element(i) - e;
          sums[0] += C.local_element(i) * d * d;
          sums[1] += C.local_element(i) * e * e;
        }
    dealii::Utilities::MPI::sum(sums, comm, sums);
    return std::sqrt(sums[0] / sums[1]);
  }

  /** Binder (Estane) and grain (HMX) of the paper's Table 1. */
  inline std::array<double, 2>
  densities()
  {
    return {{900., 1580.}};
  }

  inline std::array<double, 2>
  specific_heats()
  {
    return {{1500., 1254.}};
  }
} // namespace pbx_tests

#endif
