// Contact module: the node-to-segment search. On a periodic strip of
// failed faces the upper block (free nodes pressed down and pulled along,
// explicit dynamics with the corrector) slides over 4.5 face lengths; the
// node a+ of face 0 leaves its pair after half a face, touches its original
// partner segment, is caught by each next segment in turn and, past x = L,
// by the first one again through the periodic shift. Face 2 fails only
// after the sliding started (incremental insertion into the search; its
// upper nodes are held fixed). The node a- of face 0 at x = 0 finds the
// segment near x = L. In an unconfined scene the traction-free sides enter
// at the first failure; a penetration a free-side node is found with is
// held, not pushed out (that would be energy from nothing), and a further
// approach of the intruding segment pushes the node along. A failed face
// whose two sides turn by more than a right angle against each other
// releases its pairs to node-to-segment contact, and a held penetration is
// measured along the normal of the step, so that a face that turns does not
// push it out. A slave inside the cell of a failed side is held against
// that side, also where it lies just above another, closer side, and against
// that side only where it lies just behind the closer side; inside the cells
// of two sides, against both. Of two sides equally close to a slave (at the
// end they share), it is judged against the one it projects into. The node
// of a held pair at a vertex where failed faces meet, inside a cell that
// meets its own cell at that vertex only, is held against that cell's sides.

