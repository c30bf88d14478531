// The verification cases of contrib/verify, one resolution per call:
//
//   verify_cases --list                  the cases, one per line:
//                                        name, number of levels, what varies
//   verify_cases CASE LEVEL [PRM_FILE]   run level LEVEL (0 = coarsest)
//
// A run prints one line "result: key=value ..." with at least
//   resolution  the h (m) or dt (s) or safety factor of the level,
//   error       the relative error against the exact answer (cases with
//               one), or nan when the error is taken against the finest
//               level by contrib/verify,
//   quantity    the measured value (for the comparison with the finest
//               level),
//   cost        the work of the level (cell-steps, point-steps, ...),
//   wall        the wall time of the computation (s),
// and a line "curve: t value" per history row for the cases whose error is
// a curve's distance to the finest level's curve. The exact answers are
// documented in doc/verification.md.

#include <pbx/contact/contact_surfaces.h>
#include <pbx/heat/temperature_field.h>
#include <pbx/material/viscoelastic.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "../tests/simulation_helper.h"
#include "../tests/tests.h"
#include "../tests/unit/contact_tools.h"
#include "../tests/unit/heat_tools.h"
#include "../tests/unit/viscoelastic_tools.h"
#include "../tests/unit/wave_tools.h"

namespace
{
  using Clock = std::chrono::steady_clock;

