// The face loop's two paths give the same numbers to the bit
// (CohesiveForces::add_forces()): the forces of faces whose pairs are both
// on the elastic branch of the law are computed side by side in blocks
// (SIMD lanes) and added from there, every other face is evaluated on its
// own. Here 333 faces (five full blocks and a partial one) of the three
// interface types share the nodes of a pool of 180, so that every entry of
// f receives forces from several faces, and are driven through ten
// evaluations of a growing random displacement: undamaged and damaged
// faces on the elastic branch, faces that soften, fail, cross Delta_n = 0
// damaged, collapse (short faces) or turn over. One copy of the faces goes
// through the blocks (which add faces whose pairs are on the elastic branch
// and, in blocks with a damaged pair, faces whose pairs soften), the other
// face by face; after every evaluation the
// forces (added to nonzero forces), the states, the new failures and the
// energies must be the same to the bit. The test fails when the blocks
// take a face the general path must evaluate: a short face (its moment is
// watched), a pair that fails, a damaged pair that crosses
// Delta_n = 0 or has an excess traction left to work off. The same again
// with failed pairs held in compression (hold_failed_pairs(), contact on):
// held failed pairs go through the blocks too (T_n = K0 min(Delta_n, 0)),
// unless they cross Delta_n = 0, have an excess left or are being released
// (release_pair(), here every third failed pair after each evaluation).

#include <pbx/cohesive/cohesive_forces.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

#include "../tests.h"

using namespace pbx::Cohesive;
using pbx_tests::check;

namespace
{
  /** A uniform double in [0, 1) from 53 bits of a 64-bit LCG (the same
   * sequence on every platform). */
  struct Random
  {
    std::uint64_t state = 0x2545F4914F6CDD1DULL;

    double
    operator()()
    {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return (state >> 11) * 0x1.0p-53;
    }
  };
} // namespace

/** The faces driven through ten evaluations by the blocks and face by face;
 * with @p hold, failed pairs are held in compression and some released. */
