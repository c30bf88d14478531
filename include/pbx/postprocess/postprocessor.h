#ifndef pbx_postprocess_postprocessor_h
#define pbx_postprocess_postprocessor_h

#include <pbx/base/checkpoint.h>
#include <pbx/base/registry.h>
#include <pbx/postprocess/curve_analysis.h>
#include <pbx/solver/energy_ledger.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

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
     * through its const accessors. Its parameters, if any, are entries of
     * the subsection "Output", declared by a static
     * declare_parameters(ParameterHandler &) of its class and read by
     * parse_parameters() when it is created.
     */
    class Postprocessor
    {
    public:
      virtual ~Postprocessor() = default;

      /** Declare the postprocessor's entries (inside "Output"); none here.
       */
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        (void)prm;
      }

      /** Read them (inside "Output"). */
      virtual void
      parse_parameters(dealii::ParameterHandler &prm)
      {
        (void)prm;
      }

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

      /** Write what the postprocessor keeps between events into a
       * checkpoint (Simulation::write_checkpoint()); nothing here. */
      virtual void
      save(const Solver::Simulation &simulation,
           Checkpoint::Writer       &writer) const
      {
        (void)simulation;
        (void)writer;
      }

      /** A resumed run calls this instead of initialize(): read back what
       * save() wrote and bring the postprocessor's files to the state of
       * the checkpoint. */
      virtual void
      load(const Solver::Simulation &simulation, Checkpoint::Reader &reader)
      {
        (void)simulation;
        (void)reader;
      }
    };

    /**
     * For save(): the size of the file @p path (bytes, on process 0; the
     * file must be flushed).
     */
    void
    save_file_size(const MPI_Comm      comm,
                   const std::string  &path,
                   Checkpoint::Writer &writer);

    /**
     * For load(): cut the file @p path back to the size save_file_size()
     * wrote, so that what the run wrote after the checkpoint is gone. A
     * file shorter than that is refused (collective).
     */
    void
    restore_file_size(const MPI_Comm      comm,
                      const std::string  &path,
                      Checkpoint::Reader &reader);

    /**
     * Write @p text to @p path atomically on process 0 (write_atomically());
     * a failure there is thrown on every process (collective).
     */
    void
    write_on_root(const MPI_Comm     comm,
                  const std::string &path,
                  const std::string &text);

    /**
     * Registry of postprocessors by name, with a description each; they
     * register themselves with PBX_REGISTER_POSTPROCESSOR at the bottom of
     * their .cc file.
     */
    namespace PostprocessorFactory
    {
      /** Declares the postprocessor's entries (inside "Output"). */
      using Declarer = std::function<void(dealii::ParameterHandler &)>;
      /** Creates it from the parsed entries (inside "Output"). */
      using Creator = std::function<std::unique_ptr<Postprocessor>(
        dealii::ParameterHandler &)>;

      Registry<Declarer, Creator> &
      registry();

      /** Declare the entries of every registered postprocessor (inside
       * "Output"). */
      void
      declare_parameters(dealii::ParameterHandler &prm);

      /** The postprocessors named in @p selection (a comma-separated list,
       * as Patterns::MultipleSelection gives it), in the order of their
       * names, from the entries of "Output" (the current subsection). */
      std::vector<std::unique_ptr<Postprocessor>>
      create(const std::string &selection, dealii::ParameterHandler &prm);

      /** The names in @p selection in the order create() makes them. */
      std::vector<std::string>
      selected_names(const std::string &selection);
    } // namespace PostprocessorFactory
  }   // namespace Postprocess
} // namespace pbx

/**
 * Register a postprocessor class (default-constructible, with a static
 * declare_parameters(ParameterHandler &)) under @p name.
 */
#define PBX_REGISTER_POSTPROCESSOR(classname, name, description)               \
  namespace                                                                    \
  {                                                                            \
    const bool pbx_postprocessor_registered_##classname =                      \
      pbx::Postprocess::PostprocessorFactory::registry().add(                  \
        name,                                                                  \
        description,                                                           \
        [](dealii::ParameterHandler &prm) {                                    \
          classname::declare_parameters(prm);                                  \
        },                                                                     \
        [](dealii::ParameterHandler &prm) {                                    \
          auto p =                                                             \
            std::unique_ptr<pbx::Postprocess::Postprocessor>(new classname()); \
          p->parse_parameters(prm);                                            \
          return p;                                                            \
        });                                                                    \
  }

#endif
