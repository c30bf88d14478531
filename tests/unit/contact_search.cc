// Contact module: the node-to-segment search. On a periodic strip of
// failed faces the upper block slides over 4.5 face lengths; the node a+ of
// face 0 leaves its pair after half a face, touches its original partner
// segment, is caught by each next segment in turn and, past x = L, by the
// first one again through the periodic shift. Face 2 fails only after the
// sliding started (incremental insertion into the search). The node a-
// of face 0 at x = 0 finds the segment near x = L. In an unconfined scene
// the traction-free sides enter at the first failure, and a free-side node
// pressed by a failed face's segment is pushed out: the penetration it is
// found with is not resisted (it would be energy from nothing), every
// further one is.

#include <pbx/contact/contact_surfaces.h>

#include <algorithm>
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

  unsigned int
  face_of_segment(const ContactSurfaces &contact,
                  const unsigned int     segment,
                  const unsigned int     n,
                  const unsigned int     side)
  {
    for (unsigned int k = 0; segment != ContactSurfaces::invalid && k < n; ++k)
      if (contact.segment_of_face(k, side) == segment)
        return k;
    return ContactSurfaces::invalid;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(6);
  const double       h = 30e-6, k = 2e16;
  FrictionParameters p;
  p.friction_coefficient = 0.5;
  p.normal_penalty = p.tangential_penalty = k;
  const ContactLaws laws(std::array<FrictionParameters, 3>{{p, p, p}});

  {
    const unsigned int  n = 4;
    const Strip         strip(n, h, pbx::Cohesive::grain);
    ContactSurfaces     contact(laws, strip.view);
    std::vector<double> u(8 * n, 0.), f(8 * n, 0.);
    for (const unsigned int face : {0u, 1u, 3u})
      for (unsigned int pair = 0; pair < 2; ++pair)
        contact.register_failed_pair(face, pair);
    const double              delta = 1e-4 * h;
    std::vector<unsigned int> sequence;
    bool                      periodic_ok = false, all_closed = true;
    const unsigned int        n_steps = 4500;
    for (unsigned int i = 0; i <= n_steps; ++i)
      {
        const double x = 4.5 * h * i / n_steps;
        if (i == 1500)
          for (unsigned int pair = 0; pair < 2; ++pair)
            contact.register_failed_pair(2, pair);
        move_upper(u, n, x, -delta);
        std::fill(f.begin(), f.end(), 0.);
        contact.add_forces(u.data(), f.data(), false);
        const unsigned int s = contact.slave_of_face_node(0, 2); // a+
        const unsigned int m = contact.master_of(s);
        if (m != ContactSurfaces::invalid)
          {
            const unsigned int face = face_of_segment(contact, m, n, 0);
            if (sequence.empty() || sequence.back() != face)
              sequence.push_back(face);
          }
        else if (x > 0.5 * h + 1e-3 * h)
          all_closed = false;
        if (std::abs(x - 0.75 * h) < 0.5 * 4.5 * h / n_steps)
          {
            const unsigned int am =
              contact.master_of(contact.slave_of_face_node(0, 0)); // a-
            std::cout << "at s = 0.75 h, a- of face 0 (x = 0) touches the "
                         "upper side of face "
                      << face_of_segment(contact, am, n, 1) << "\n";
            periodic_ok = am != ContactSurfaces::invalid &&
                          am == contact.segment_of_face(3, 1);
          }
      }
    std::cout << "a+ of face 0 touches the lower side of faces:";
    for (const unsigned int face : sequence)
      std::cout << " " << face;
    std::cout << "\nsearch rebuilds: " << contact.statistics().rebuilds << "\n";
    check(sequence == std::vector<unsigned int>({0, 1, 2, 3, 0}),
          "caught by the next segment, across the periodic side too");
    check(all_closed, "in contact at every step after the hand-over");
    check(periodic_ok, "node at x = 0 finds the segment near x = L");
  }

  {
    // Unconfined: one failed face along y = 0 (dofs 0..7) and one cell with
    // a free edge on x = 0 (dofs 8..13), vertices (0,0), (h/2,h/2), (0,h).
    Strip                     strip(1, h, pbx::Cohesive::grain);
    std::vector<unsigned int> cell_dofs     = {8, 9, 10, 11, 12, 13};
    std::vector<double>       cell_vertices = {0, 0, 0.5 * h, 0.5 * h, 0, h};
    strip.view.periodic                     = false;
    strip.view.side_length                  = 100 * h;
    strip.view.n_cells                      = 1;
    strip.view.cell_dofs                    = cell_dofs.data();
    strip.view.cell_vertices                = cell_vertices.data();
    ContactSurfaces     contact(laws, strip.view);
    std::vector<double> u(14, 0.), f(14, 0.);
    contact.add_forces(u.data(), f.data(), false);
    check(contact.statistics().segments == 0, "no free sides before failure");
    contact.register_failed_pair(0, 0);
    contact.register_failed_pair(0, 1);
    // Stand the upper side of the face up at x = h/1000, facing +x, across
    // the free edge.
    u[2] = 1e-3 * h;
    u[3] = -0.5 * h;
    u[6] = 1e-3 * h - h;
    u[7] = 1.5 * h;
    contact.add_forces(u.data(), f.data(), false);
    const auto stats = contact.statistics();
    std::cout << "unconfined: segments " << stats.segments << ", slave nodes "
              << stats.slaves << ", closed " << stats.closed_slaves << "\n";
    check(stats.segments == 3 && stats.slaves == 6,
          "free side added at the first failure");
    // the free sides enter first: slave nodes 0 and 1
    const unsigned int free_0 = 0, free_1 = 1;
    check(contact.master_of(free_0) == contact.segment_of_face(0, 1) &&
            contact.master_of(free_1) == contact.segment_of_face(0, 1),
          "free-side nodes find the intruding segment");
    check(f[8] == 0 && f[12] == 0, "penetration at first contact not resisted");
    // press 1e-3 h further
    std::fill(f.begin(), f.end(), 0.);
    u[2] += 1e-3 * h;
    u[6] += 1e-3 * h;
    contact.add_forces(u.data(), f.data(), false);
    const double expected = 0.5 * 0.5 * h * k * 1e-3 * h;
    check(relative_error(f[12], expected) < 1e-9 &&
            relative_error(f[8], expected) < 1e-9,
          "free-side nodes pushed out by k_n (g - g_first) w/2");
    // back to where contact began: no force, then out of contact
    std::fill(f.begin(), f.end(), 0.);
    u[2] -= 1e-3 * h;
    u[6] -= 1e-3 * h;
    contact.add_forces(u.data(), f.data(), false);
    check(std::abs(f[8]) < 1e-9 * expected && std::abs(f[12]) < 1e-9 * expected,
          "no force at the first-contact position");
  }
  return pbx_tests::exit_code();
}
