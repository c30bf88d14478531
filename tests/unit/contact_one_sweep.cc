// Contact module: the diagonal of the sweeps. One failed face of length h at
// an angle theta to the x axis, all four nodes free with mass m; the plus
// side approaches the minus side with speed v along the face normal and
// slides with speed s along it. Each node is in one constraint, so the
// diagonal D = sum_i w_i^2 k_i / m_i = 2 / m is the exact effective inverse
// mass whatever the orientation, and a single sweep stops the approach:
// both sides end at the mean normal velocity, momentum is kept, the sliding
// (mu = 0) is untouched and the normal loss is m v^2 / 4 per pair. A
// diagonal that sums |B| per component would be up to twice too large on a
// slanted face and leave up to half of the approach after one sweep.

#include <pbx/contact/contact_surfaces.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <vector>

#include "../tests.h"
#include "contact_tools.h"

using namespace pbx::Contact;
using namespace contact_tests;
using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::setprecision(6);
  const double h = 30e-6, m = 1e-7, dt = 1e-9, v = 10., s = 4.;
  const double pi = std::acos(-1.);
  // one sweep, no stopping on the tolerance
  const ContactLaws laws(std::array<double, 3>{{0., 0., 0.}},
                         true,
                         0.25,
                         0.5,
                         1,
                         1e-12);
  for (const double degrees : {0., 30., 45., 60., 135.})
    {
      const double theta = degrees * pi / 180;
      const double tx = std::cos(theta), ty = std::sin(theta);
      const double nx = -ty, ny = tx; // left of the tangent: the plus side
      const Strip  strip(1, h, pbx::Cohesive::grain, theta, false);

      ContactSurfaces contact(laws, strip.view);
      Dynamics        run(contact, std::vector<double>(8, m), dt);
      contact.register_failed_pair(0, 0);
      contact.register_failed_pair(0, 1);
      // nodes a-, a+, b-, b+: the plus nodes (2, 6) approach and slide
      for (const unsigned int node : {2u, 6u})
        {
          run.v[node]     = -v * nx + s * tx;
          run.v[node + 1] = -v * ny + s * ty;
        }
      run.step();
      std::cout << "theta = " << degrees << " deg: sweeps "
                << contact.last_sweeps() << ", normal loss / (m v^2 / 2) = "
                << rounded(run.normal_loss / (m * v * v * 0.5), 6) << "\n";
      double worst_normal = 0, worst_slide = 0, worst_momentum = 0;
      for (const unsigned int pair : {0u, 1u})
        {
          const unsigned int minus = 4 * pair, plus = 4 * pair + 2;
          const double       rel_x = run.v[plus] - run.v[minus];
          const double       rel_y = run.v[plus + 1] - run.v[minus + 1];
          worst_normal =
            std::max(worst_normal, std::abs(rel_x * nx + rel_y * ny));
          worst_slide =
            std::max(worst_slide, std::abs(rel_x * tx + rel_y * ty - s));
          for (const unsigned int k : {0u, 1u})
            {
              const double before =
                k == 0 ? -v * nx + s * tx : -v * ny + s * ty;
              worst_momentum =
                std::max(worst_momentum,
                         std::abs(run.v[plus + k] + run.v[minus + k] - before));
            }
        }
      const std::string name = "theta = " + std::to_string(int(degrees));
      check(worst_normal < 1e-12 * v, name + ": approach stopped in one sweep");
      check(worst_slide < 1e-12 * v, name + ": sliding untouched");
      check(worst_momentum < 1e-12 * v, name + ": momentum kept");
      check(std::abs(run.normal_loss - 2 * 0.25 * m * v * v) < 1e-9 * m * v * v,
            name + ": normal loss m v^2 / 4 per pair");
    }
  return pbx_tests::exit_code();
}