  double
  seconds_since(const Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  /** What a level reports. */
  struct Result
  {
    double                                      resolution = 0;
    double                                      error      = std::nan("");
    double                                      quantity   = std::nan("");
    double                                      cost       = 0;
    std::vector<std::pair<std::string, double>> extra;
    std::vector<std::pair<double, double>>      curve;
  };

  std::string
  text_of_file(const std::string &name)
  {
    std::ifstream in(name);
    AssertThrow(in, dealii::ExcMessage("cannot read " + name));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /** The value of @p entry in @p section of @p prm. */
  double
  entry_of(dealii::ParameterHandler &prm,
           const std::string        &section,
           const std::string        &entry)
  {
    prm.enter_subsection(section);
    const double value = prm.get_double(entry);
    prm.leave_subsection();
    return value;
  }

  std::string
  number(const double x)
  {
    std::ostringstream s;
    s << std::setprecision(17) << x;
    return s.str();
  }

  // -----------------------------------------------------------------------
  // Plane waves
  // -----------------------------------------------------------------------

  /** A plane wave of tests/unit/wave_tools.h as a level's result. */
  Result
  plane_wave_result(const double h, const pbx_tests::PlaneWave &w)
  {
    Result r;
    r.resolution = h;
    r.quantity   = w.speed;
    r.error      = std::abs(w.speed - w.exact) / w.exact;
    r.cost       = w.cost;
    r.extra      = {{"exact", w.exact},
                    {"bulk_speed", w.bulk},
                    {"error_vs_bulk", std::abs(w.speed - w.bulk) / w.bulk}};
    return r;
  }

  Result
  wave_hmx(const double h, const std::string &)
  {
    return plane_wave_result(h, pbx_tests::plane_wave_in_hmx(h));
  }

  /**
   * The binder's viscoelastic law with one Prony term G1 = 1 GPa: with
   * tau_1 = 1000 s nothing relaxes in the 100 ns of the run and the front
   * travels with the instantaneous modulus K + 4/3 (G_inf + G1); with
   * tau_1 = 1e-15 s the branch relaxes within every step and the wave
   * travels with the relaxed modulus K + 4/3 G_inf (G_inf = 0.2 GPa).
   */
  Result
  wave_binder(const double h, const bool relaxed)
  {
    const double K = 3.65e9, G_inf = relaxed ? 0.2e9 : 0., G1 = 1e9;
    const double G = relaxed ? G_inf : G_inf + G1, rho = 900;
    return plane_wave_result(
      h,
      pbx_tests::plane_wave(
        h,
        "subsection Microstructure\n set Type = uniform\n"
        " subsection uniform\n  set Phase = binder\n end\nend\n"
        "subsection Binder\n subsection viscoelastic\n"
        "  set Prony moduli = 1e9\n  set Relaxation times = " +
          std::string(relaxed ? "1e-15" : "1e3") +
          "\n  set Long-term shear modulus = " + number(G_inf) +
          "\n end\nend\n",
        K - 2. / 3. * G,
        G,
        rho,
        pbx::Cohesive::matrix));
  }

  // -----------------------------------------------------------------------
  // The binder law at a material point
  // -----------------------------------------------------------------------

  using pbx::Material::Viscoelastic;
  using viscoelastic_tests::MaterialPoint;

  /** tau_xx of pure shear with the log strain e(t) = ln lambda(t):
   * 2 [G_inf e + sum G_i h_i(T_i)], T_i = tau_i A_T, with each branch's
   * convolution integral h_i = int exp(-(t - s)/T_i) e'(s) ds from @p h_i. */
  double
  branch_sum(const Viscoelastic                  &law,
             const double                         T,
             const double                         e,
             const std::function<double(double)> &h_i)
  {
    const auto  &p = law.get_parameters();
    const double A = law.shift_factor(T);
    double       s = p.long_term_modulus * e;
    for (unsigned int i = 0; i < p.moduli.size(); ++i)
      s += p.moduli[i] * h_i(p.relaxation_times[i] * A);
    return 2 * s;
  }

  /**
   * Step strain e0 = 1e-3 in pure shear, held: tau_xx = 2 e0 G(t) at
   * 1 ns ... 10 us, with geometric steps of 10^(1/N) (N = steps per decade).
   * The update is exact for a held strain: the error is round-off at every
   * N.
   */
  Result
  prony_relaxation(const double steps_per_decade, const std::string &)
  {
    const auto    law_ptr = viscoelastic_tests::make_law();
    const auto   &law     = dynamic_cast<const Viscoelastic &>(*law_ptr);
    const double  T = 296., e0 = 1e-3, ramp = 1e-16;
    MaterialPoint point(law, T);
    const double  lambda = (2. + e0) / (2. - e0);
    const double  F1[4]  = {lambda, 0, 0, 1. / lambda};
    point.step(ramp, F1);
    const unsigned int N      = static_cast<unsigned int>(steps_per_decade);
    const double       factor = std::pow(10., 1. / N);
    double             t = 0.5 * ramp, worst = 0, t_check = 1e-9;
    unsigned int       steps = 0;
    while (t_check < 1.0001e-5)
      {
        while (t < t_check * (1 - 1e-12))
          {
            const double t_next = std::min(t * factor, t_check);
            point.step(t_next - t, F1);
            t = t_next;
            ++steps;
          }
        double tau[4];
        point.kirchhoff(tau);
        worst =
          std::max(worst,
                   pbx_tests::relative_error(tau[0],
                                             2 * e0 *
                                               law.relaxation_modulus(t, T)));
        t_check *= 10;
      }
    Result r;
    r.resolution = factor - 1;
    r.error      = worst;
    r.cost       = steps;
    return r;
  }

  /**
   * Drive a binder point of the 22-term law at 296 K in pure shear with the
   * log strain @p e(t) over @p n uniform steps @p dt; the error is the
   * largest |tau_xx - exact| over the steps relative to the largest exact
   * value, with the branches' convolutions from @p h_i(t, T_i).
   */
  Result
  pure_shear(const double                                 dt,
             const unsigned int                           n,
             const std::function<double(double)>         &e,
             const std::function<double(double, double)> &h_i)
  {
    const auto    law_ptr = viscoelastic_tests::make_law();
    const auto   &law     = dynamic_cast<const Viscoelastic &>(*law_ptr);
    const double  T       = 296.;
    MaterialPoint point(law, T);
    double        worst = 0, scale = 0;
    for (unsigned int k = 1; k <= n; ++k)
      {
        const double t    = k * dt;
        const double F[4] = {std::exp(e(t)), 0, 0, std::exp(-e(t))};
        point.step(dt, F);
        double tau[4];
        point.kirchhoff(tau);
        const double exact =
          branch_sum(law, T, e(t), [&](const double Ti) { return h_i(t, Ti); });
        worst = std::max(worst, std::abs(tau[0] - exact));
        scale = std::max(scale, std::abs(exact));
      }
    Result r;
    r.resolution = dt;
    r.error      = worst / scale;
    r.cost       = n;
    return r;
  }

  /**
   * Pure shear at the constant log-strain rate 1e3 1/s to 10 us:
   * h_i = rate T_i (1 - exp(-t/T_i)). Exact for a constant rate:
   * round-off at every dt.
   */
  Result
  prony_constant_rate(const double dt, const std::string &)
  {
    const double rate = 1e3;
    return pure_shear(
      dt,
      static_cast<unsigned int>(std::round(1e-5 / dt)),
      [=](const double t) { return rate * t; },
      [=](const double t, const double Ti) {
        return rate * Ti * -std::expm1(-t / Ti);
      });
  }

  /**
   * Pure shear with the log strain e(t) = e0 sin(w t), e0 = 1e-3, period
   * 100 ns, two periods: h_i = e0 w [a cos wt + w sin wt - a exp(-a t)]/
   * (a^2 + w^2), a = 1/T_i. The update takes the rate constant over a
   * step: second order in dt.
   */
  Result
  prony_sinusoid(const double dt, const std::string &)
  {
    const double e0 = 1e-3, period = 100e-9, w = 2 * M_PI / period;
    return pure_shear(
      dt,
      static_cast<unsigned int>(std::round(2 * period / dt)),
      [=](const double t) { return e0 * std::sin(w * t); },
      [=](const double t, const double Ti) {
        const double a = 1. / Ti;
        return e0 * w *
               (a * std::cos(w * t) + w * std::sin(w * t) -
                a * std::exp(-a * t)) /
               (a * a + w * w);
      });
  }

  // -----------------------------------------------------------------------
  // Fracture through the mesh
  // -----------------------------------------------------------------------

  /**
   * Write a square 8-bit PGM of @p n pixels, white where @p is_grain(x, y)
   * of the pixel centre (unit square, y up, the top row at y = 1).
   */
  void
  write_phase_image(const std::string                         &file,
                    const unsigned int                         n,
                    const std::function<bool(double, double)> &is_grain)
  {
    std::ofstream out(file, std::ios::binary);
    out << "P5\n" << n << " " << n << "\n255\n";
    for (unsigned int r = 0; r < n; ++r)
      for (unsigned int c = 0; c < n; ++c)
        out.put(is_grain((c + 0.5) / n, 1 - (r + 0.5) / n) ? char(255) :
                                                             char(0));
    AssertThrow(out, dealii::ExcMessage("cannot write " + file));
  }

  /**
   * A 60 um square, HMX below a straight grain-binder interface and the
   * binder phase above it, pulled apart slowly by its top (2 m/s): the
   * binder phase is given HMX's elastic law, so the bulk is one elastic
   * solid and only the interface differs (a relaxing binder block would
   * flow instead of opening the crack). The crack runs along
   * the interface, whose faces are the only weak ones (grain and matrix
   * faces at 300 MPa, the interface at its 35 MPa), periodic sides. Mode I:
   * the interface is the row of horizontal faces at mid-height. Mixed mode:
   * a V, y = |x - L/2| + L/4, whose arms run along half diagonals of the
   * crossed squares (L/h a multiple of 4); the binder block above it is
   * pulled straight up, so each arm opens at 45 degrees, |Delta_t| =
   * Delta_n. The exact answer: the fracture energy booked is Phi0 times
   * the crack's length, all of it failed, nothing else failed or damaged.
   */
  Result
  fracture(const double h, const bool mixed)
  {
    const double      L = 60e-6;
    const std::string image =
      (std::filesystem::temp_directory_path() /
       ("pbx_verify_crack_" + std::to_string(::getpid()) + ".pgm"))
        .string();
    // removed however the set-up ends
    const std::unique_ptr<const std::string, void (*)(const std::string *)>
      remove_image(&image, [](const std::string *file) {
        std::error_code ignored;
        std::filesystem::remove(*file, ignored);
      });
    write_phase_image(image, 480, [mixed](const double x, const double y) {
      return mixed ? y < std::abs(x - 0.5) + 0.25 : y < 0.5;
    });
    std::string strong;
    for (const std::string type : {"Grain", "Matrix"})
      strong +=
        " subsection " + type + "\n  set Maximum traction = 3e8\n end\n";
    pbx_tests::SimulationFromText s(
      "subsection Geometry\n set Side length = 60e-6\n set Element size = " +
      number(h) +
      "\nend\nsubsection Microstructure\n set Type = image\n"
      " subsection image\n  set File = " +
      image +
      "\n  set Threshold = 0.5\n end\nend\n"
      "subsection Binder\n set Bulk law = saint venant-kirchhoff\n"
      " set Density = 1580\n subsection saint venant-kirchhoff\n"
      "  set Young's modulus = 25.325e9\n  set Poisson's ratio = 0.25\n"
      " end\nend\n"
      "subsection Cohesive law\n" +
      strong +
      "end\n"
      "subsection Contact\n set Enabled = false\nend\n"
      "subsection Heat\n set Mode = off\nend\n"
      "subsection Loading\n set Impact velocity = -2\n set Ramp time = 1e-7\n"
      " set Lateral sides = " +
      std::string("confined") +
      "\nend\nsubsection Time\n set End time = 4e-6\nend\n"
      "subsection Output\n set Test mode = true\nend\n");
    s->advance_to(4e-6);
    const auto  &mesh  = s->flat_mesh();
    const auto  &state = s->face_states();
    const double phi0  = s->cohesive_laws()
                          .law(pbx::Cohesive::interface)
                          .parameters()
                          .fracture_energy();
    double failed_length = 0, other_failed = 0;
    for (unsigned int k = 0; k < mesh.n_faces; ++k)
      if (state[2 * k] >= 1 && state[2 * k + 1] >= 1)
        {
          const double length = 2 * mesh.face_weight[k];
          (mesh.face_type[k] == pbx::Cohesive::interface ? failed_length :
                                                           other_failed) +=
            length;
        }
    const auto   e      = s->energies();
    const double booked = e.fracture[0] + e.fracture[1] + e.fracture[2];
    const double crack  = mixed ? std::sqrt(2.) * L : L;
    Result       r;
    r.resolution = h;
    r.quantity   = booked / (phi0 * crack);
    r.error      = std::abs(r.quantity - 1);
    r.cost       = double(mesh.n_cells) * s->step_number();
    r.extra      = {{"failed_length_over_crack", failed_length / crack},
                    {"other_failed_over_crack", other_failed / crack},
                    {"residual_over_W", e.residual() / e.external_work}};
    return r;
  }

  // -----------------------------------------------------------------------
  // Friction
  // -----------------------------------------------------------------------

  /**
   * A block of free nodes pressed by q and pulled by 2 mu q per node over a
   * fixed periodic strip of failed faces, over 2.5 face lengths (through
   * the hand-over to node-to-segment contact): frictional work mu q x per
   * node (the unit test contact_block_sliding at step dt). The first half
   * step loses mu q a dt^2/8-like terms: first order in dt.
   */
  Result
  friction_work(const double dt, const std::string &)
  {
    using namespace contact_tests;
    const unsigned int n = 4;
    const double       h = 30e-6, mu = 0.5, m = 1e-7, q = 1., p = 2 * mu * q;
    const Strip        strip(n, h, pbx::Cohesive::grain);
    const ContactLaws  laws = laws_with(mu);
    ContactSurfaces    contact(laws, strip.view);
    Dynamics           run(contact, upper_block_masses(n, m), dt);
    load_upper(run.load, n, p, -q);
    for (unsigned int face = 0; face < n; ++face)
      for (unsigned int pair = 0; pair < 2; ++pair)
        contact.register_failed_pair(face, pair);
    unsigned int steps = 0;
    while (run.u[2] < 2.5 * h)
      {
        run.step();
        ++steps;
      }
    const double x = run.u[2];
    Result       r;
    r.resolution = dt;
    r.quantity   = run.friction / (2 * n * mu * q * x);
    r.error      = std::abs(r.quantity - 1);
    r.cost       = steps;
    return r;
  }

  // -----------------------------------------------------------------------
  // Heat
  // -----------------------------------------------------------------------

  /**
   * A Gaussian temperature pulse in the binder conducted until its variance
   * has doubled, against the heat kernel (the unit test heat_gaussian):
   * C-weighted l2 error of the vertex values.
   */
  Result
  heat_kernel(const double squares, const std::string &)
  {
    const unsigned int n   = static_cast<unsigned int>(squares);
    const auto         run = pbx_tests::conduct_gaussian_pulse(n);
    Result             r;
    r.resolution = 3e-3 / n;
    r.error      = run.error;
    r.cost       = double(run.sub_steps) * run.vertices;
    return r;
  }

  // -----------------------------------------------------------------------
  // Scenes: the step and the mesh
  // -----------------------------------------------------------------------

  /** Largest |residual|/W over the rows holding more than 1 % of the final
   * external work. */
  double
  worst_residual(const std::vector<pbx::Solver::Energies> &rows)
  {
    double worst = 0;
    for (const auto &e : rows)
      if (e.external_work > 0.01 * rows.back().external_work)
        worst = std::max(worst, std::abs(e.residual()) / e.external_work);
    return worst;
  }

  /**
   * The scene of @p prm_file with Time/Safety factor = @p safety, heat and
   * contact as the file has them, sampled every 10 ns: the ledger's worst
   * |residual|/W (its own error, ledger_dt) and the averaged stress against
   * time (stress_strain_dt, compared with the smallest factor's curve).
   */
  std::vector<std::pair<std::string, Result>>
  time_step(const double safety, const std::string &prm_file)
  {
    pbx_tests::SimulationFromText s(
      text_of_file(prm_file) +
      "subsection Time\n set Safety factor = " + number(safety) +
      "\nend\nsubsection Output\n set Test mode = true\nend\n");
    const double t_end = entry_of(s.prm, "Time", "End time");
    std::vector<pbx::Solver::Energies> rows;
    Result                             curve;
    const unsigned int n_rows = static_cast<unsigned int>(t_end / 1e-8 + 0.5);
    for (unsigned int k = 1; k <= n_rows; ++k)
      {
        s->advance_to(std::min(k * 1e-8, t_end));
        rows.push_back(s->energies());
        curve.curve.push_back({s->time(), s->nominal_state().stress});
      }
    const double cost = double(s->flat_mesh().n_cells) * s->step_number();
    Result       ledger;
    ledger.resolution = safety;
    ledger.error      = worst_residual(rows);
    ledger.cost       = cost;
    ledger.extra      = {{"steps", double(s->step_number())},
                         {"failed_faces",
                          double(s->failed_faces()[0] + s->failed_faces()[1] +
                            s->failed_faces()[2])}};
    curve.resolution  = safety;
    curve.quantity    = curve.curve.back().second;
    curve.cost        = cost;
    return {{"ledger_dt", ledger}, {"stress_strain_dt", curve}};
  }

  /**
   * The scene of @p prm_file on the mesh of element size @p h (m), sampled
   * every 20 ns: the largest averaged stress of the run (mesh_peak_stress)
   * and the largest equivalent stress at a stress concentration
   * (mesh_peak_equivalent): the in-plane von Mises stress of the Cauchy
   * stress, sqrt(s_xx^2 - s_xx s_yy + s_yy^2 + 3 s_xy^2), averaged over
   * each square of a 150 um grid (the same windows on every mesh: a cell's
   * own peak at a staircase corner does not converge), its maximum over the
   * windows and the run. Both are compared with the finest mesh.
   */
  std::vector<std::pair<std::string, Result>>
  mesh_scene(const double h, const std::string &prm_file)
  {
    pbx_tests::SimulationFromText s(
      text_of_file(prm_file) +
      "subsection Geometry\n set Element size = " + number(h) +
      "\nend\nsubsection Output\n set Test mode = true\nend\n"
      // the first 3.4 us of the default scene, before its peak: the mesh
      // study of doc/verification.md
      "subsection Time\n set End time = 3.4e-6\nend\n");
    const double       t_end  = entry_of(s.prm, "Time", "End time");
    const double       L      = entry_of(s.prm, "Geometry", "Side length");
    const double       window = 150e-6;
    const unsigned int n_windows =
      static_cast<unsigned int>(std::round(L / window));
    const auto               &mesh = s->flat_mesh();
    const auto               &bulk = s->get_bulk_forces();
    std::vector<unsigned int> window_of(mesh.n_cells);
    std::vector<double>       window_area(n_windows * n_windows, 0.);
    for (unsigned int c = 0; c < mesh.n_cells; ++c)
      {
        double x = 0, y = 0;
        for (unsigned int v = 0; v < 3; ++v)
          {
            x += mesh.cell_vertices[6 * c + 2 * v] / 3;
            y += mesh.cell_vertices[6 * c + 2 * v + 1] / 3;
          }
        const unsigned int i = std::min(n_windows - 1, unsigned(x / window));
        const unsigned int j = std::min(n_windows - 1, unsigned(y / window));
        window_of[c]         = j * n_windows + i;
        window_area[window_of[c]] += mesh.cell_area[c];
      }
    double             peak_stress = 0, peak_equivalent = 0;
    Result             stress;
    const unsigned int n_rows = static_cast<unsigned int>(t_end / 2e-8 + 0.5);
    for (unsigned int k = 1; k <= n_rows; ++k)
      {
        s->advance_to(std::min(k * 2e-8, t_end));
        const double sigma = s->nominal_state().stress;
        peak_stress        = std::max(peak_stress, sigma);
        stress.curve.push_back({s->time(), sigma});
        std::vector<double> sum(window_area.size(), 0.);
        for (unsigned int c = 0; c < mesh.n_cells; ++c)
          {
            const auto   t = bulk.cauchy_stress(c);
            const double q = std::sqrt(t[0] * t[0] - t[0] * t[1] + t[1] * t[1] +
                                       3 * t[2] * t[2]);
            sum[window_of[c]] += q * mesh.cell_area[c];
          }
        for (unsigned int w = 0; w < sum.size(); ++w)
          peak_equivalent = std::max(peak_equivalent, sum[w] / window_area[w]);
      }
    const double cost = double(mesh.n_cells) * s->step_number();
    stress.resolution = h;
    stress.quantity   = peak_stress;
    stress.cost       = cost;
    stress.extra      = {{"steps", double(s->step_number())},
                         {"cells", double(mesh.n_cells)}};
    Result equivalent;
    equivalent.resolution = h;
    equivalent.quantity   = peak_equivalent;
    equivalent.cost       = cost;
    return {{"mesh_peak_stress", stress}, {"mesh_peak_equivalent", equivalent}};
  }

  // -----------------------------------------------------------------------
  // The table of cases
  // -----------------------------------------------------------------------

  using Runner = std::function<
    std::vector<std::pair<std::string, Result>>(double, const std::string &)>;

  template <typename F>
  Runner
  single(const std::string &name, F f)
  {
    return [name, f](const double level, const std::string &prm) {
      return std::vector<std::pair<std::string, Result>>{{name, f(level, prm)}};
    };
  }

  struct Case
  {
    std::string         name;
    std::string         varies;
    std::vector<double> levels;
    Runner              run;
  };

  std::vector<Case>
  cases()
  {
    const std::vector<double> wave_h  = {60e-6, 30e-6, 15e-6, 7.5e-6};
    const std::vector<double> crack_h = {15e-6, 7.5e-6, 3.75e-6, 1.875e-6};
    return {
      {"wave_hmx", "h", wave_h, single("wave_hmx", wave_hmx)},
      {"wave_binder_instantaneous",
       "h",
       wave_h,
       single("wave_binder_instantaneous",
              [](double h, const std::string &) {
                return wave_binder(h, false);
              })},
      {"wave_binder_relaxed",
       "h",
       wave_h,
       single("wave_binder_relaxed",
              [](double h, const std::string &) {
                return wave_binder(h, true);
              })},
      {"prony_relaxation",
       "dt",
       {2, 5, 10, 20, 40},
       single("prony_relaxation", prony_relaxation)},
      {"prony_constant_rate",
       "dt",
       {1e-8, 1e-9, 1e-10, 1e-11},
       single("prony_constant_rate", prony_constant_rate)},
      {"prony_sinusoid",
       "dt",
       {4e-9, 2e-9, 1e-9, 5e-10, 2.5e-10},
       single("prony_sinusoid", prony_sinusoid)},
      {"fracture_mode_I",
       "h",
       crack_h,
       single("fracture_mode_I",
              [](double h, const std::string &) {
                return fracture(h, false);
              })},
      {"fracture_mixed_mode",
       "h",
       crack_h,
       single("fracture_mixed_mode",
              [](double h, const std::string &) { return fracture(h, true); })},
      {"friction_work",
       "dt",
       {2e-9, 1e-9, 5e-10, 2.5e-10},
       single("friction_work", friction_work)},
      {"heat_kernel",
       "h",
       {15, 30, 60, 120},
       single("heat_kernel", heat_kernel)},
      {"time_step", "safety factor", {0.8, 0.4, 0.2, 0.1, 0.05}, time_step},
      {"mesh", "h", {60e-6, 3e-3 / 70, 30e-6, 20e-6, 15e-6}, mesh_scene}};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      const auto all = cases();
      if (argc == 2 && std::string(argv[1]) == "--list")
        {
          for (const auto &c : all)
            std::cout << c.name << " " << c.levels.size() << " " << c.varies
                      << "\n";
          return 0;
        }
      AssertThrow(argc == 3 || argc == 4,
                  dealii::ExcMessage(
                    "usage: verify_cases --list | CASE LEVEL [PRM_FILE]"));
      const std::string name  = argv[1];
      const int         level = std::stoi(argv[2]);
      const std::string prm   = argc == 4 ? argv[3] : "";
      for (const auto &c : all)
        if (c.name == name)
          {
            AssertThrow(level >= 0 && level < int(c.levels.size()),
                        dealii::ExcMessage("no level " + std::to_string(level) +
                                           " in case " + name));
            const auto   start   = Clock::now();
            const auto   results = c.run(c.levels[level], prm);
            const double wall    = seconds_since(start);
            for (const auto &[sub_case, r] : results)
              {
                std::cout << "result: case=" << sub_case << " level=" << level
                          << " resolution=" << number(r.resolution)
                          << " error=" << number(r.error)
                          << " quantity=" << number(r.quantity)
                          << " cost=" << number(r.cost)
                          << " wall=" << number(wall);
                for (const auto &[key, value] : r.extra)
                  std::cout << " " << key << "=" << number(value);
                std::cout << "\n";
                for (const auto &[t, value] : r.curve)
                  std::cout << "curve: case=" << sub_case << " " << number(t)
                            << " " << number(value) << "\n";
              }
            return 0;
          }
      AssertThrow(false, dealii::ExcMessage("unknown case " + name));
    }
  catch (const std::exception &e)
    {
      std::cerr << "verify_cases: " << e.what() << std::endl;
      return 1;
    }
  return 0;
}