#include <pbx/contact/contact_surfaces.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <tuple>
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

  /** Hand every pair of the first @p n faces over to @p contact. */
  void
  register_all(ContactSurfaces &contact, const unsigned int n)
  {
    for (unsigned int face = 0; face < n; ++face)
      for (unsigned int pair = 0; pair < 2; ++pair)
        contact.register_failed_pair(face, pair);
  }

  /** Hold every dof of @p step (zero inverse mass) but those of node a+ of
   * face 0 (dofs 2 and 3), of mass @p m. */
  void
  free_only_a_plus(OneCorrection     &step,
                   const unsigned int n_dofs,
                   const double       m)
  {
    for (unsigned int i = 0; i < n_dofs; ++i)
      step.inverse_mass[i] = i == 2 || i == 3 ? 1 / m : 0.;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::setprecision(6);
  const double      h = 30e-6, mu = 0.5, m = 1e-7, q = 1., dt = 1e-9;
  const ContactLaws laws(std::array<double, 3>{{mu, mu, mu}});

  {
    const unsigned int  n = 4;
    const Strip         strip(n, h, pbx::Cohesive::grain);
    ContactSurfaces     contact(laws, strip.view);
    std::vector<double> mass = upper_block_masses(n, m);
    for (const unsigned int d : {18u, 19u, 22u, 23u}) // upper nodes of face 2
      mass[d] = 0;
    Dynamics run(contact, mass, dt);
    load_upper(run.load, n, 2 * mu * q, -q);
    for (const unsigned int face : {0u, 1u, 3u})
      for (unsigned int pair = 0; pair < 2; ++pair)
        contact.register_failed_pair(face, pair);
    std::vector<unsigned int> sequence;
    bool periodic_ok = false, periodic_seen = false, all_closed = true,
         face_2_added = false;
    while (run.u[2] < 4.5 * h)
      {
        if (!face_2_added && run.u[2] > 1.5 * h)
          {
            for (unsigned int pair = 0; pair < 2; ++pair)
              contact.register_failed_pair(2, pair);
            face_2_added = true;
          }
        run.step();
        const double       x      = run.u[2];
        const unsigned int s      = contact.slave_of_face_node(0, 2); // a+
        const unsigned int master = contact.master_of(s);
        if (master != ContactSurfaces::invalid)
          {
            const unsigned int face = face_of_segment(contact, master, n, 0);
            if (sequence.empty() || sequence.back() != face)
              sequence.push_back(face);
          }
        else if (contact.pair_released(0, 0))
          all_closed = false;
        if (!periodic_seen && x > 0.75 * h)
          {
            const unsigned int am =
              contact.master_of(contact.slave_of_face_node(0, 0)); // a-
            std::cout << "at s = 0.75 h, a- of face 0 (x = 0) touches the "
                         "upper side of face "
                      << face_of_segment(contact, am, n, 1) << "\n";
            periodic_ok = am != ContactSurfaces::invalid &&
                          am == contact.segment_of_face(3, 1);
            periodic_seen = true;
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
    // Unconfined: one failed face along y = 0 (dofs 0..7, prescribed) and
    // one cell with a free edge on x = 0 (dofs 8..13, mass m), vertices
    // (0,0), (h/2,h/2), (0,h).
    Strip                     strip(1, h, pbx::Cohesive::grain);
    std::vector<unsigned int> cell_dofs     = {8, 9, 10, 11, 12, 13};
    std::vector<double>       cell_vertices = {0, 0, 0.5 * h, 0.5 * h, 0, h};
    strip.view.periodic                     = false;
    strip.view.side_length                  = 100 * h;
    strip.view.n_cells                      = 1;
    strip.view.cell_dofs                    = cell_dofs.data();
    strip.view.cell_vertices                = cell_vertices.data();
    ContactSurfaces contact(laws, strip.view);
    using Vector = StepState::Vector;
    Vector u(14), v(14), f(14), inverse_mass(14), scratch(14);
    for (unsigned int i = 8; i < 14; ++i)
      inverse_mass[i] = 1 / m;
    const StepState state = step_state(u, v, f, inverse_mass, dt);
    contact.correct(state, scratch);
    check(contact.statistics().segments == 0, "no free sides before failure");
    register_all(contact, 1);
    // Stand the upper side of the face up at x = h/1000, facing +x, across
    // the free edge, at rest.
    u[2] = 1e-3 * h;
    u[3] = -0.5 * h;
    u[6] = 1e-3 * h - h;
    u[7] = 1.5 * h;
    contact.correct(state, scratch);
    const auto stats = contact.statistics();
    std::cout << "unconfined: segments " << stats.segments << ", slave nodes "
              << stats.slaves << "\n";
    check(stats.segments == 3 && stats.slaves == 6,
          "free side added at the first failure");
    check(u[8] == 0 && u[12] == 0 && stats.closed_slaves == 0,
          "penetration at first contact held, not pushed out");
    // The segment moves on by 1e-3 h within the step.
    v[2] = v[6] = 1e-3 * h / dt;
    u[2] += 1e-3 * h;
    u[6] += 1e-3 * h;
    contact.correct(state, scratch);
    // the free sides entered first: slave nodes 0 and 1
    check(contact.master_of(0) == contact.segment_of_face(0, 1) &&
            contact.master_of(1) == contact.segment_of_face(0, 1),
          "free-side nodes find the intruding segment");
    std::cout << "free-side nodes pushed by " << rounded(u[8] / (1e-3 * h), 9)
              << " and " << rounded(u[12] / (1e-3 * h), 9)
              << " x the approach\n";
    check(relative_error(u[8], 1e-3 * h) < 1e-9 &&
            relative_error(u[12], 1e-3 * h) < 1e-9 && u[10] == 0,
          "the approach pushes the free-side nodes along");
    double support = 0;
    for (const auto &[dof, impulse] : contact.step_ledger().boundary_impulses)
      support += impulse;
    check(relative_error(-support, 2 * m * 1e-3 * h / dt) < 1e-9,
          "the prescribed segment takes the impulse");
  }

  {
    // A slave inside the cell of a failed side is held against that side
    // even where another facing side is closer: a released node a+ of face
    // 0 at (1.2 h, -0.1 h), inside the lower cell of face 1 (vertices
    // (h, 0), (2 h, 0), (1.5 h, -0.5 h)), 0.05 h from face 2's lower side
    // (which has no cell), moved to y = @p side_y under or over it, moving
    // down by delta in the step (b+ along, so that its own side still faces
    // down). The other nodes are held (zero inverse mass). Returns the
    // slave's master segment (0: face 1's lower side, 1: face 2's, 2:
    // none), its motion in units of the approach and whether an impulse
    // reached node a- of face 2 (an end of face 2's lower side that no
    // other contact involves: a constraint of the slave against that side).
    const auto inside_one_cell = [&](const double side_y) {
      Strip strip(3, h, pbx::Cohesive::grain, 0, false);
      strip.view.side_length = 100 * h;
      std::vector<unsigned int> cell_dofs =
        {0, 1, 4, 5, 24, 25, 8, 9, 12, 13, 26, 27};
      std::vector<double> cell_vertices =
        {0, 0, h, 0, 0.5 * h, -0.5 * h, h, 0, 2 * h, 0, 1.5 * h, -0.5 * h};
      strip.view.n_cells       = 2;
      strip.view.cell_dofs     = cell_dofs.data();
      strip.view.cell_vertices = cell_vertices.data();
      ContactSurfaces contact(laws_with(mu), strip.view);
      register_all(contact, 3);
      OneCorrection step(28, m, dt);
      free_only_a_plus(step, 28, m);
      step.u[16]         = -h; // a- of face 2 to (h, side_y)
      step.u[17]         = side_y;
      step.u[20]         = -1.6 * h; // b- of face 2 to (1.4 h, side_y)
      step.u[21]         = side_y;
      const double delta = 1e-3 * h;
      step.u[2]          = 1.2 * h;
      step.u[3]          = -0.1 * h;
      step.u[6]          = 1.2 * h; // b+ along, to (2.2 h, -0.1 h)
      step.u[7]          = -0.1 * h;
      step.v[3]          = -delta / dt;
      step.correct(contact);
      const unsigned int master =
        contact.master_of(contact.slave_of_face_node(0, 2));
      return std::make_tuple(
        master == contact.segment_of_face(1, 0) ? 0 :
        master == contact.segment_of_face(2, 0) ? 1 :
                                                  2,
        (step.u[3] + 0.1 * h) / delta,
        std::any_of(contact.step_ledger().boundary_impulses.begin(),
                    contact.step_ledger().boundary_impulses.end(),
                    [](const auto &entry) {
                      return entry.first == 16 || entry.first == 17;
                    }));
    };
    const char *names[] = {"its side", "face 2's lower side", "nothing"};

    // face 2's lower side 0.05 h under the slave: the slave is in front of it
    const auto [master, moved, pushed] = inside_one_cell(-0.15 * h);
    std::cout << "a+ of face 0 inside the lower cell of face 1: held against "
              << names[master] << ", moved by " << rounded(moved, 9)
              << " x the approach\n";
    check(master == 0,
          "inside a cell, held against that cell's failed side, not judged by "
          "the closer side it is above");
    check(std::abs(moved - 1) < 1e-9, "its approach stopped");

    // face 2's lower side 0.05 h over the slave: the slave is behind it, and
    // approaches it, but has entered the cell of face 1 (face 2's side has
    // none here)
    const auto         behind        = inside_one_cell(-0.05 * h);
    const unsigned int master_behind = std::get<0>(behind);
    const bool         pushed_behind = std::get<2>(behind);
    std::cout << "a+ of face 0 inside the lower cell of face 1, behind face "
                 "2's lower side: held against "
              << names[master_behind] << ", face 2's lower side pushed: "
              << (pushed_behind ? "yes" : "no") << "\n";
    check(master_behind == 0 && !pushed_behind && !pushed,
          "inside a cell, held against that cell's side only, not also "
          "against the closer side it is behind");
  }

  {
    // A slave inside the cells of two facing sides at once (where cracks
    // meet) is held against both: a released node a+ of face 0 at
    // (1.35 h, -0.1 h), 0.1 h inside the lower cell of face 1 (below its
    // side y = 0) and 0.05 h inside the lower cell of face 2, turned by a
    // right angle so that its side is x = 1.3 h (from (1.3 h, 0.4 h) to
    // (1.3 h, -0.6 h), facing -x, apex (1.8 h, -0.1 h)), moving by delta in
    // x and -delta in y in the step. Its own side faces (1, -1)/sqrt(2)
    // (b+ at (1.85 h, 0.4 h)), towards both; no friction, every other node
    // held. Judged against the least deep side only, the node went on
    // into the other cell.
    Strip strip(3, h, pbx::Cohesive::grain, 0, false);
    strip.view.side_length = 100 * h;
    std::vector<unsigned int> cell_dofs =
      {0, 1, 4, 5, 24, 25, 8, 9, 12, 13, 26, 27, 16, 17, 20, 21, 28, 29};
    std::vector<double> cell_vertices = {0,
                                         0,
                                         h,
                                         0,
                                         0.5 * h,
                                         -0.5 * h,
                                         h,
                                         0,
                                         2 * h,
                                         0,
                                         1.5 * h,
                                         -0.5 * h,
                                         2 * h,
                                         0,
                                         3 * h,
                                         0,
                                         2.5 * h,
                                         -0.5 * h};
    strip.view.n_cells                = 3;
    strip.view.cell_dofs              = cell_dofs.data();
    strip.view.cell_vertices          = cell_vertices.data();
    ContactSurfaces contact(laws_with(0.), strip.view);
    register_all(contact, 3);
    OneCorrection step(30, m, dt);
    free_only_a_plus(step, 30, m);
    // face 2's lower cell turned: a- (2 h, 0) to (1.3 h, -0.6 h), b- (3 h,
    // 0) to (1.3 h, 0.4 h), the apex (2.5 h, -0.5 h) to (1.8 h, -0.1 h)
    step.u[16]         = -0.7 * h;
    step.u[17]         = -0.6 * h;
    step.u[20]         = -1.7 * h;
    step.u[21]         = 0.4 * h;
    step.u[28]         = -0.7 * h;
    step.u[29]         = 0.4 * h;
    const double delta = 1e-3 * h;
    step.u[2]          = 1.35 * h;
    step.u[3]          = -0.1 * h;
    step.u[6]          = 0.85 * h; // b+ to (1.85 h, 0.4 h)
    step.u[7]          = 0.4 * h;
    step.v[2]          = delta / dt;
    step.v[3]          = -delta / dt;
    step.correct(contact);
    const double moved_x = (step.u[2] - (1.35 * h - delta)) / delta;
    const double moved_y = (-0.1 * h + delta - step.u[3]) / delta;
    // (round-off of the converged sweeps printed as 0)
    const auto shown = [](const double x) {
      return std::abs(x) < 1e-9 ? 0. : rounded(x, 9);
    };
    std::cout << "a+ of face 0 inside two cells: moved by " << shown(moved_x)
              << " x the approach into face 2's cell, " << shown(moved_y)
              << " x the approach into face 1's\n";
    check(std::abs(moved_x) < 1e-9 && std::abs(moved_y) < 1e-9,
          "inside two cells, its approach into both stopped");
  }

  {
    // A failed face whose plus side is turned about b+ (closing on b- by
    // delta within the step) by theta against its minus side: up to a
    // right angle pair b is held along the face normal; past it the face
    // frame gives no normal, and both pairs go to node-to-segment contact
    // (for good), although the mid-surface is still longer than half the
    // face (the other release rule).
    const auto closed_pairs_at = [&](const double theta, bool &released) {
      const Strip     strip(1, h, pbx::Cohesive::grain);
      ContactSurfaces contact(laws, strip.view);
      register_all(contact, 1);
      OneCorrection step(8, m, dt);
      const double  t = theta * M_PI / 180, delta = 1e-3 * h;
      // b+ = (h, -delta), a+ = b+ - h (cos t, -sin t)
      step.u[2] = h - h * std::cos(t);
      step.u[3] = -delta + h * std::sin(t);
      step.u[7] = -delta;
      step.v[3] = step.v[7] = -delta / dt;
      step.correct(contact);
      released = contact.pair_released(0, 0) && contact.pair_released(0, 1);
      return contact.statistics().closed_pairs;
    };
    bool               released_80, released_100;
    const unsigned int closed_80  = closed_pairs_at(80, released_80);
    const unsigned int closed_100 = closed_pairs_at(100, released_100);
    std::cout << "sides turned by 80 degrees: " << closed_80
              << " closed pair; by 100 degrees: " << closed_100
              << " closed pairs\n";
    check(closed_80 == 1 && !released_80,
          "turned by less than a right angle, pair b is held");
    check(closed_100 == 0 && released_100,
          "turned by more, both pairs are released to node-to-segment");
  }

  {
    // A held penetration is measured along the normal of the step. Pair a
    // of a failed face, at rest, penetrates by delta along a direction
    // turned by alpha = 10 degrees from the normal of the face at the
    // start of the step; within the step the plus side turns by 20
    // degrees about a+, so that the face normal turns by 10 degrees and
    // lines up with the penetration. The pair does not move: nothing may
    // push it out (that would be energy from nothing).
    const Strip     strip(1, h, pbx::Cohesive::grain);
    ContactSurfaces contact(laws, strip.view);
    register_all(contact, 1);
    OneCorrection step(8, m, dt);
    auto         &u = step.u, &v = step.v;
    const double  alpha = 10 * M_PI / 180, delta = 1e-3 * h;
    // a+ = (delta sin alpha, -delta cos alpha); b+ = a+ + h (cos 2 alpha,
    // sin 2 alpha), from a+ + (h, 0) at the start of the step
    u[2] = delta * std::sin(alpha);
    u[3] = -delta * std::cos(alpha);
    u[6] = u[2] + h * std::cos(2 * alpha) - h;
    u[7] = u[3] + h * std::sin(2 * alpha);
    v[6] = (h * std::cos(2 * alpha) - h) / dt;
    v[7] = h * std::sin(2 * alpha) / dt;
    const std::vector<double> before(u.begin(), u.end());
    step.correct(contact);
    bool unchanged = true;
    for (unsigned int i = 0; i < 8; ++i)
      unchanged = unchanged && u[i] == before[i];
    std::cout << "turning face: closed pairs "
              << contact.statistics().closed_pairs << ", normal loss "
              << contact.step_ledger().normal_loss << " J/m\n";
    check(unchanged && contact.statistics().closed_pairs == 0 &&
            contact.step_ledger().normal_loss == 0,
          "a held penetration is not pushed out when the face normal turns");
  }
  {
    // Among candidates equally close to a slave (at the end they share) it
    // is judged against one it projects into: a released node a+ of face 0,
    // 0.01 h behind the lower side of one face A (from (c, 0) to (c - h,
    // 0)) right at its end (c, 0), approaching it; the lower side of another
    // face B is turned to run from (c, 0) to (c - h, h), so the slave lies
    // as close to B's end as to A's but outside B's range. Judged against B
    // it would not be held at all. Once with A = face 1 (c = 2 h) and once
    // with A = face 2 (c = 3 h), so that the two come in either order.
    const auto corner = [&](const unsigned int a_face) {
      const unsigned int b_face = 3 - a_face; // the other of faces 1 and 2
      const double       c      = (a_face + 1) * h;
      const Strip        strip(3, h, pbx::Cohesive::grain, 0, false);
      ContactSurfaces    contact(laws_with(mu), strip.view);
      register_all(contact, 3);
      OneCorrection step(24, m, dt);
      free_only_a_plus(step, 24, m);
      // B's lower side: b- (dofs 8 k + 4, 5) at (c, 0), a- (8 k, 8 k + 1)
      // at (c - h, h); its reference is a- at (k h, 0), b- at ((k + 1) h, 0)
      const unsigned int k = b_face;
      step.u[8 * k + 4]    = c - (k + 1) * h;
      step.u[8 * k]        = c - h - k * h;
      step.u[8 * k + 1]    = h;
      // a+ of face 0 to (c, -0.01 h), b+ along (its own side still faces
      // down), approaching A by delta within the step
      const double delta = 1e-3 * h;
      step.u[2]          = c;
      step.u[3]          = -0.01 * h;
      step.u[6]          = c;
      step.u[7]          = -0.01 * h;
      step.v[3]          = -delta / dt;
      step.correct(contact);
      const unsigned int master =
        contact.master_of(contact.slave_of_face_node(0, 2));
      return master == contact.segment_of_face(a_face, 0) &&
             std::abs((step.u[3] + 0.01 * h) / delta - 1) < 1e-9;
    };
    const bool held_1 = corner(1), held_2 = corner(2);
    std::cout << "a+ of face 0 at the end shared with a turned side: held "
                 "against the side it projects into: "
              << (held_1 ? "yes" : "no") << ", " << (held_2 ? "yes" : "no")
              << "\n";
    check(held_1 && held_2,
          "equally close candidates: the one the slave projects into");
  }
  {
    // Held pairs at a vertex: four binder cells of a crossed square around
    // its centre V = (0, 0), A below, B right, C above, D left, and every
    // face between them failed (faces 0 A|B, 1 B|C, 2 C|D, 3 D|A, from V
    // outwards; the minus cell on the right). B and D have moved apart by
    // 0.3 h each, so that all four faces open, and A's node at V (its
    // pairs held) has entered C by 0.05 h, moving up by delta in the step;
    // every other node is held. C meets A at V only, so no node pair holds
    // them: with a vertex depth below the node's depth, A's node is held
    // against C's two failed sides at V, and C's node at V, now inside A,
    // against A's two; none against a side of the edge neighbours B and D.
    // The approach is stopped, and the kinetic energy it loses is the
    // normal loss. With a vertex depth beyond the node's depth, nothing is
    // held.
    const double a = 0.5 * h;
    // cell c, node i: dofs 6 c + 2 i, 6 c + 2 i + 1; V is node 2 of each
    std::vector<unsigned int> cell_dofs(24);
    for (unsigned int i = 0; i < 24; ++i)
      cell_dofs[i] = i;
    std::vector<double> cell_vertices = {-a, -a, a,  -a, 0, 0,  // A
                                         a,  -a, a,  a,  0, 0,  // B
                                         a,  a,  -a, a,  0, 0,  // C
                                         -a, a,  -a, -a, 0, 0}; // D
    // per face: a = V and b, the minus and the plus cell, and the nodes
    // of b in each
    const double       b_of[4][2] = {{a, -a}, {a, a}, {-a, a}, {-a, -a}};
    const unsigned int minus[4]   = {0, 1, 2, 3};
    const unsigned int plus[4]    = {1, 2, 3, 0};
    const unsigned int b_minus[4] = {1, 1, 1, 1};
    const unsigned int b_plus[4]  = {0, 0, 0, 0};
    FaceArrays         faces;
    for (unsigned int k = 0; k < 4; ++k)
      {
        const unsigned int nodes[4] = {6 * minus[k] + 4,
                                       6 * plus[k] + 4,
                                       6 * minus[k] + 2 * b_minus[k],
                                       6 * plus[k] + 2 * b_plus[k]};
        for (const unsigned int d : nodes)
          faces.face_dofs.insert(faces.face_dofs.end(), {d, d + 1});
        faces.face_tangent.insert(faces.face_tangent.end(),
                                  {b_of[k][0], b_of[k][1]});
        faces.face_weight.push_back(0.5 * std::sqrt(2.) * a);
        faces.face_vertices.insert(faces.face_vertices.end(),
                                   {0., 0., b_of[k][0], b_of[k][1]});
        faces.face_type.push_back(pbx::Cohesive::matrix);
        faces.face_cells.insert(faces.face_cells.end(),
                                {int(minus[k]), int(plus[k])});
      }
    MeshView view;
    faces.point(view);
    view.n_cells          = 4;
    view.cell_dofs        = cell_dofs.data();
    view.cell_vertices    = cell_vertices.data();
    view.first_grain_cell = 4;
    view.side_length      = 100 * h;
    view.element_size     = h;
    view.periodic         = false;
    // A's node is 0.05 h / sqrt(2) = 1.06 um deep behind C's sides.
    // faces: failed, damaged (set up with their pairs intact, with the
    // holds before failure) or damaged with failed faces only held
    enum Faces
    {
      failed,
      damaged,
      damaged_failed_only
    };
    const auto enter = [&](const double  depth,
                           double       &moved,
                           unsigned int &contacts,
                           double       &loss_ratio,
                           const Faces   state = failed) {
      ContactLaws laws  = laws_with(0.);
      laws.vertex_depth = depth;
      if (state == damaged)
        laws.damaged_separation = 0.25 * depth;
      ContactSurfaces contact(laws, view);
      if (state == failed)
        register_all(contact, 4);
      else
        for (unsigned int face = 0; face < 4; ++face)
          contact.register_damaged_face(face);
      OneCorrection step(24, m, dt);
      for (unsigned int i = 0; i < 24; ++i)
        step.inverse_mass[i] = i == 4 || i == 5 ? 1 / m : 0.;
      for (unsigned int i = 0; i < 3; ++i)
        {
          step.u[6 + 2 * i]  = 0.3 * h;  // B
          step.u[18 + 2 * i] = -0.3 * h; // D
        }
      const double delta = 1e-3 * h;
      step.u[5]          = 0.05 * h;
      step.v[5]          = delta / dt;
      step.correct(contact);
      const ContactSurfaces::Statistics stats = contact.statistics();
      moved             = (step.u[5] - (0.05 * h - delta)) / delta;
      const double lost = 0.5 * m *
                          ((delta / dt) * (delta / dt) - step.v[4] * step.v[4] -
                           step.v[5] * step.v[5]);
      contacts   = stats.closed_pairs + stats.closed_slaves;
      loss_ratio = contact.step_ledger().normal_loss / lost;
      std::cout << "A's node at V 1.06 um inside C, which meets A there only, "
                << "vertex depth " << depth * 1e6 << " um, faces "
                << (state == failed ? "failed" : "damaged")
                << (state == damaged_failed_only ? " (failed faces only held)" :
                                                   "")
                << ": moved by " << rounded(moved, 3)
                << " x the approach; node pairs in contact "
                << stats.closed_pairs << ", node-to-segment contacts "
                << stats.closed_slaves << "\n";
    };
    double       moved, loss_ratio, moved_shallow, ratio_shallow;
    unsigned int contacts, contacts_shallow;
    enter(0.5e-6, moved, contacts, loss_ratio);
    std::cout << "normal loss / kinetic energy lost " << rounded(loss_ratio, 9)
              << "\n";
    check(moved <= 1e-9 && moved > -1e-2,
          "a held pair's node inside a cell across its vertex: its approach "
          "stopped");
    check(contacts == 4,
          "each node at V held against the two failed sides of the cell "
          "across the vertex, and nothing else");
    check(std::abs(loss_ratio - 1) < 1e-9,
          "the kinetic energy lost is the normal loss");
    enter(2e-6, moved_shallow, contacts_shallow, ratio_shallow);
    check(std::abs(moved_shallow - 1) < 1e-9 && contacts_shallow == 0,
          "shallower than the vertex depth: not held");
    // The same with the four faces damaged, not failed: their pairs carry
    // the cohesive law, not contact, and with the holds before failure the
    // nodes at V are held across the vertex all the same; without, nothing
    // holds them (the node enters C by the whole approach).
    enter(0.5e-6, moved, contacts, loss_ratio, damaged);
    std::cout << "normal loss / kinetic energy lost " << rounded(loss_ratio, 9)
              << "\n";
    check(moved <= 1e-9 && moved > -1e-2 && contacts == 4 &&
            std::abs(loss_ratio - 1) < 1e-9,
          "damaged faces held across the vertex before they fail, as failed "
          "ones");
    enter(0.5e-6,
          moved_shallow,
          contacts_shallow,
          ratio_shallow,
          damaged_failed_only);
    check(std::abs(moved_shallow - 1) < 1e-9 && contacts_shallow == 0,
          "failed faces only: damaged ones not held");
  }
  return pbx_tests::exit_code();
}