void
run(const CohesiveLaws &laws, const bool hold)
{
  std::cout << (hold ? "failed pairs held in compression:" :
                       "failed pairs carry nothing:")
            << std::endl;

  constexpr unsigned int n_nodes = 180, n_faces = 333;
  constexpr double       h = 30e-6; // face length (m)
  Random                 random;

  // Faces of four distinct pool nodes each, with a reference tangent of
  // length h in a random direction; and five faces of four nodes of their
  // own, which the displacement shortens along their length (short faces),
  // among them the first and last face of a block and the last face.
  const std::vector<unsigned int> shortened = {17, 63, 64, 200, 332};
  unsigned int                    n_dofs    = 2 * n_nodes;
  pbx::Mesh::FlatMesh             mesh;
  mesh.n_faces = n_faces;
  for (unsigned int k = 0; k < n_faces; ++k)
    {
      unsigned int node[4];
      const bool   own = std::count(shortened.begin(), shortened.end(), k);
      for (unsigned int i = 0; i < 4; ++i)
        if (own)
          {
            mesh.face_dofs.push_back(n_dofs++);
            mesh.face_dofs.push_back(n_dofs++);
          }
        else
          {
            bool repeated = true;
            while (repeated)
              {
                node[i]  = static_cast<unsigned int>(random() * n_nodes);
                repeated = false;
                for (unsigned int j = 0; j < i; ++j)
                  repeated = repeated || node[j] == node[i];
              }
            mesh.face_dofs.push_back(2 * node[i]);
            mesh.face_dofs.push_back(2 * node[i] + 1);
          }
      const double angle = 2 * M_PI * random();
      mesh.face_tangent.push_back(h * std::cos(angle));
      mesh.face_tangent.push_back(h * std::sin(angle));
      mesh.face_weight.push_back(0.5 * h);
      mesh.face_type.push_back(static_cast<unsigned char>(k % 3));
      mesh.face_vertices.insert(mesh.face_vertices.end(), {0., 0., h, 0.});
    }

  // The amplitude of each node's displacement: most nodes move by less than
  // the elastic range (eta0 Delta_c is 4.6-10 nm), some soften their faces,
  // a few fail them, and a few move by a face length.
  std::vector<double> amplitude(n_dofs);
  for (unsigned int n = 0; n < n_nodes; ++n)
    {
      const double r   = random();
      const double a   = r < 0.75 ? 2e-9 :
                         r < 0.87 ? 2e-7 :
                         r < 0.95 ? 1e-5 :
                                    6e-5;
      amplitude[2 * n] = amplitude[2 * n + 1] = a;
    }

  CohesiveForces blocks, single;
  blocks.initialize(mesh, laws);
  single.initialize(mesh, laws);
  if (hold)
    {
      blocks.hold_failed_pairs();
      single.hold_failed_pairs();
    }
  unsigned int        n_failures = 0, n_released = 0;
  std::vector<double> u(n_dofs), direction(n_dofs);
  for (double &d : direction)
    d = 2 * random() - 1;

  bool         same        = true;
  unsigned int n_undamaged = 0, n_damaged = 0, n_crossing = 0, n_short = 0;
  for (unsigned int call = 1; call <= 10; ++call)
    {
      // A growing displacement with a random part that changes its sign,
      // so that damaged pairs cross Delta_n = 0.
      for (unsigned int i = 0; i < u.size(); ++i)
        u[i] =
          amplitude[i] * (0.1 * call * direction[i] + 0.3 * (2 * random() - 1));
      // The shortened faces: a+ = a-, b+ = b- plus 1 nm along the normal,
      // and b- moved by -0.06 call T (under half the length from call 9).
      for (const unsigned int k : shortened)
        {
          const unsigned int *d  = &mesh.face_dofs[8 * k];
          const double       *T  = &mesh.face_tangent[2 * k];
          const double        nx = -T[1] / h, ny = T[0] / h;
          u[d[0]] = u[d[1]] = u[d[2]] = u[d[3]] = 0;
          u[d[4]]                               = -0.06 * call * T[0];
          u[d[5]]                               = -0.06 * call * T[1];
          u[d[6]]                               = u[d[4]] + 1e-9 * nx;
          u[d[7]]                               = u[d[5]] + 1e-9 * ny;
        }
      std::vector<double> f_blocks(u.size()), f_single(u.size());
      for (unsigned int i = 0; i < u.size(); ++i)
        f_blocks[i] = f_single[i] = 100 * (random() - 0.5);

      const auto eb =
        blocks.add_forces<true>(mesh, laws, u.data(), f_blocks.data());
      const auto es =
        single.add_forces<true, true>(mesh, laws, u.data(), f_single.data());

      for (unsigned int i = 0; i < u.size(); ++i)
        same = same && pbx_tests::same_bits(f_blocks[i], f_single[i]);
      for (unsigned int i = 0; i < 2 * n_faces; ++i)
        same =
          same && pbx_tests::same_bits(blocks.states()[i], single.states()[i]);
      same = same && blocks.new_failures() == single.new_failures() &&
             pbx_tests::same_bits(eb.recoverable, es.recoverable) &&
             pbx_tests::same_bits(eb.released, es.released) &&
             pbx_tests::same_bits(eb.crossing_loss, es.crossing_loss) &&
             blocks.stiffest_moment() == single.stiffest_moment() &&
             blocks.count_turned_over() == single.count_turned_over();

      for (unsigned int k = 0; k < n_faces; ++k)
        {
          const double eta0 = laws.law(mesh.face_type[k]).parameters().eta0;
          const double s0   = blocks.states()[2 * k],
                       s1   = blocks.states()[2 * k + 1];
          if (blocks.face_failed(k))
            continue;
          if (s0 <= eta0 && s1 <= eta0)
            ++n_undamaged;
          else
            ++n_damaged;
        }
      // every third pair that failed so far released, in both copies
      if (hold)
        for (const auto &[k, pair] : blocks.new_failures())
          if (n_failures++ % 3 == 0)
            {
              blocks.release_pair(k, pair);
              single.release_pair(k, pair);
              ++n_released;
            }
      n_crossing += eb.crossing_loss != 0.;
      n_short += blocks.stiffest_moment().first != CohesiveForces::invalid_face;
      std::cout << "evaluation " << call << ": faces failed "
                << blocks.count_failed(mesh)[0] + blocks.count_failed(mesh)[1] +
                     blocks.count_failed(mesh)[2]
                << ", turned over " << blocks.count_turned_over()
                << ", new pair failures " << blocks.new_failures().size()
                << std::endl;
    }
  std::cout << "face evaluations: " << n_undamaged << " undamaged, "
            << n_damaged
            << " damaged; evaluations with a crossing: " << n_crossing;
  if (hold)
    std::cout << "; pairs released: " << n_released;
  std::cout << std::endl;
  check(same,
        "blocks and face by face: the same forces, states, failures and "
        "energies to the bit, in all 10 evaluations");
  check(n_undamaged > 0 && n_damaged > 0 && n_crossing > 0 && n_short > 0 &&
          blocks.count_turned_over() > 0 && (!hold || n_released > 0),
        "the faces were undamaged, damaged, crossing, short and turned over");
}

int
main()
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  const CohesiveLaws laws(prm);
  run(laws, false);
  run(laws, true);
  return pbx_tests::exit_code();
}
