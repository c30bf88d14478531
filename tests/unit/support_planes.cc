// Solver: the support planes. A free node that a step carries through the
// anvil (y = 0) or the impactor face (y = L + u_top) is stopped there. The
// check skips the nodes that cannot have reached a plane since the last
// check of all of them. Against a second set of planes that checks every
// node in every pass, the two must agree to the bit (displacements,
// velocities, impulses, losses) in every pass, in two scenes:
// * 1200 nodes at random speeds (one in 50 twenty times faster), kicked to
//   new velocities every 40 steps, at rest for 1000 steps while the
//   impactor comes down, three of them corrected after each check, before
//   each kick by up to four times the band;
// * nodes at rest in the lower 70 % of the specimen and the impactor coming
//   down on them through the empty upper part: only the motion of the
//   plane can tell that the nodes must be checked again.
// Most checks must be skipped, and no node may end beyond a plane.
//
// Then nodes pressed up against the impactor while it accelerates upwards
// (a pull's ramp), in central-difference steps: each step the plane holds
// them back at its face, and they ride on it. The holds must book no loss
// (below 1e-9 of the impactor's work): the node's velocities and the
// plane's over the same two steps. With the plane's work booked at its
// velocity over this step alone, each hold would book a gain of
// J (V^{n+1/2} - V^{n-1/2}) / 2 (J < 0).

#include <pbx/solver/support_planes.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../tests.h"

using pbx::Solver::SupportPlanes;
using pbx_tests::check;

namespace
{
  // A random number in [0, 1) from the generator's integers (the same on
  // every standard library).
  double
  uniform(std::mt19937 &random)
  {
    return random() / 4294967296.;
  }

  // n_cells cells of three nodes each, dof i at the reference coordinate
  // coordinate(i), of random masses of 1-2 mg/m
  template <typename Coordinate>
  pbx::Mesh::FlatMesh
  cells(const unsigned int n_cells,
        std::mt19937      &random,
        const Coordinate  &coordinate)
  {
    const unsigned int  n_dofs = 6 * n_cells;
    pbx::Mesh::FlatMesh mesh;
    mesh.n_cells = n_cells;
    mesh.mass.reinit(n_dofs);
    mesh.inverse_mass.resize(n_dofs);
    for (unsigned int i = 0; i < n_dofs; ++i)
      {
        mesh.cell_dofs.push_back(i);
        mesh.cell_vertices.push_back(coordinate(i));
        mesh.mass.local_element(i) = 1e-6 * (1 + uniform(random));
        mesh.inverse_mass[i]       = 1 / mesh.mass.local_element(i);
      }
    return mesh;
  }

  struct Scene
  {
    std::string  name;
    double       top_speed; // m/s, down
    double       height;    // of the nodes, fraction of L
    bool         moving;    // random velocities, kicks and corrections
    unsigned int n_steps;
  };

