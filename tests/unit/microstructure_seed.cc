// The same seed gives the same microstructure; another seed another one.

#include "microstructure_tools.h"

int
main()
{
  using namespace pbx_tests;
  const double          L = 3e-3;
  const ms::MeshSamples mesh(L, 3e-5);
  for (const std::string type :
       {"normal circles", "bimodal circles", "diamonds", "multifaceted"})
    {
      const auto  a       = make_microstructure(type, {{"Seed", "5"}}, L);
      const auto  b       = make_microstructure(type, {{"Seed", "5"}}, L);
      const auto  c       = make_microstructure(type, {{"Seed", "6"}}, L);
      std::size_t same_ab = 0, same_ac = 0;
      for (const auto &p : mesh.points())
        {
          const int ga = a->grain_at(p[0], p[1]);
          same_ab += (ga == b->grain_at(p[0], p[1]));
          same_ac += (a->phase_at(p[0], p[1]) == c->phase_at(p[0], p[1]));
        }
      std::cout << type << ":" << std::endl;
      check(same_ab == mesh.size(), "  same seed, same grains everywhere");
      check(same_ac < 0.9 * mesh.size(),
            "  other seed, phases differ at many triangles");
    }
  return exit_code();
}
