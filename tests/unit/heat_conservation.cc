// Conservation: the heat in the field, sum_i C_i (T_i - T_initial), equals
// the heat put in by cell and face sources to 1e-10 relative, adiabatic and
// with conduction (sub-cycled). A source proportional to each cell's
// capacity, q_c = s rho_c c_c A_c, raises every vertex by exactly s. The
// output helpers (histogram, hot-spot statistics) print the same on 1 and 2
// processes.

#include <pbx/heat/temperature_field.h>

#include <sstream>

#include "../tests.h"
#include "heat_tools.h"

using pbx_tests::check;
using pbx_tests::rounded;

namespace
{
  const double L = 1e-3;

  bool
  in_grain(const double x, const double y)
  {
    return (x - 0.5e-3) * (x - 0.5e-3) + (y - 0.5e-3) * (y - 0.5e-3) <
           0.3e-3 * 0.3e-3;
  }

  /** A partition-independent source pattern (J/m) at point (x, y). */
  double
  source(const double x, const double y, const unsigned int step)
  {
    return 5e-3 * (1 + std::sin(7e3 * x + step) * std::cos(5e3 * y)) *
           std::exp(
             -((x - 0.3e-3) * (x - 0.3e-3) + (y - 0.6e-3) * (y - 0.6e-3)) /
             (0.2e-3 * 0.2e-3));
  }

  void
  run(const pbx::Heat::Mode mode, const bool root)
  {
    pbx_tests::HeatMesh   mesh(L, 16, true, in_grain);
    const auto           &flat = mesh.flat;
    pbx::Heat::Parameters prm;
    prm.mode                  = mode;
    prm.thermal_step_interval = 2e-3; // s: every second call below
    prm.maximum_lag           = 0;    // the interval alone
    prm.histogram_bin_width   = 20;
    prm.hot_spot_thresholds   = {320, 360};
    pbx::Heat::TemperatureField field(prm);
    const auto rho = pbx_tests::densities(), c = pbx_tests::specific_heats();
    field.setup(mesh.tria, flat, rho, c, 300);
    const std::string name =
      mode == pbx::Heat::Mode::adiabatic ? "adiabatic" : "conduction";
    if (root)
      std::cout << name << ": " << field.n_vertices()
                << " vertices, conduction limit "
                << rounded(field.stable_time_step() * 1e3, 4) << " ms\n";

    // Uniform rise: q_c = s rho c A.
    const double s = 2.5;
    for (unsigned int k = 0; k < flat.n_cells; ++k)
      {
        const unsigned int p = k >= flat.phase_begin[1];
        field.add_cell_heat(k, s * rho[p] * c[p] * flat.cell_area[k]);
      }
    check(!field.advance(1e-3) && field.temperature_rise().linfty_norm() == 0,
          "  no thermal step before the interval has passed");
    field.thermal_step();
    double deviation = 0;
    for (unsigned int i = 0; i < field.heat_capacity().locally_owned_size();
         ++i)
      deviation =
        std::max(deviation,
                 std::abs(field.temperature_rise().local_element(i) - s));
    deviation = dealii::Utilities::MPI::max(deviation, MPI_COMM_WORLD);
    check(deviation < 1e-12 * s,
          "  heat proportional to capacity: uniform rise s at every vertex");

    // Cell and face sources over 10 calls of advance: a thermal step at
    // every second one.
    unsigned int n_thermal_steps = 0;
    for (unsigned int step = 0; step < 10; ++step)
      {
        for (unsigned int k = 0; k < flat.n_cells; ++k)
          {
            const double *X = &flat.cell_vertices[6 * k];
            field.add_cell_heat(k,
                                source((X[0] + X[2] + X[4]) / 3,
                                       (X[1] + X[3] + X[5]) / 3,
                                       step));
          }
        for (unsigned int k = 0; k < flat.n_faces; ++k)
          {
            const double *X = &flat.face_vertices[4 * k];
            const double  q =
              source(0.5 * (X[0] + X[2]), 0.5 * (X[1] + X[3]), step + 3);
            field.add_face_heat(k, 0.3 * q, 0.7 * q);
          }
        n_thermal_steps += field.advance(1e-3);
      }
    check(n_thermal_steps == 5, "  five thermal steps in ten calls");
    const double added = field.added_heat(), stored = field.total_heat();
    if (root)
      std::cout << "  heat added " << rounded(added, 8) << " J/m, stored "
                << rounded(stored, 8) << " J/m, conduction sub-steps "
                << field.n_conduction_steps() << "\n";
    check(pbx_tests::relative_error(stored, added) < 1e-10,
          "  sum C dT = heat added (1e-10)");

    std::ostringstream summary, histogram;
    histogram << std::setprecision(17);
    field.write_summary(summary);
    field.write_histogram(histogram, 1e-2);
    if (root)
      {
        // rounded for printing
        std::istringstream in(summary.str());
        std::string        line;
        while (std::getline(in, line))
          {
            const auto   colon = line.find(':');
            const double value = std::stod(line.substr(colon + 1));
            std::cout << "  " << line.substr(0, colon) << ": "
                      << rounded(value, 5) << "\n";
          }
        std::istringstream hin(histogram.str());
        double             sum[2] = {0, 0};
        unsigned int       rows   = 0;
        while (std::getline(hin, line))
          {
            std::istringstream row(line);
            std::string        cell[5];
            for (auto &x : cell)
              std::getline(row, x, ',');
            sum[cell[1] == "grain"] += std::stod(cell[4]);
            std::cout << "  histogram " << cell[1] << " [" << cell[2] << ", "
                      << cell[3] << ") " << rounded(std::stod(cell[4]), 4)
                      << "\n";
            ++rows;
          }
        check(rows > 2 && std::abs(sum[0] - 1) < 1e-12 &&
                std::abs(sum[1] - 1) < 1e-12,
              "  histogram fractions of each phase sum to 1");
      }

    // Heat added after the last thermal step counts in total_heat() until
    // the next thermal step applies it.
    const double before = field.temperature_rise().l1_norm();
    field.add_cell_heat(0, 1e-3);
    check(pbx_tests::relative_error(field.total_heat(), field.added_heat()) <
              1e-10 &&
            field.temperature_rise().l1_norm() == before,
          "  pending heat counted, not yet applied");
    field.thermal_step();
    check(pbx_tests::relative_error(field.total_heat(), field.added_heat()) <
              1e-10 &&
            field.temperature_rise().l1_norm() > before,
          "  pending heat applied by the thermal step");
  }