  void
  run(const Scene &scene)
  {
    const double       L = 1e-3, band = 50e-6, dt = 1e-9;
    const unsigned int n_cells = 400, n_dofs = 6 * n_cells;
    std::mt19937       random(7);

    const pbx::Mesh::FlatMesh mesh =
      cells(n_cells, random, [&](const unsigned int i) {
        return L * (i % 2 ? scene.height : 1.) * uniform(random);
      });
    std::vector<double> u(n_dofs, 0.), v(n_dofs, 0.), f(n_dofs, 0.);
    std::vector<double> u_ref, v_ref;
    // every node checked every time: a reach with no room left
    const double  everything = std::numeric_limits<double>::infinity();
    SupportPlanes planes, reference;
    planes.initialize(mesh, L, band);
    reference.initialize(mesh, L, band);

    unsigned int mismatches = 0, held = 0, beyond = 0;
    double       loss = 0, loss_ref = 0, anvil = 0, anvil_ref = 0;
    double       work = 0, work_ref = 0;
    // Both planes after a motion of the nodes by at most reach; returns
    // the impactor's impulse, counts the passes that differ.
    const auto hold =
      [&](const double u_top_old, const double u_top, const double reach) {
        u_ref = u, v_ref = v;
        const double impulse     = planes.hold(u.data(),
                                           v.data(),
                                           f.data(),
                                           dt,
                                           u_top_old,
                                           u_top,
                                           -scene.top_speed,
                                           work,
                                           loss,
                                           anvil,
                                           reach);
        const double impulse_ref = reference.hold(u_ref.data(),
                                                  v_ref.data(),
                                                  f.data(),
                                                  dt,
                                                  u_top_old,
                                                  u_top,
                                                  -scene.top_speed,
                                                  work_ref,
                                                  loss_ref,
                                                  anvil_ref,
                                                  everything);
        if (u != u_ref || v != v_ref || impulse != impulse_ref ||
            loss != loss_ref || anvil != anvil_ref || work != work_ref)
          ++mismatches;
        return impulse;
      };
    for (unsigned int step = 0; step < scene.n_steps; ++step)
      {
        // kicks: new velocities up to 20 m/s, one node in 50 up to 400 m/s;
        // at rest from step 1000 to 2000
        if (scene.moving && step % 40 == 0)
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              const double speed = uniform(random) < 0.02 ? 400. : 20.;
              v[i]               = (step >= 1000 && step < 2000) ?
                                     0. :
                                     speed * (2 * uniform(random) - 1);
            }
        const double u_top_old = -scene.top_speed * dt * step,
                     u_top     = u_top_old - scene.top_speed * dt;
        double fastest         = 0;
        for (unsigned int i = 0; i < n_dofs; ++i)
          {
            u[i] += dt * v[i];
            fastest = std::max(fastest, std::abs(v[i]));
          }
        const double anvil_before = anvil;
        double       impulse      = hold(u_top_old, u_top, dt * fastest);

        // a correction of three nodes, in the step before each kick (which
        // sets new velocities) by up to 200 um
        double reach = 0;
        for (unsigned int c = 0; scene.moving && c < 3; ++c)
          {
            const unsigned int node = random() % (3 * n_cells);
            const double       dv =
              (step % 40 == 39 ? 2e5 : 5.) * (2 * uniform(random) - 1);
            v[2 * node + 1] += dv;
            u[2 * node + 1] += dt * dv;
            reach = std::max(reach, dt * std::abs(dv));
          }
        impulse += hold(u_top_old, u_top, reach);
        held += impulse != 0 || anvil != anvil_before;
        for (unsigned int c = 0; c < 3 * n_cells; ++c)
          {
            const double y = mesh.cell_vertices[2 * c + 1] + u[2 * c + 1];
            beyond += y < -1e-15 || y > L + u_top + 1e-15;
          }
      }
    std::cout << scene.name << ", " << scene.n_steps << " steps:\n";
    check(held > scene.n_steps / 40, "  the planes held nodes");
    check(mismatches == 0,
          "  the same as checking every node every time",
          std::to_string(mismatches) + " passes differ");
    check(planes.full_checks() < scene.n_steps / 10,
          "  most checks skipped",
          std::to_string(planes.full_checks()) + " full checks");
    check(reference.full_checks() == 2 * scene.n_steps,
          "  the reference checks all");
    check(beyond == 0, "  no node beyond a plane");
  }

  void
  riding()
  {
    const double       L = 1e-3, band = 50e-6, dt = 1e-9, a = 2e7; // m/s^2
    const unsigned int n_cells = 20, n_dofs = 6 * n_cells, n_steps = 500;
    std::mt19937       random(11);
    // y on the impactor's face, x anywhere
    const pbx::Mesh::FlatMesh mesh =
      cells(n_cells, random, [&](const unsigned int i) {
        return i % 2 ? L : L * uniform(random);
      });
    // upward forces above m a: the nodes press on the face
    std::vector<double> u(n_dofs, 0.), v(n_dofs, 0.), f(n_dofs, 0.);
    for (unsigned int i = 1; i < n_dofs; i += 2)
      f[i] = 3 * a * mesh.mass.local_element(i) * (1 + uniform(random));
    SupportPlanes planes;
    planes.initialize(mesh, L, band);
    const auto top  = [a](const double t) { return 0.5 * a * t * t; };
    double     work = 0, loss = 0, anvil = 0, impulse = 0, v_top_before = 0;
    for (unsigned int step = 0; step < n_steps; ++step)
      {
        // the scheme's predictor over a step (f constant), then the holds
        double fastest = 0;
        for (unsigned int i = 0; i < n_dofs; ++i)
          {
            v[i] += dt * f[i] * mesh.inverse_mass[i];
            u[i] += dt * v[i];
            fastest = std::max(fastest, std::abs(v[i]));
          }
        const double u_top_old = top(dt * step), u_top = top(dt * (step + 1));
        impulse += planes.hold(u.data(),
                               v.data(),
                               f.data(),
                               dt,
                               u_top_old,
                               u_top,
                               v_top_before,
                               work,
                               loss,
                               anvil,
                               dt * fastest);
        v_top_before = (u_top - u_top_old) / dt;
      }
    std::cout << "nodes riding on the accelerating impactor, " << n_steps
              << " steps:\n";
    check(impulse < 0 && work < 0 && anvil == 0, "  the impactor held them");
    check(std::abs(loss) <= 1e-9 * std::abs(work),
          "  the holds book no loss",
          "loss " + std::to_string(loss / std::abs(work)) +
            " of the impactor's work");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  run({"random motion and corrections", 100., 1., true, 4000});
  run({"the impactor closing a gap", 100., 0.7, false, 4000});
  riding();
  return pbx_tests::exit_code();
}
