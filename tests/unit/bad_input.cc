// Bad input stops before anything is computed, with a message that names
// the entry: an unknown entry (a misspelt name), a negative element size, an
// element size above half the side (with a size that would do), an unknown
// bulk law, a time step above the stable bound (refused with the bound), a
// phase's law refusing its moduli (the phase named), an initial temperature
// at the binder's WLF limit, an output folder that is a file or lies inside
// one, a step so small that the run would take days (Time/Maximum steps;
// with an auto step, what sets the step), a zero element size or specific
// heat (that entry named, not its neighbour), a hot-spot threshold given
// twice, and a conductivity so large
// that conduction's sub-steps would take days (the same limit). Each error
// is caught and its message checked, so a crash or a run that goes ahead
// fails the test. On two processes every process must refuse alike: one
// that went on would wait for the other in the set-up and the test would
// hang.

#include <pbx/base/parameter_file.h>

#include <exception>
#include <fstream>
#include <string>

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;

namespace
{
  /** The error building and setting up a scene from @p text, flattened to
   * one line, or "" if there was none. */
  std::string
  error_of(const std::string &text)
  {
    try
      {
        pbx_tests::SimulationFromText s(text);
      }
    catch (const std::exception &e)
      {
        // one line (deal.II wraps long messages)
        return pbx::collapse_white_space(e.what());
      }
    return "";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    std::cout.setstate(std::ios::failbit); // rank 0 prints
  struct Case
  {
    std::string              name, text;
    std::vector<std::string> expected; // in the message
  };
  const Case cases[] = {
    {"unknown entry",
     "subsection Geometry\n set Side lenght = 3e-3\nend\n",
     {"Side lenght"}},
    {"negative element size",
     "subsection Geometry\n set Element size = -30e-6\nend\n",
     {"Element size", "-30e-6"}},
    {"an element size above half the side length",
     "subsection Geometry\n set Element size = 1e-2\nend\n",
     {"Side length / Element size = 0.3", "for example Element size = 0.0015"}},
    {"unknown bulk law",
     "subsection Grain\n set Bulk law = linear elastic\nend\n",
     {"Bulk law", "linear elastic"}},
    {"time step above the stable bound",
     "subsection Geometry\n set Side length = 0.3e-3\n"
     " set Element size = 30e-6\nend\n"
     "subsection Microstructure\n set Type = uniform\nend\n"
     "subsection Time\n set Time step = 2e-9\nend\n"
     "subsection Output\n set Test mode = true\nend\n",
     {"Time/Time step = 2e-09 s exceeds the stable step", "6.64892e-10 s"}},
    {"a grain law that refuses its moduli",
     "subsection Grain\n subsection saint venant-kirchhoff\n"
     "  set Young's modulus = 0\n end\nend\n",
     {"Grain", "saint venant-kirchhoff", "E > 0"}},
    {"an initial temperature below the binder's WLF limit",
     "subsection Loading\n set Initial temperature = 150\nend\n",
     {"Loading/Initial temperature = 150 K", "WLF limit", "182 K"}},
    {"an output folder that is a file",
     "subsection Output\n set Directory = a_file\nend\n",
     {"Output/Directory = a_file", "not a folder"}},
    {"an output folder inside a file",
     "subsection Output\n set Directory = a_file/results\nend\n",
     {"Output/Directory = a_file/results", "a_file> is not a folder"}},
    {"a time step that would take days",
     "subsection Geometry\n set Side length = 0.3e-3\n"
     " set Element size = 30e-6\nend\n"
     "subsection Microstructure\n set Type = uniform\nend\n"
     "subsection Time\n set Time step = 1e-15\nend\n"
     "subsection Output\n set Test mode = true\nend\n",
     {"takes about 4e+09 steps", "Time/Maximum steps = 1e+07"}},
    {"an element size of 0",
     "subsection Geometry\n set Element size = 0\nend\n",
     {"Geometry/Element size must be > 0"}},
    {"a specific heat of 0",
     "subsection Binder\n set Specific heat = 0\nend\n",
     {"Binder/Specific heat must be positive"}},
    {"an auto step that would take days (a stiff cohesive law)",
     "subsection Geometry\n set Side length = 0.3e-3\n"
     " set Element size = 30e-6\nend\n"
     "subsection Microstructure\n set Type = uniform\nend\n"
     "subsection Cohesive law\n subsection Grain\n"
     "  set Critical normal separation = 1e30\n end\nend\n"
     "subsection Output\n set Test mode = true\nend\n",
     {"Time/End time = 4e-06 s takes about",
      "more than Time/Maximum steps = 1e+07",
      "The step is the stable one of this mesh",
      "cohesive laws' stiffness"}},
    {"a hot-spot threshold given twice",
     "subsection Heat\n set Hot spot thresholds = 400, 500, 400\nend\n",
     {"Heat/Hot spot thresholds = 400, 500, 400", "given twice"}},
    {"a conductivity so large that conduction would never end",
     "subsection Geometry\n set Side length = 0.3e-3\n"
     " set Element size = 30e-6\nend\n"
     "subsection Microstructure\n set Type = uniform\nend\n"
     "subsection Heat\n set Grain conductivity = 1e30\nend\n"
     "subsection Output\n set Test mode = true\nend\n",
     {"Heat: conduction is stable only in sub-steps of",
      "0.14 and 1e+30 W/(m K)",
      "more than Time/Maximum steps = 1e+07"}}};
  std::ofstream("a_file") << "not a folder\n";
  for (const Case &c : cases)
    {
      const std::string message = error_of(c.text);
      bool              named   = !message.empty();
      for (const std::string &part : c.expected)
        named = named && message.find(part) != std::string::npos;
      check(named, c.name + ": refused, the message names it", message);
    }
  return pbx_tests::exit_code();
}
