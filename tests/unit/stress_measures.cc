// The stress measures of stress_strain.csv on a homogeneous HMX block
// (Saint Venant-Kirchhoff, confined: uniaxial strain), heat and contact off.
//
// While a plane wave from the impactor is still crossing the block, the
// reactions follow the wave: the top carries Z V0 and the bottom nothing
// yet. The specimen's stress, the area average of -P_yy, is
// -(M <e_yy> + lambda <e_xx>) with <e> the area averages of the bulk
// strains F - I (M = lambda + 2 mu): exact for a linear law, here to the
// Saint Venant-Kirchhoff nonlinearity, of the order of the strain. The
// lateral stress is -(lambda <e_yy> + M <e_xx>). The intact cohesive faces
// take a share of the nominal strain -u_top/L (their penalty closes under
// compression: about M/(K0 h) per row of faces, one horizontal and two
// diagonal rows per element), so the block is softer than M by that share,
// and the top reaction is the impedance of that softer block,
// sqrt(rho M_eff) V0. Loaded slowly, the top and bottom reactions and the
// average agree. The cells' area change of the history rows,
// sum_c A_c (det F - 1) / L^2, is the summed area of the deformed triangles
// (from the node positions) less L^2; in the intact confined block the
// area the cells share, cell_area_change + strain, is the faces'
// compression: positive, and below the bound of their share of the strain.

#include <pbx/material/bulk_law.h>

#include "../simulation_helper.h"
#include "../tests.h"

namespace
{
  std::string
  block(const std::string &velocity, const std::string &ramp)
  {
    return "subsection Geometry\n set Side length = 0.6e-3\n"
           " set Element size = 30e-6\nend\n"
           "subsection Microstructure\n set Type = uniform\nend\n"
           "subsection Heat\n set Mode = off\nend\n"
           "subsection Output\n set Test mode = true\nend\n"
           "subsection Loading\n set Impact velocity = " +
           velocity + "\n set Ramp time = " + ramp + "\nend\n";
  }

