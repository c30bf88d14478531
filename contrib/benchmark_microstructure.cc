// Time the microstructure generators in a 3 mm square with a mean grain
// diameter of 150 um (SD 40 um) on the 30 um mesh: multifaceted at
// eta = 0.82 and diamonds at eta = 0.74 (the benchmark), plus the
// circle generators at their highest tested fractions. Each case runs for
// three seeds; the times include the final tuning on the mesh.
//
// Usage: benchmark_microstructure

#include <pbx/microstructure/mesh_samples.h>
#include <pbx/microstructure/microstructure.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{
  std::unique_ptr<pbx::Microstructure::Microstructure>
  make(const std::string                        &type,
       const std::map<std::string, std::string> &settings)
  {
    dealii::ParameterHandler prm;
    pbx::Microstructure::Factory::declare_parameters(prm);
    prm.enter_subsection("Microstructure");
    prm.set("Type", type);
    prm.enter_subsection(type);
    for (const auto &s : settings)
      prm.set(s.first, s.second);
    prm.leave_subsection();
    prm.leave_subsection();
    return pbx::Microstructure::Factory::create(prm, 3e-3, 3e-5);
  }
} // namespace

int
main()
{
  struct Case
  {
    std::string                        type;
    std::map<std::string, std::string> settings;
  };
  const std::vector<Case> cases = {{"multifaceted",
                                    {{"Volume fraction", "0.82"},
                                     {"Mean diameter", "1.5e-4"},
                                     {"Diameter SD", "4e-5"}}},
                                   {"diamonds",
                                    {{"Volume fraction", "0.74"},
                                     {"Mean diameter", "1.5e-4"},
                                     {"Diameter SD", "4e-5"}}},
                                   {"normal circles",
                                    {{"Volume fraction", "0.82"},
                                     {"Mean diameter", "1.5e-4"},
                                     {"Diameter SD", "4e-5"}}},
                                   {"bimodal circles",
                                    {{"Volume fraction", "0.74"}}}};

  const pbx::Microstructure::MeshSamples mesh(3e-3, 3e-5);
  std::cout << std::left << std::setw(18) << "type" << std::setw(6) << "eta"
            << std::setw(6) << "seed" << std::setw(10) << "measured"
            << "time (s)" << std::endl;
  for (const Case &c : cases)
    for (const std::string seed : {"1", "2", "3"})
      {
        auto settings    = c.settings;
        settings["Seed"] = seed;
        const auto start = std::chrono::steady_clock::now();
        const auto m     = make(c.type, settings);
        const auto stop  = std::chrono::steady_clock::now();
        std::cout << std::left << std::setw(18) << c.type << std::setw(6)
                  << settings["Volume fraction"] << std::setw(6) << seed
                  << std::setw(10) << std::setprecision(4)
                  << mesh.volume_fraction(*m) << std::setprecision(3)
                  << std::chrono::duration<double>(stop - start).count()
                  << std::endl;
      }
  return 0;
}
