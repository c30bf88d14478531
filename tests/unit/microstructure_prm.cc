// Every snippet in prm/microstructure/ parses, builds its microstructure,
// and reaches the volume fraction in its name ("..._eta_<value>.prm") on
// the 30 um mesh of the 3 mm square. Run from the top of the source tree,
// as the image paths in the snippets are relative to it.

#include <pbx/microstructure/statistics.h>

#include <algorithm>
#include <filesystem>

#include "microstructure_tools.h"

int
main()
{
  using namespace pbx_tests;
  std::string source = __FILE__;
  source             = source.substr(0, source.rfind("/tests/unit/"));
  std::filesystem::current_path(source);

  std::vector<std::string> files;
  for (const auto &entry :
       std::filesystem::directory_iterator("prm/microstructure"))
    if (entry.path().extension() == ".prm")
      files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  check(files.size() == 11, "eleven snippets");

  for (const auto &file : files)
    {
      dealii::ParameterHandler prm;
      ms::Factory::declare_parameters(prm);
      prm.parse_input("prm/microstructure/" + file);
      const auto   m   = ms::Factory::create(prm, 3e-3, 3e-5);
      const auto   s   = ms::measure_statistics(*m, 3e-3, 3e-5);
      const auto   at  = file.find("_eta_");
      const double eta = std::stod(file.substr(at + 5));
      check(std::abs(s.volume_fraction - eta) <= 0.01,
            file + ": volume fraction on the mesh",
            std::to_string(s.volume_fraction));
      check(s.grain_count > 50, file + ": many grains");
    }
  return exit_code();
}
