#ifndef pbx_tests_simulation_helper_h
#define pbx_tests_simulation_helper_h

// Build a Simulation from parameter text (the rest at its defaults), for
// the unit tests that run the solver.

#include <pbx/solver/simulation.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <cctype>
#include <memory>
#include <string>

namespace pbx_tests
{
  struct SimulationFromText
  {
    dealii::ParameterHandler                 prm;
    std::unique_ptr<pbx::Solver::Simulation> simulation;

    explicit SimulationFromText(const std::string &text,
                                const MPI_Comm     comm = MPI_COMM_WORLD)
    {
      pbx::Solver::Simulation::declare_parameters(prm);
      prm.parse_input_from_string(text, "test");
      simulation = std::make_unique<pbx::Solver::Simulation>(prm, comm);
      simulation->setup();
    }

    pbx::Solver::Simulation *
    operator->()
    {
      return simulation.get();
    }
  };

  /**
   * Run @p s to its end time; the message of the error it stops with ("" if
   * it reaches its end), with deal.II's line breaks and indents folded: one
   * space for each run of white space.
   */
  inline std::string
  run_to_stop(SimulationFromText &s)
  {
    std::string message;
    try
      {
        s->run();
      }
    catch (const dealii::ExceptionBase &e)
      {
        message = e.what();
      }
    std::string flat;
    for (const char c : message)
      if (!std::isspace(static_cast<unsigned char>(c)))
        flat += c;
      else if (!flat.empty() && flat.back() != ' ')
        flat += ' ';
    return flat;
  }

  /**
   * Parameter text of the small two-phase specimen the solver tests share:
   * a 0.6 mm square on the 30 um mesh (20 x 20 crossed squares, 1600
   * triangles) with two circular grains (grain fraction 0.32 on the mesh).
   */
  inline std::string
  two_grain_specimen()
  {
    return "subsection Geometry\n set Side length = 0.6e-3\n"
           " set Element size = 30e-6\nend\n"
           "subsection Microstructure\n set Type = circles\n"
           " subsection circles\n"
           "  set Grains = 0.2e-3, 0.2e-3, 0.15e-3; 0.42e-3, 0.4e-3, 0.12e-3\n"
           " end\nend\n";
  }

  /** Parameter text of a small all-grain block, 0.3 mm on the 30 um mesh
   * (400 triangles), run to @p end_time (s): for tests of what a run
   * writes. */
  inline std::string
  small_block(const std::string &end_time)
  {
    return "subsection Geometry\n set Side length = 0.3e-3\n"
           " set Element size = 30e-6\nend\n"
           "subsection Microstructure\n set Type = uniform\nend\n"
           "subsection Time\n set End time = " +
           end_time + "\nend\n";
  }

  /** Contact on, with friction coefficient @p mu on all interface types. */
  inline std::string
  contact_with_friction(const std::string &mu)
  {
    std::string text = "subsection Contact\n set Enabled = true\n";
    for (const std::string type : {"Grain", "Matrix", "Interface"})
      text += " subsection " + type + "\n  set Friction coefficient = " + mu +
              "\n end\n";
    return text + "end\n";
  }
} // namespace pbx_tests

#endif
