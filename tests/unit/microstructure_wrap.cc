// "Wrap in x": with it, grains crossing x = 0 continue at x = L (the same
// grain label on both sides, in the same rows); without it no grain reaches
// both sides. The volume fraction is reached either way.

#include <set>

#include "microstructure_tools.h"

int
main()
{
  using namespace pbx_tests;
  const double          L = 3e-3, h = 3e-5;
  const ms::MeshSamples mesh(L, h);
  const unsigned int    n = mesh.n_squares_per_side();
  for (const std::string type : {"normal circles", "diamonds", "multifaceted"})
    for (const bool wrap : {false, true})
      {
        const auto m =
          make_microstructure(type,
                              {{"Wrap in x", wrap ? "true" : "false"},
                               {"Volume fraction", "0.69"}},
                              L);
        // Labels in the left and the right column of triangles, and the
        // rows where the same label sits on both sides.
        unsigned int  matching_rows = 0, rows_with_grain = 0;
        std::set<int> left, right;
        for (unsigned int j = 0; j < n; ++j)
          {
            const double y  = (j + 0.5) * h;
            const int    gl = m->grain_at(h / 6, y);
            const int    gr = m->grain_at(L - h / 6, y);
            if (gl >= 0)
              left.insert(gl);
            if (gr >= 0)
              right.insert(gr);
            if (gl >= 0 || gr >= 0)
              ++rows_with_grain;
            if (gl >= 0 && gl == gr)
              ++matching_rows;
          }
        unsigned int shared = 0;
        for (const int g : left)
          shared += right.count(g);
        std::cout << type << (wrap ? ", wrapped:" : ", not wrapped:")
                  << std::endl;
        if (wrap)
          {
            check(shared >= 5, "  grains continue across the sides");
            check(matching_rows > 0.5 * rows_with_grain,
                  "  grain at x = 0 continues at x = L in most rows");
          }
        else
          check(shared == 0, "  no grain on both sides");
        check(std::abs(mesh.volume_fraction(*m) - 0.69) <= 0.01,
              "  volume fraction");
      }
  return exit_code();
}
