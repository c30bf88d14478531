#ifndef pbx_postprocess_postprocessor_h
#define pbx_postprocess_postprocessor_h

#include <pbx/base/registry.h>
#include <pbx/postprocess/curve_analysis.h>
#include <pbx/solver/energy_ledger.h>

#include <deal.II/base/mpi.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pbx
{
  namespace Solver
  {
    class Simulation;
  }

  namespace Postprocess
  {
    /** One row of the run's history: the nominal state and the ledger. */
    struct HistoryRow
    {
      HistoryPoint     point;
      Solver::Energies energies;
    };

    /** How a run ended, for the postprocessors that report it. */
    struct RunEnd
    {
      double      wall_time   = 0; //!< s
      bool        interrupted = false;
      std::string stop_reason; //!< why the time loop failed; "" if it did not
    };

    /**
     * What a run writes, one kind of output per class. Simulation::run()
     * calls every selected postprocessor (Output/Postprocessors), in the
     * order of their names, on every process (their calls may be
     * collective), at four events: before the first step (the output folder
     * exists), at each history row (every Output/History interval), at each
     * field output (every Output/Field interval, and at the first and last
     * step), and when the run ends. A postprocessor reads the simulation
     * through its const accessors.
     */
    class Postprocessor
    {
    public:
      virtual ~Postprocessor() = default;

      virtual void
      initialize(const Solver::Simulation &simulation)
      {
        (void)simulation;
      }

      virtual void
      history_row(const Solver::Simulation &simulation, const HistoryRow &row)
      {
        (void)simulation;
        (void)row;
      }

      /** Field output number @p cycle. */
      virtual void
      fields(const Solver::Simulation &simulation, const unsigned int cycle)
      {
        (void)simulation;
        (void)cycle;
      }

      virtual void
      finish(const Solver::Simulation &simulation, const RunEnd &end)
      {
        (void)simulation;
        (void)end;
      }
    };

    /**
     * Registry of postprocessors by name, with a description each; they
     * register themselves with PBX_REGISTER_POSTPROCESSOR at the bottom of
     * their .cc file. They have no parameters of their own.
     */
    /**
     * Write @p text to @p path atomically on process 0 (write_atomically());
     * a failure there is thrown on every process (collective).
     */
    void
    write_on_root(const MPI_Comm     comm,
                  const std::string &path,
                  const std::string &text);

    namespace PostprocessorFactory
    {
      using Declarer = std::function<void()>;
      using Creator  = std::function<std::unique_ptr<Postprocessor>()>;

      Registry<Declarer, Creator> &
      registry();

      /** The postprocessors named in @p selection (a comma-separated list,
       * as Patterns::MultipleSelection gives it), in the order of their
       * names. */
      std::vector<std::unique_ptr<Postprocessor>>
      create(const std::string &selection);
    } // namespace PostprocessorFactory
  }   // namespace Postprocess
} // namespace pbx

/** Register a postprocessor class (default-constructible) under @p name. */
#define PBX_REGISTER_POSTPROCESSOR(classname, name, description)   \
  namespace                                                        \
  {                                                                \
    const bool pbx_postprocessor_registered_##classname =          \
      pbx::Postprocess::PostprocessorFactory::registry().add(      \
        name,                                                      \
        description,                                               \
        [] {},                                                     \
        [] {                                                       \
          return std::unique_ptr<pbx::Postprocess::Postprocessor>( \
            new classname());                                      \
        });                                                        \
  }

#endif
