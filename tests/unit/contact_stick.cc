// Contact module: sticking and penetration. Below the friction threshold a
// closed strip of failed faces sticks: the tangential force is the elastic
// k_t Delta_t L, nothing is dissipated, and the force returns to zero when
// the tangential load is removed. Under a normal load F the upper block comes
// to rest (damped explicit dynamics) at the penetration F / (k_n L).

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
  const unsigned int n = 3;
  const double       h = 30e-6, L = n * h;
  const double       kn = 2e16, kt = 1e16, mu = 0.5;
  const Strip        strip(n, h, pbx::Cohesive::grain);
  const ContactLaws  laws(parameters(mu, kn, kt));

  {
    ContactSurfaces     contact(laws, strip.view);
    std::vector<double> u(8 * n, 0.), f(8 * n, 0.);
    for (unsigned int face = 0; face < n; ++face)
      for (unsigned int pair = 0; pair < 2; ++pair)
        contact.register_failed_pair(face, pair);
    const double delta = 1e-4 * h, N = kn * delta * L;
    // the stick limit is mu kn delta / kt; load to 80 % of it and back
    const double a    = 0.8 * mu * kn * delta / kt;
    double       work = 0, fx, fy, peak = 0;
    for (unsigned int i = 0; i <= 400; ++i)
      {
        const double x = i <= 200 ? a * i / 200 : a * (400 - i) / 200;
        move_upper(u, n, x, -delta);
        std::fill(f.begin(), f.end(), 0.);
        contact.add_forces(u.data(), f.data(), true);
        work += contact.step_friction().total();
        upper_force(f, n, fx, fy);
        if (i == 200)
          peak = fx;
      }
    std::cout << "peak tangential force / (k_t a L) = "
              << rounded(-peak / (kt * a * L))
              << ", / (mu N) = " << rounded(-peak / (mu * N)) << "\n";
    check(relative_error(-peak, kt * a * L) < 1e-10,
          "elastic tangential force k_t a L while sticking");
    check(work == 0., "sticking dissipates nothing");
    check(std::abs(fx) < 1e-9 * mu * N,
          "tangential force returns when unloaded");
    check(relative_error(fy, N) < 1e-12, "normal force kept");
    check(contact.statistics().closed_pairs == 2 * n, "all pairs closed");
  }

  {
    // Penetration under a load: each upper node of mass m carries F/(2n),
    // damped central differences until rest.
    ContactSurfaces     contact(laws, strip.view);
    std::vector<double> u(8 * n, 0.), v(8 * n, 0.), f(8 * n, 0.);
    for (unsigned int face = 0; face < n; ++face)
      for (unsigned int pair = 0; pair < 2; ++pair)
        contact.register_failed_pair(face, pair);
    const double              F     = 2e3;  // N/m, on the whole block
    const double              m     = 1e-7; // kg/m per node
    const double              omega = std::sqrt(kn * 0.5 * h / m);
    const double              dt = 0.2 / omega, c = 0.5 * m * omega; // damping
    std::vector<unsigned int> upper;
    for (unsigned int k = 0; k < n; ++k)
      {
        upper.push_back(8 * k + 2);
        upper.push_back(8 * k + 6);
      }
    for (unsigned int step = 0; step < 20000; ++step)
      {
        std::fill(f.begin(), f.end(), 0.);
        contact.add_forces(u.data(), f.data(), false);
        for (const unsigned int i : upper)
          for (const unsigned int d : {i, i + 1})
            {
              const double load = d == i ? 0. : -F / upper.size();
              v[d] += dt * (f[d] + load - c * v[d]) / m;
              u[d] += dt * v[d];
            }
      }
    double penetration = 0;
    for (const unsigned int i : upper)
      penetration -= u[i + 1] / upper.size();
    std::cout << "penetration / (F / (k_n L)) = "
              << rounded(penetration / (F / (kn * L))) << "\n";
    check(relative_error(penetration, F / (kn * L)) < 1e-6,
          "penetration = F / k_n per unit length");
    check(penetration < 0.01 * h, "penetration below 1 % of h");
  }
  return pbx_tests::exit_code();
}
