#ifndef pbx_tests_simulation_helper_h
#define pbx_tests_simulation_helper_h

// Build a Simulation from parameter text (the rest at its defaults), for
// the unit tests that run the solver.

#include <pbx/solver/simulation.h>

#include <deal.II/base/mpi.h>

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
} // namespace pbx_tests

#endif
