// The step control of deformed meshes (StepSizeControl). For the right
// triangle (0,0), (h,0), (0,h) the largest squared shape-function gradient
// is 2/h^2 (node 0); under F = diag(1, lambda) it is (1 + 1/lambda^2)/h^2,
// so the eigenvalue ratio is r = (1 + 1/lambda^2)/2: 2.5 at lambda = 0.5,
// 50.5 at lambda = 0.1. A rigid rotation and a uniform dilation J = s^2
// give r = 1 and 1/s^2. The step is safety x 2/sqrt(r omega_0^2 +
// omega_coh^2), the initial step when nothing is deformed.

#include <pbx/solver/time_stepping.h>

#include <cmath>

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
  mesh.n_cells        = 1;
  mesh.cell_gradients = {-1 / h, -1 / h, 1 / h, 0, 0, 1 / h};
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
  return pbx_tests::exit_code();
}
