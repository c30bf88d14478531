// The step control of deformed meshes (StepSizeControl). For the right
// triangle (0,0), (h,0), (0,h) the largest squared shape-function gradient
// is 2/h^2 (node 0); under F = diag(1, lambda) it is (1 + 1/lambda^2)/h^2,
// so the eigenvalue ratio is r = (1 + 1/lambda^2)/2: 2.5 at lambda = 0.5,
// 50.5 at lambda = 0.1. A rigid rotation and a uniform dilation J = s^2
// give r = 1 and 1/s^2. The step is safety x 2/sqrt(r omega_0^2 +
// omega_coh^2), the initial step when nothing is deformed. The time loop
// evaluates the bound in SIMD lanes: for eleven triangles (a block of eight
// and one of three) and deformations up to squeezed and inverted ones, the
// lanes give the bits of the one-cell function.

#include <pbx/solver/time_stepping.h>

#include <cmath>
#include <cstring>

#include "../tests.h"

using namespace pbx::Solver;
using pbx_tests::check;
using pbx_tests::relative_error;
using pbx_tests::rounded;

int
main()
{
  std::cout << std::setprecision(8);
  const double        h = 30e-6;
  pbx::Mesh::FlatMesh mesh;
  mesh.n_cells = 1;
  mesh.set_cell_gradients({-1 / h, -1 / h, 1 / h, 0, 0, 1 / h});
  StableTimeStep reference;
  reference.bulk         = 3e-9;
  reference.cohesive     = 0.7e-9;
  const double omega2_0  = 4 / (reference.bulk * reference.bulk);
  const double omega2_c  = 4 / (reference.cohesive * reference.cohesive);
  reference.combined     = 2 / std::sqrt(omega2_0 + omega2_c);
  const double    safety = 0.8;
  StepSizeControl control;
  control.initialize(mesh,
                     reference,
                     {omega2_0},
                     safety * reference.combined,
                     safety);

  const double identity[4] = {1, 0, 0, 1};
  check(std::abs(control.ratio(0, identity) - 1) < 1e-14 &&
          relative_error(control.step_for(control.omega2(0, identity)),
                         control.initial_step()) < 1e-14,
        "undeformed: r = 1, the initial step");
  for (const double lambda : {0.5, 0.1})
    {
      const double F[4]  = {1, 0, 0, lambda};
      const double exact = (1 + 1 / (lambda * lambda)) / 2;
      std::cout << "lambda = " << lambda
                << ": r = " << rounded(control.ratio(0, F), 8) << ", exact "
                << exact << "\n";
      check(relative_error(control.ratio(0, F), exact) < 1e-12,
            "uniaxial compression: r = (1 + 1/lambda^2)/2");
      const double step = control.step_for(control.omega2(0, F));
      check(relative_error(step,
                           safety * 2 /
                             std::sqrt(exact * omega2_0 + omega2_c)) < 1e-12,
            "step = safety 2/sqrt(r omega_0^2 + omega_coh^2)");
    }
  const double angle = 0.7, c = std::cos(angle), s = std::sin(angle);
  const double rotation[4] = {c, -s, s, c};
  check(std::abs(control.ratio(0, rotation) - 1) < 1e-12,
        "rigid rotation: r = 1");
  const double dilation[4] = {1.5, 0, 0, 1.5};
  check(relative_error(control.ratio(0, dilation), 1 / 2.25) < 1e-12,
        "dilation by s: r = 1/s^2");

  // Eleven triangles of random shapes, their F random, in lanes.
  unsigned long long seed   = 12345;
  const auto         random = [&seed]() {
    seed = 6364136223846793005ULL * seed + 1442695040888963407ULL;
    return double(seed >> 11) / double(1ULL << 53); // [0, 1)
  };
  const unsigned int  n_cells = 11;
  pbx::Mesh::FlatMesh cells;
  cells.n_cells = n_cells;
  std::vector<double> cell_omega2, gradients;
  for (unsigned int c = 0; c < n_cells; ++c)
    {
      // counterclockwise: (0, 0), (h, y1), (x2, h)
      const double x1 = h, y1 = 0.5 * h * (random() - 0.5);
      const double x2 = h * (random() - 0.5), y2 = h;
      const double two_area = x1 * y2 - x2 * y1;
      // grad N_a = perp(X_c - X_b) / (2 A), (a, b, c) cyclic
      gradients.insert(gradients.end(),
                       {(y1 - y2) / two_area,
                        (x2 - x1) / two_area,
                        y2 / two_area,
                        -x2 / two_area,
                        -y1 / two_area,
                        x1 / two_area});
      cell_omega2.push_back(omega2_0 * (0.5 + random()));
    }
  cells.set_cell_gradients(gradients);
  StepSizeControl lanes_control;
  lanes_control.initialize(cells,
                           reference,
                           cell_omega2,
                           safety * reference.combined,
                           safety);
  unsigned int compared = 0, differing = 0;
  for (unsigned int round = 0; round < 100; ++round)
    for (unsigned int c0 = 0; c0 < n_cells; c0 += pbx::n_lanes)
      {
        const unsigned int n = std::min(pbx::n_lanes, n_cells - c0);
        double             Fd[4][pbx::n_lanes], gd[6][pbx::n_lanes];
        double             Fc[pbx::n_lanes][4];
        for (unsigned int l = 0; l < pbx::n_lanes; ++l)
          {
            const unsigned int c = c0 + std::min(l, n - 1);
            // from near the identity to squeezed, sheared and inverted
            const double scale = round % 4 == 3 ? 2. : 0.3;
            for (unsigned int k = 0; k < 4; ++k)
              Fc[l][k] =
                (k == 0 || k == 3 ? 1. : 0.) + scale * (random() - 0.5);
            for (unsigned int k = 0; k < 4; ++k)
              Fd[k][l] = Fc[std::min(l, n - 1)][k];
            for (unsigned int k = 0; k < 6; ++k)
              gd[k][l] = cells.cell_gradients(c)[k];
          }
        pbx::Lanes F[4], g[6];
        for (unsigned int k = 0; k < 4; ++k)
          F[k] = pbx::load_lanes(Fd[k]);
        for (unsigned int k = 0; k < 6; ++k)
          g[k] = pbx::load_lanes(gd[k]);
        const pbx::Lanes w2 = lanes_control.omega2(c0, n, F, g);
        for (unsigned int l = 0; l < n; ++l)
          {
            const double one  = lanes_control.omega2(c0 + l, Fc[l]);
            const double lane = w2[l];
            ++compared;
            differing += std::memcmp(&one, &lane, sizeof(double)) != 0;
          }
      }
  std::cout << "bounds compared in lanes: " << compared
            << ", differing bits: " << differing << "\n";
  check(compared == 1100 && differing == 0,
        "the bound in SIMD lanes = the one-cell bound, to the bit");
  return pbx_tests::exit_code();
}
