#ifndef pbx_tests_heat_tools_h
#define pbx_tests_heat_tools_h

// A mechanical mesh and its flat arrays without the mechanics, for the tests
// of the temperature field: the set-up sequence of Simulation::setup with
// the phase of every triangle from a function of its centroid.

#include <pbx/heat/temperature_field.h>
#include <pbx/mesh/crossed_mesh.h>
#include <pbx/mesh/flat_mesh.h>

#include <deal.II/base/function.h>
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
      pbx::Mesh::distribute(
        [&](dealii::Triangulation<2> &serial) {
          pbx::Mesh::make_crossed_square(serial, L, n);
          for (const auto &cell : serial.active_cell_iterators())
            {
              const dealii::Point<2> c = cell->center();
              cell->set_material_id(is_grain(c[0], c[1]) ? 1 : 0);
            }
          if (periodic)
            pbx::Mesh::make_periodic_in_x(serial);
        },
        tria,
        periodic,
        0);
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
  /** What conduct_gaussian_pulse() measured. */
  struct GaussianPulse
  {
    double       alpha = 0, end_time = 0; //!< m^2/s, s
    double       error       = 0;         //!< capacity-weighted, relative
    double       heat_before = 0, heat_after = 0; //!< J/m
    unsigned int vertices = 0, sub_steps = 0;
  };

  /**
   * Conduction alone: a Gaussian pulse of 100 K, s0 = 200 um, in the middle
   * of a 3 mm binder square of n x n crossed squares at 300 K, conducted
   * until its variance has doubled, t = s0^2/(2 alpha), alpha = k/(rho c);
   * the error against the heat kernel
   *   T(r, t) = T_i + A s0^2/s^2 exp(-r^2/(2 s^2)), s^2 = s0^2 + 2 alpha t
   * (capacity_weighted_error()). For the unit test heat_gaussian and
   * contrib/verify.
   */
  inline GaussianPulse
  conduct_gaussian_pulse(const unsigned int n,
                         const MPI_Comm     comm = MPI_COMM_WORLD)
  {
    const double L = 3e-3, s0 = 200e-6, amplitude = 100, T_i = 300;
    const auto   pulse = [=](const double variance) {
      return [=](const dealii::Point<2> &p) {
        const double r2 =
          (p - dealii::Point<2>(0.5 * L, 0.5 * L)).norm_square();
        return T_i +
               amplitude * s0 * s0 / variance * std::exp(-r2 / (2 * variance));
      };
    };
    pbx::Heat::Parameters prm;
    prm.mode                  = pbx::Heat::Mode::conduction;
    prm.thermal_step_interval = 0;
    GaussianPulse result;
    result.alpha = prm.conductivity[0] / (densities()[0] * specific_heats()[0]);
    result.end_time = s0 * s0 / (2 * result.alpha);

    HeatMesh mesh(
      L,
      n,
      false,
      [](double, double) { return false; },
      comm);
    pbx::Heat::TemperatureField field(prm);
    field.setup(mesh.tria, mesh.flat, densities(), specific_heats(), T_i);
    field.interpolate(
      dealii::ScalarFunctionFromFunctionObject<2>(pulse(s0 * s0)));
    result.heat_before = field.total_heat();
    field.advance(result.end_time);
    result.heat_after = field.total_heat();
    const auto exact  = pulse(2 * s0 * s0);
    result.error      = capacity_weighted_error(
      field,
      [&](const dealii::Point<2> &p) { return exact(p) - T_i; },
      comm);
    result.vertices  = field.n_vertices();
    result.sub_steps = field.n_conduction_steps();
    return result;
  }
} // namespace pbx_tests

#endif