  // The lag bound: with 1 K, a waiting rise of 0.5 K does not take the
  // thermal step before the interval, a further 0.6 K does.
  void
  run_lag(const bool root)
  {
    pbx_tests::HeatMesh   mesh(L, 16, true, in_grain);
    const auto           &flat = mesh.flat;
    pbx::Heat::Parameters prm;
    prm.mode                  = pbx::Heat::Mode::adiabatic;
    prm.thermal_step_interval = 1;
    prm.maximum_lag           = 1;
    pbx::Heat::TemperatureField field(prm);
    const auto rho = pbx_tests::densities(), c = pbx_tests::specific_heats();
    field.setup(mesh.tria, flat, rho, c, 300);
    if (root)
      std::cout << "maximum lag 1 K:\n";
    const auto heat_all = [&](const double rise) {
      for (unsigned int k = 0; k < flat.n_cells; ++k)
        {
          const unsigned int p = k >= flat.phase_begin[1];
          field.add_cell_heat(k, rise * rho[p] * c[p] * flat.cell_area[k]);
        }
    };
    heat_all(0.5);
    check(!field.advance(1e-3), "  0.5 K waiting: no thermal step");
    heat_all(0.6);
    check(field.advance(1e-3), "  1.1 K waiting: thermal step");
    check(std::abs(field.temperature_rise().linfty_norm() - 1.1) < 1e-12,
          "  the whole waiting heat applied");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (!root)
    std::cout.setstate(std::ios::failbit); // rank 0 prints
  run(pbx::Heat::Mode::adiabatic, root);
  run(pbx::Heat::Mode::conduction, root);
  run_lag(root);
  return pbx_tests::exit_code();
}
