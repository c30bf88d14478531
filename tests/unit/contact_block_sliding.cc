// Contact module: a block sliding on a block. A periodic strip of four
// failed horizontal faces (length h) is closed by a normal penetration
// delta, so the normal force is N = k_n delta L. The upper block is then
// driven tangentially over s = 2.5 h: the node pairs stick, slip, and hand
// over to node-to-segment contact after half a face length, which carries
// the contact across the segment ends and the periodic side. The
// frictional work equals mu N (s - elastic stick slip) within 1 %, the
// friction force is mu N throughout, and the normal force is unchanged by
// the hand-over.

#include <pbx/contact/contact_surfaces.h>

#include <vector>

#include "../tests.h"
#include "contact_tools.h"

using namespace pbx::Contact;
using namespace contact_tests;
using pbx_tests::check;
using pbx_tests::relative_error;
using pbx_tests::rounded;

int
main()
{
  std::cout << std::setprecision(6);
  const unsigned int n = 4;
  const double       h = 30e-6, L = n * h;
  const double       k = 2e16, mu = 0.5;
  const Strip        strip(n, h, pbx::Cohesive::grain);
  FrictionParameters p;
  p.friction_coefficient = mu;
  p.normal_penalty = p.tangential_penalty = k;
  const ContactLaws laws(std::array<FrictionParameters, 3>{{p, p, p}});

  ContactSurfaces     contact(laws, strip.view);
  std::vector<double> u(8 * n, 0.), f(8 * n, 0.);
  contact.add_forces(u.data(), f.data(), true);
  check(!contact.active() && contact.statistics().segments == 0,
        "nothing set up before the first failure");
  for (unsigned int face = 0; face < n; ++face)
    for (unsigned int pair = 0; pair < 2; ++pair)
      contact.register_failed_pair(face, pair);

  // Close the contact: N = k delta L.
  const double delta = 1e-4 * h;
  const double N     = k * delta * L;
  move_upper(u, n, 0., -delta);
  std::fill(f.begin(), f.end(), 0.);
  contact.add_forces(u.data(), f.data(), true);
  double fx, fy;
  upper_force(f, n, fx, fy);
  std::cout << "normal force / N = " << rounded(fy / N) << "\n";
  check(relative_error(fy, N) < 1e-12, "closed pairs carry N");
  check(contact.statistics().segments == 2 * n &&
          contact.statistics().slaves == 4 * n,
        "segments and slave nodes of the failed faces");

  // Slide over s = 2.5 h in small increments.
  const double       s       = 2.5 * h;
  const unsigned int n_steps = 5000;
  double             work = 0, worst_friction = 0, worst_normal = 0;
  bool               handed_over = false;
  for (unsigned int i = 1; i <= n_steps; ++i)
    {
      const double x = s * i / n_steps;
      move_upper(u, n, x, -delta);
      std::fill(f.begin(), f.end(), 0.);
      contact.add_forces(u.data(), f.data(), true);
      work += contact.step_friction().work[pbx::Cohesive::grain];
      upper_force(f, n, fx, fy);
      if (x > 0.01 * h)
        {
          worst_friction =
            std::max(worst_friction, relative_error(-fx, mu * N));
          worst_normal = std::max(worst_normal, relative_error(fy, N));
        }
      if (contact.pair_released(0, 0))
        handed_over = true;
    }
  const double stick  = mu * delta; // elastic tangential slip k_t^-1 mu T_n
  const double target = mu * N * s;
  std::cout << "frictional work / (mu N s) = " << rounded(work / target, 4)
            << "\n"
            << "frictional work / (mu N (s - stick slip)) = "
            << rounded(work / (mu * N * (s - stick)), 6) << "\n";
  check(relative_error(work, target) < 0.01, "work = mu N s within 1 %");
  check(relative_error(work, mu * N * (s - stick)) < 1e-6,
        "work = mu N (s - stick slip)");
  check(worst_friction < 1e-6, "friction force = mu N while sliding");
  check(worst_normal < 1e-9, "normal force unchanged by the hand-over");
  check(handed_over && contact.statistics().closed_pairs == 0 &&
          contact.statistics().closed_slaves == 4 * n,
        "pairs handed over to node-to-segment contact");
  check(contact.step_friction().work[pbx::Cohesive::matrix] == 0 &&
          contact.step_friction().work[pbx::Cohesive::interface] == 0,
        "booked as grain");
  std::cout << "search rebuilds: " << contact.statistics().rebuilds << "\n";
  return pbx_tests::exit_code();
}
