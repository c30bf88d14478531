// Contact module: energy over a load-unload cycle. The upper block of a
// strip of failed faces (free nodes of mass m, no bulk) is thrown against
// the fixed lower block obliquely and bounces off. With mu = 0 the contact
// is conservative: the kinetic energy after the bounce equals the one
// before, nothing is dissipated, the tangential velocity is unchanged. The
// same holds when the block arrives offset by more than half a face, so
// that node-to-segment contact carries the impact. With mu = 0.5 the kinetic
// energy lost equals the booked frictional work, and the block leaves with the
// tangential velocity reduced by the Coulomb impulse mu |p_n|. With mu = 10
// it sticks: the tangential traction stays below mu |t_n| (their ratio is
// |v_x / v_y| = 2.5 throughout, both penalties being equal), it slips only
// in the first and last step of the contact (frictional work below 1 % of
// the kinetic energy), and the tangential penalty gives the tangential
// velocity back reversed, like the normal one.

#include <pbx/contact/contact_surfaces.h>

#include <vector>

#include "../tests.h"
#include "contact_tools.h"

using namespace pbx::Contact;
using namespace contact_tests;
using pbx_tests::check;
using pbx_tests::relative_error;
using pbx_tests::rounded;

namespace
{
  struct Bounce
  {
    double kinetic_before, kinetic_after, friction, vx_after, max_penetration;
    unsigned int closed_slaves = 0;
  };

  Bounce
  bounce(const Strip       &strip,
         const unsigned int n,
         const double       mu,
         const double       offset)
  {
    const double       h = strip.view.element_size, k = 2e16;
    FrictionParameters p;
    p.friction_coefficient = mu;
    p.normal_penalty = p.tangential_penalty = k;
    const ContactLaws   laws(std::array<FrictionParameters, 3>{{p, p, p}});
    ContactSurfaces     contact(laws, strip.view);
    std::vector<double> u(8 * n, 0.), v(8 * n, 0.), f(8 * n, 0.);
    for (unsigned int face = 0; face < n; ++face)
      for (unsigned int pair = 0; pair < 2; ++pair)
        contact.register_failed_pair(face, pair);
    std::vector<unsigned int> upper;
    for (unsigned int j = 0; j < n; ++j)
      {
        upper.push_back(8 * j + 2);
        upper.push_back(8 * j + 6);
      }
    const double m = 1e-7, vx = 50, vy = -20, gap = 1e-3 * h;
    for (const unsigned int i : upper)
      {
        u[i]     = offset;
        u[i + 1] = gap;
        v[i]     = vx;
        v[i + 1] = vy;
      }
    const double omega = std::sqrt(k * 0.5 * h / m);
    const double dt    = 0.05 / omega;
    Bounce       b;
    b.kinetic_before  = 0.5 * m * upper.size() * (vx * vx + vy * vy);
    b.friction        = 0;
    b.max_penetration = 0;
    contact.add_forces(u.data(), f.data(), false);
    for (unsigned int step = 0; step < 4000; ++step)
      {
        for (const unsigned int i : upper)
          for (const unsigned int d : {i, i + 1})
            {
              v[d] += 0.5 * dt * f[d] / m;
              u[d] += dt * v[d];
            }
        std::fill(f.begin(), f.end(), 0.);
        contact.add_forces(u.data(), f.data(), false);
        b.friction += contact.step_friction().total();
        b.closed_slaves =
          std::max(b.closed_slaves, contact.statistics().closed_slaves);
        for (const unsigned int i : upper)
          {
            for (const unsigned int d : {i, i + 1})
              v[d] += 0.5 * dt * f[d] / m;
            b.max_penetration = std::max(b.max_penetration, -u[i + 1]);
          }
      }
    b.kinetic_after = 0;
    b.vx_after      = 0;
    for (const unsigned int i : upper)
      {
        b.kinetic_after += 0.5 * m * (v[i] * v[i] + v[i + 1] * v[i + 1]);
        b.vx_after += v[i] / upper.size();
        if (u[i + 1] < 0)
          b.kinetic_after = -1; // still in contact: the test is too short
      }
    return b;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(6);
  const unsigned int n = 4;
  const double       h = 30e-6;
  const Strip        strip(n, h, pbx::Cohesive::matrix);
  for (const double offset : {0., 0.7 * h})
    {
      const std::string where = offset == 0 ? "node pairs" : "node-to-segment";
      const Bounce      b     = bounce(strip, n, 0., offset);
      std::cout << where << ", mu = 0: kinetic after / before = "
                << rounded(b.kinetic_after / b.kinetic_before, 4)
                << ", max penetration / h = "
                << rounded(b.max_penetration / h, 2) << "\n";
      // the error of the explicit step at contact onset, O(dt)
      check(relative_error(b.kinetic_after, b.kinetic_before) < 1e-3,
            where + ", mu = 0: kinetic energy conserved within 0.1 %");
      check(b.friction == 0., where + ", mu = 0: no friction");
      // the free upper nodes tilt a little, which turns the normal
      check(relative_error(b.vx_after, 50.) < 1e-3,
            where + ", mu = 0: tangential velocity unchanged");
      check((b.closed_slaves > 0) == (offset > 0),
            where + ": carried by the expected kind of contact");

      const Bounce r    = bounce(strip, n, 0.5, offset);
      const double lost = r.kinetic_before - r.kinetic_after;
      std::cout << where << ", mu = 0.5: friction / kinetic energy lost = "
                << rounded(r.friction / lost, 4)
                << ", vx after = " << rounded(r.vx_after, 3) << " m/s\n";
      check(lost > 0.01 * r.kinetic_before, where + ", mu = 0.5: dissipates");
      // sliding throughout: the Coulomb impulse mu |p_n| = 0.5 * 2 * 20 m/s
      check(relative_error(r.vx_after, 30.) < 0.01,
            where + ", mu = 0.5: tangential velocity 50 - 20 m/s");
      check(std::abs(lost - r.friction) < 1e-3 * r.kinetic_before,
            where + ", mu = 0.5: energy lost = frictional work");

      const Bounce st = bounce(strip, n, 10., offset);
      std::cout << where << ", mu = 10: kinetic after / before = "
                << rounded(st.kinetic_after / st.kinetic_before, 4)
                << ", vx after = " << rounded(st.vx_after, 3)
                << " m/s, friction / kinetic before = "
                << rounded(st.friction / st.kinetic_before, 1) << "\n";
      // slip only in the first and last step of the contact, where the
      // penetration is a fraction of a step's approach while the tangential
      // increment is a whole step's
      check(st.friction < 1e-2 * st.kinetic_before,
            where + ", mu = 10: sticks, frictional work below 1 %");
      check(relative_error(st.kinetic_after, st.kinetic_before) < 1e-3,
            where + ", mu = 10: kinetic energy conserved within 0.1 %");
      check(relative_error(st.vx_after, -50.) < 0.01,
            where + ", mu = 10: tangential velocity given back reversed");
    }
  return pbx_tests::exit_code();
}
