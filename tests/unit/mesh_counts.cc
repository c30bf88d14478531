// The crossed-triangle mesh and its cohesive network: counts of cells, faces
// per orientation and periodic pairs; the phase of every triangle from its
// centroid and the interface type of every face from its two sides; the two
// nodes of every node pair at the same reference point.

#include <pbx/microstructure/circles.h>

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;

namespace
{
  void
  check_mesh(const bool confined)
  {
    const unsigned int n = 8;
    const double       L = 1e-3, h = L / n;
    const std::string  grains =
      "0.5e-3, 0.5e-3, 0.3e-3; 0.05e-3, 0.1e-3, 0.2e-3";
    pbx_tests::SimulationFromText s(
      "subsection Geometry\n set Side length = 1e-3\n set Element size = " +
      std::to_string(h) +
      "\nend\nsubsection Microstructure\n set Type = circles\n"
      " subsection circles\n  set Grains = " +
      grains +
      "\n  set Wrap in x = true\n end\nend\n"
      "subsection Loading\n set Lateral sides = " +
      std::string(confined ? "confined" : "unconfined") +
      "\nend\nsubsection Output\n set Test mode = true\nend\n");
    const auto &mesh = s->flat_mesh();
    std::cout << (confined ? "confined" : "unconfined") << ": " << mesh.n_cells
              << " cells, " << mesh.n_faces << " faces, "
              << mesh.n_periodic_faces << " periodic\n";
    check(mesh.n_cells == 4 * n * n, "4 n^2 triangles");

    // Orientation of every face by its reference tangent.
    unsigned int horizontal = 0, vertical = 0, plus45 = 0, minus45 = 0;
    for (unsigned int k = 0; k < mesh.n_faces; ++k)
      {
        const double tx = mesh.face_tangent[2 * k],
                     ty = mesh.face_tangent[2 * k + 1];
        if (std::abs(ty) < 1e-12 * L)
          ++horizontal;
        else if (std::abs(tx) < 1e-12 * L)
          ++vertical;
        else if (tx * ty > 0)
          ++plus45;
        else
          ++minus45;
      }
    std::cout << "  0 deg " << horizontal << ", 90 deg " << vertical
              << ", +45 deg " << plus45 << ", -45 deg " << minus45 << "\n";
    check(horizontal == n * (n - 1), "horizontal faces n(n-1)");
    check(vertical == n * (n - 1) + (confined ? n : 0),
          "vertical faces n(n-1) (+ n periodic)");
    check(plus45 == 2 * n * n && minus45 == 2 * n * n,
          "diagonal faces 2 n^2 each");
    check(mesh.n_periodic_faces == (confined ? n : 0), "periodic pairs");
    check(mesh.top_dofs.size() == 2 * n && mesh.fixed_dofs.size() == 4 * n,
          "loaded nodes: 2n on top (y), 2n on the bottom (x and y)");

    // Phases: cell centroid inside a grain (wrapping in x) <=> grain.
    const pbx::Microstructure::Circles
                 circles(pbx::Microstructure::Circles::parse(grains), L, true);
    unsigned int wrong_phase = 0, n_grain = 0;
    for (unsigned int c = 0; c < mesh.n_cells; ++c)
      {
        const double *X  = &mesh.cell_vertices[6 * c];
        const double  cx = (X[0] + X[2] + X[4]) / 3,
                     cy  = (X[1] + X[3] + X[5]) / 3;
        const bool grain = c >= mesh.phase_begin[1];
        n_grain += grain;
        wrong_phase +=
          (grain != (circles.phase_at(cx, cy) == pbx::Microstructure::grain));
      }
    std::cout << "  grain cells " << n_grain << "\n";
    check(wrong_phase == 0 && n_grain > 0 && n_grain < mesh.n_cells,
          "phase of every triangle from its centroid");

    // Interface types from the two sides; node pairs coincide.
    unsigned int wrong_type = 0, mismatched = 0, count[3] = {0, 0, 0};
    for (unsigned int k = 0; k < mesh.n_faces; ++k)
      {
        const int a = mesh.face_cells[2 * k], b = mesh.face_cells[2 * k + 1];
        const unsigned int pa = a >= int(mesh.phase_begin[1]),
                           pb = b >= int(mesh.phase_begin[1]);
        wrong_type +=
          (mesh.face_type[k] != pbx::Cohesive::interface_type(pa, pb));
        ++count[mesh.face_type[k]];
        for (unsigned int pair = 0; pair < 2; ++pair)
          {
            // the node's reference position on each side, from its cell
            const unsigned int dm = mesh.face_dofs[8 * k + 4 * pair],
                               dp = mesh.face_dofs[8 * k + 4 * pair + 2];
            double xm[2] = {0, 0}, xp[2] = {0, 0};
            for (unsigned int v = 0; v < 3; ++v)
              {
                if (mesh.cell_dofs[6 * a + 2 * v] == dm)
                  xm[0] = mesh.cell_vertices[6 * a + 2 * v],
                  xm[1] = mesh.cell_vertices[6 * a + 2 * v + 1];
                if (mesh.cell_dofs[6 * b + 2 * v] == dp)
                  xp[0] = mesh.cell_vertices[6 * b + 2 * v],
                  xp[1] = mesh.cell_vertices[6 * b + 2 * v + 1];
              }
            double dx = std::abs(xm[0] - xp[0]);
            if (confined && std::abs(dx - L) < 1e-9 * L)
              dx = 0;
            mismatched += (dx > 1e-9 * L || std::abs(xm[1] - xp[1]) > 1e-9 * L);
          }
      }
    std::cout << "  grain " << count[0] << ", matrix " << count[1]
              << ", interface " << count[2] << "\n";
    check(wrong_type == 0, "interface type of every face from its two sides");
    check(mismatched == 0,
          "node pairs coincide in the reference configuration");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check_mesh(true);
  check_mesh(false);
  return pbx_tests::exit_code();
}