  /** Area averages of F_xx - 1 and F_yy - 1 over the block
   * (collective). */
  std::array<double, 2>
  bulk_strain(const pbx::Solver::Simulation &s)
  {
    const auto &mesh = s.flat_mesh();
    double      xx = 0, yy = 0, area = 0;
    for (unsigned int c = 0; c < mesh.n_cells; ++c)
      {
        const double *F = s.get_bulk_forces().deformation_gradient(c);
        xx += mesh.cell_area[c] * (F[0] - 1);
        yy += mesh.cell_area[c] * (F[3] - 1);
        area += mesh.cell_area[c];
      }
    area = dealii::Utilities::MPI::sum(area, MPI_COMM_WORLD);
    return {{dealii::Utilities::MPI::sum(xx, MPI_COMM_WORLD) / area,
             dealii::Utilities::MPI::sum(yy, MPI_COMM_WORLD) / area}};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using pbx_tests::check;
  using pbx_tests::rounded;

  // HMX: E = 25.325 GPa, nu = 0.25, rho = 1580 kg/m^3.
  const double E = 25.325e9, nu = 0.25, rho = 1580;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
  const double M      = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  const double c_d    = std::sqrt(M / rho);

  // A wave in transit: V0 = 5 m/s reached after 20 ns, looked at when the
  // front has crossed 3/4 of the block.
  {
    pbx_tests::SimulationFromText s(block("5", "2e-8"));
    const double                  t = 0.75 * 0.6e-3 / c_d;
    s->advance_to(t);
    const auto   p  = s->nominal_state();
    const auto   e  = bulk_strain(*s.simulation);
    const double K0 = s->cohesive_laws()
                        .law(pbx::Cohesive::grain)
                        .parameters()
                        .initial_stiffness();
    const double h             = 30e-6;
    const double stress        = -(M * e[1] + lambda * e[0]);
    const double lateral       = -(lambda * e[1] + M * e[0]);
    const double face_share    = 1 + e[1] / p.strain;
    const double M_effective   = p.stress / p.strain;
    const double top_impedance = std::sqrt(rho * M_effective) * 5;
    std::cout << "t = " << rounded(t * 1e9, 4) << " ns: nominal strain "
              << rounded(p.strain * 1e3, 4) << "e-3, bulk strains xx "
              << rounded(e[0] * 1e3, 3) << "e-3, yy " << rounded(e[1] * 1e3, 4)
              << "e-3; faces' share " << rounded(face_share, 3)
              << " (M/(K0 h) = " << rounded(M / (K0 * h), 3) << ")"
              << std::endl;
    std::cout << "stress " << rounded(p.stress * 1e-6, 4)
              << " MPa, from the bulk strains " << rounded(stress * 1e-6, 4)
              << " MPa; lateral " << rounded(p.lateral_stress * 1e-6, 4)
              << " MPa, from the bulk strains " << rounded(lateral * 1e-6, 4)
              << " MPa" << std::endl;
    std::cout << "top reaction " << rounded(p.top_reaction * 1e-6, 4)
              << " MPa (sqrt(rho M_eff) V0 = "
              << rounded(top_impedance * 1e-6, 4)
              << " MPa, Z V0 = " << rounded(rho * c_d * 5 * 1e-6, 4) << " MPa)"
              << std::endl;
    check(pbx_tests::relative_error(p.stress, stress) < 2e-3,
          "average stress = -(M <e_yy> + lambda <e_xx>), to 2e-3",
          std::to_string(pbx_tests::relative_error(p.stress, stress)));
    check(pbx_tests::relative_error(p.lateral_stress, lateral) < 5e-3,
          "lateral stress = -(lambda <e_yy> + M <e_xx>), to 5e-3",
          std::to_string(pbx_tests::relative_error(p.lateral_stress, lateral)));
    check(face_share > 0 && face_share < 3 * M / (K0 * h),
          "the faces take a share of the strain below 3 M/(K0 h)");
    check(pbx_tests::relative_error(p.top_reaction, top_impedance) < 0.03,
          "top reaction = sqrt(rho M_eff) V0 (the wave), to 3 %");
    check(p.top_reaction > 1.3 * p.stress,
          "the top reaction is well above the specimen's stress");
    check(std::abs(p.bottom_reaction) < 0.05 * p.top_reaction,
          "the bottom has not felt the wave yet");
  }

  // Slow loading: 1 m/s reached over 2 us, 15 transits of the wave.
  {
    pbx_tests::SimulationFromText s(block("1", "2e-6"));
    s->advance_to(2e-6);
    const auto p = s->nominal_state();
    std::cout << "slow loading, t = 2 us: stress "
              << rounded(p.stress * 1e-6, 3) << " MPa, top "
              << rounded(p.top_reaction * 1e-6, 3) << " MPa, bottom "
              << rounded(p.bottom_reaction * 1e-6, 3) << " MPa" << std::endl;
    check(pbx_tests::relative_error(p.top_reaction, p.stress) < 0.02,
          "top reaction = average stress, to 2 %");
    check(pbx_tests::relative_error(p.bottom_reaction, p.stress) < 0.02,
          "bottom reaction = average stress, to 2 %");

    // the deformed triangles' areas from the node positions X + u
    const auto   &mesh        = s->flat_mesh();
    const double *u           = s->get_displacement().begin();
    double        area_change = 0;
    for (unsigned int c = 0; c < mesh.n_cells; ++c)
      {
        const double       *X = &mesh.cell_vertices[6 * c];
        const unsigned int *d = &mesh.cell_dofs[6 * c];
        double              x[6];
        for (unsigned int i = 0; i < 6; ++i)
          x[i] = X[i] + u[d[i]];
        const double current =
          0.5 * ((x[2] - x[0]) * (x[5] - x[1]) - (x[4] - x[0]) * (x[3] - x[1]));
        area_change += current - mesh.cell_area[c];
      }
    area_change = dealii::Utilities::MPI::sum(area_change, MPI_COMM_WORLD) /
                  (0.6e-3 * 0.6e-3);
    const double K0 = s->cohesive_laws()
                        .law(pbx::Cohesive::grain)
                        .parameters()
                        .initial_stiffness();
    std::cout << "cells' area change " << rounded(p.area_change * 1e3, 5)
              << "e-3 of L^2, from the node positions "
              << rounded(area_change * 1e3, 5) << "e-3; shared "
              << rounded(p.overlap() / p.strain, 3) << " of the strain"
              << std::endl;
    check(std::abs(p.area_change - area_change) < 1e-9 * std::abs(area_change),
          "cell_area_change = the deformed triangles' area less L^2, to 1e-9");
    check(p.overlap() > 0 && p.overlap() < 3 * M / (K0 * 30e-6) * p.strain,
          "the intact cells share area below 3 M/(K0 h) of the strain");
  }
  return pbx_tests::exit_code();
}
