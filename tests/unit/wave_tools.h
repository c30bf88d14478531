#ifndef pbx_tests_wave_tools_h
#define pbx_tests_wave_tools_h

// A plane compressive wave in a column of one phase with periodic sides
// (uniaxial strain), its speed measured from the momentum it has taken in,
// and the exact speed with the intact cohesive surfaces in series: for the
// unit test wave_speed and contrib/verify.

#include <pbx/solver/simulation.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "../simulation_helper.h"

namespace pbx_tests
{
  /**
   * Effective uniaxial-strain modulus of the crossed-triangle mesh with its
   * intact cohesive surfaces in series. Under a uniform stress every face
   * opens by sigma n / K (K the normal and tangential initial stiffness,
   * equal when the two critical separations are), and per square of side h
   * the faces have sum L n (x) n = h (1 + sqrt 2) I (one horizontal and one
   * vertical edge, two diagonals of length h sqrt 2): the faces add the
   * isotropic compliance c = (1 + sqrt 2)/(K h) to the bulk's. With
   * eps_xx = 0 (periodic sides), M_eff = 1/(S_yy - S_xy^2/S_xx) of the
   * in-plane compliance S of the plane-strain bulk (Lame lambda, mu) plus c.
   */
  inline double
  effective_modulus(const double lambda,
                    const double mu,
                    const double K,
                    const double h)
  {
    // plane strain: sigma_xx = (lambda + 2 mu) e_xx + lambda e_yy
    const double a = lambda + 2 * mu, b = lambda, det = a * a - b * b;
    const double c   = (1 + std::sqrt(2.)) / (K * h);
    const double Sxx = a / det + c, Sxy = -b / det;
    return 1. / (Sxx - Sxy * Sxy / Sxx);
  }

  /** What a plane-wave run measured (m/s; cost in cell-steps). */
  struct PlaneWave
  {
    double speed = 0, exact = 0, bulk = 0, cost = 0;
  };

  /**
   * A compressive ramp of V0 = 1 m/s over 10 ns into a 0.6 mm column
   * (element size @p h, the phase of @p phase_text, eta0 = 1e-5, contact and
   * heat off), run to 100 ns. Every node of the uniform crossed mesh carries
   * the same lumped mass, so the mean of u_y over the nodes is the area
   * average; for a wave short of the bottom
   *   int_0^L u dy = c int_0^t u_top(s) ds = c V0 [(t - t_r/2)^2/2 + t_r^2/24]
   * (t > t_r): the speed from the momentum the wave has taken in, which the
   * dispersive ripple behind the front does not change (the delay of the
   * nodes at mid-height does carry it). The exact speed is sqrt(M_eff/rho)
   * of the bulk (Lame @p lambda, @p mu, density @p rho) with the faces of
   * type @p face_type in series.
   */
  inline PlaneWave
  plane_wave(const double       h,
             const std::string &phase_text,
             const double       lambda,
             const double       mu,
             const double       rho,
             const unsigned int face_type)
  {
    const double       L = 0.6e-3, V0 = 1.0, ramp = 10e-9, t_end = 100e-9;
    std::ostringstream size;
    size << std::setprecision(17) << h;
    SimulationFromText s(
      "subsection Geometry\n set Side length = 0.6e-3\n set Element size = " +
      size.str() + "\nend\n" + phase_text +
      "subsection Cohesive law\n set Eta0 = 1e-5\nend\n"
      "subsection Contact\n set Enabled = false\nend\n"
      "subsection Heat\n set Mode = off\nend\n"
      "subsection Loading\n set Impact velocity = 1\n set Ramp time = 1e-8\n"
      "end\nsubsection Time\n set End time = 1e-7\nend\n"
      "subsection Output\n set Test mode = true\nend\n");
    s->advance_to(t_end);
    const auto &mesh = s->flat_mesh();
    const auto &u    = s->get_displacement();
    double      sum  = 0;
    for (unsigned int c = 0; c < mesh.n_cells; ++c)
      for (unsigned int v = 0; v < 3; ++v)
        sum += u.local_element(mesh.cell_dofs[6 * c + 2 * v + 1]);
    const double mean_u = std::abs(sum) / (3. * mesh.n_cells);
    const double t      = s->time();
    const auto  &law    = s->cohesive_laws().law(face_type).parameters();
    AssertThrow(std::abs(law.initial_tangential_stiffness() /
                           law.initial_stiffness() -
                         1) < 1e-12,
                dealii::ExcMessage("the closed form needs equal normal and "
                                   "tangential face stiffness"));
    PlaneWave w;
    w.speed = L * mean_u /
              (V0 * (0.5 * (t - ramp / 2) * (t - ramp / 2) + ramp * ramp / 24));
    w.exact = std::sqrt(
      effective_modulus(lambda, mu, law.initial_stiffness(), h) / rho);
    w.bulk = std::sqrt((lambda + 2 * mu) / rho);
    w.cost = double(mesh.n_cells) * s->step_number();
    return w;
  }

  /** The HMX grain phase filling the column: Lame constants of the default
   * Saint Venant-Kirchhoff law (E = 25.325 GPa, nu = 0.25, 1580 kg/m^3). */
  inline PlaneWave
  plane_wave_in_hmx(const double h)
  {
    const double E = 25.325e9, nu = 0.25, rho = 1580;
    return plane_wave(h,
                      "subsection Microstructure\n set Type = uniform\nend\n",
                      E * nu / ((1 + nu) * (1 - 2 * nu)),
                      E / (2 * (1 + nu)),
                      rho,
                      pbx::Cohesive::grain);
  }
} // namespace pbx_tests

#endif
