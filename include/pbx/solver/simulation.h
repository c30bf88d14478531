#ifndef pbx_solver_simulation_h
#define pbx_solver_simulation_h

#include <pbx/cohesive/bilinear_law.h>
#include <pbx/cohesive/cohesive_forces.h>
#include <pbx/contact/contact_laws.h>
#include <pbx/contact/contact_surfaces.h>
#include <pbx/heat/temperature_field.h>
#include <pbx/material/bulk_forces.h>
#include <pbx/material/bulk_law.h>
#include <pbx/mesh/crossed_mesh.h>
#include <pbx/mesh/flat_mesh.h>
#include <pbx/microstructure/microstructure.h>
#include <pbx/postprocess/postprocessor.h>
#include <pbx/solver/energy_ledger.h>
#include <pbx/solver/history_point.h>
#include <pbx/solver/loading.h>
#include <pbx/solver/phase.h>
#include <pbx/solver/stable_time_step.h>
#include <pbx/solver/time_stepping.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pbx
{
  namespace Solver
  {
    /**
     * An impact simulation, a facade over its parts: the parameters, the
     * set-up of the mesh and its flat arrays (Mesh::FlatMesh), the models of
     * the time loop (Material::BulkForces, Cohesive::CohesiveForces,
     * Contact::ContactSurfaces, Heat::TemperatureField), the step
     * (TimeStepping) and the output (the postprocessors of
     * Postprocess::PostprocessorFactory). run() is the main loop.
     */
    class Simulation
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /** Parse and check all parameters; no computation. */
      Simulation(dealii::ParameterHandler &prm,
                 const MPI_Comm            comm,
                 const std::string        &input_text = "");

      ~Simulation();

      // The time stepping and the models point into the members.
      Simulation(const Simulation &) = delete;
      Simulation &
      operator=(const Simulation &) = delete;

      /**
       * Measure the microstructure on the mesh and write
       * microstructure.csv and microstructure.png into the output
       * directory; print the comparison with what was requested.
       */
      void
      write_microstructure() const;

      /** Mesh, phases, flat arrays, masses, time step. */
      void
      setup();

      /** The time loop with all output. A SIGINT or SIGTERM stops it after
       * the results so far and a checkpoint are written (stop_signal()). */
      void
      run();

      /**
       * Go on with the run whose checkpoint is in the output folder
       * (checkpoint_file()), as run() would have gone on from there: set up
       * the scene of the checkpoint's parameters first. Collective.
       */
      void
      resume();

      /** The checkpoint of a run: checkpoint.h5 in the output folder. */
      std::string
      checkpoint_file() const
      {
        return output_directory + "/checkpoint.h5";
      }

      /** Write the state into checkpoint_file() (collective). */
      void
      write_checkpoint() const;

      /** The signal that stopped the last run() (SIGINT, SIGTERM), 0 if
       * none did. */
      int
      stop_signal() const
      {
        return stopped_by;
      }

      /** Run up to the end time without writing files (for tests). */
      void
      advance_to(const double end_time);

      /** @name The state, read by tests and postprocessors */
      /** @{ */

      /** Energies summed over all processes (collective). */
      Energies
      energies() const;

      /** Current nominal strain and stress (collective). */
      HistoryPoint
      nominal_state() const;

      /** Number of failed faces per interface type (collective). */
      std::array<unsigned int, 3>
      failed_faces() const;

      /**
       * Largest penetration left by the contact corrector so far, over node
       * pairs and node-to-segment contacts (m; 0 without contact).
       * Collective.
       */
      double
      max_contact_penetration() const;

      /**
       * Largest vertex temperature (K): the initial temperature with heat
       * off. Collective.
       */
      double
      max_temperature() const;

      double
      time() const
      {
        return stepping.time();
      }

      unsigned int
      step_number() const
      {
        return stepping.step_number();
      }

      double
      time_step() const
      {
        return stepping.time_step();
      }

      /** Smallest step taken so far (s; the adaptive step control). */
      double
      smallest_time_step() const
      {
        return stepping.statistics().smallest_step;
      }

      const StableTimeStep &
      stable_time_step() const
      {
        return stable_step;
      }

      /** Displacement (owned and ghost entries, local numbering). */
      const Vector &
      get_displacement() const
      {
        return stepping.displacement();
      }

      /** Velocity (owned entries; ghosts as of the last field output). */
      const Vector &
      get_velocity() const
      {
        return stepping.velocity();
      }

      /** lambda_max of the two node pairs of every face of FlatMesh. */
      const std::vector<double> &
      face_states() const
      {
        return cohesive_forces.states();
      }

      /** The rows of the history so far (every process). */
      const std::vector<HistoryPoint> &
      get_history() const
      {
        return history_points;
      }
      /** @} */

      /** @name The parts */
      /** @{ */
      MPI_Comm
      get_mpi_communicator() const
      {
        return comm;
      }

      const std::string &
      get_output_directory() const
      {
        return output_directory;
      }

      /** Peak resident memory of this process when its part of the mesh
       * was built (MB): with the serial mesh on the first process of each
       * set-up group, without it on the others (Geometry/Set-up group
       * size). */
      double
      set_up_memory_mb() const
      {
        return set_up_memory;
      }

      /** Output/Test mode: rounded figures, no timings. */
      bool
      in_test_mode() const
      {
        return test_mode;
      }

      const Loading &
      get_loading() const
      {
        return loading;
      }

      const Mesh::FlatMesh &
      flat_mesh() const
      {
        return mesh;
      }

      const dealii::Triangulation<2> &
      triangulation() const
      {
        return tria;
      }

      const dealii::DoFHandler<2> &
      get_dof_handler() const
      {
        return dof_handler;
      }

      const Material::BulkForces &
      get_bulk_forces() const
      {
        return bulk_forces;
      }

      const Cohesive::CohesiveForces &
      get_cohesive_forces() const
      {
        return cohesive_forces;
      }

      const Cohesive::CohesiveLaws &
      cohesive_laws() const
      {
        return *cohesive;
      }

      /** The temperature field; null with Heat/Mode = off. */
      const Heat::TemperatureField *
      get_heat() const
      {
        return heat.get();
      }

      /** The contact surfaces; null with contact disabled. */
      const Contact::ContactSurfaces *
      get_contact() const
      {
        return contact.get();
      }

      const TimeStepping &
      get_time_stepping() const
      {
        return stepping;
      }
      /** @} */

    private:
      void
      print_setup_report() const;

      /** A history row to every postprocessor (collective). */
      void
      output_history_row();

      /** A field output to every postprocessor (collective). */
      void
      output_fields();

      /** The loop of run() and resume(), from the current state. */
      void
      run_steps();

      /** Read the state of checkpoint_file() (collective). */
      void
      load_checkpoint();

      MPI_Comm                   comm;
      dealii::ConditionalOStream pcout;

      // Parameters
      Mesh::Geometry                                  geometry;
      Loading                                         loading;
      std::array<Phase, 2>                            phases;
      std::unique_ptr<Cohesive::CohesiveLaws>         cohesive;
      std::unique_ptr<Microstructure::Microstructure> microstructure;
      std::string                                     output_directory;
      std::string                                     prm_text;
      std::string                                     input_text;
      double                                          end_time;
      std::string                                     requested_time_step;
      double                                          safety_factor;
      double                                          maximum_steps;
      double                                          history_interval;
      double                                          field_interval;
      double                                          checkpoint_interval;
      double                                          checkpoint_wall_interval;
      bool                                            test_mode;

      // deal.II objects (set-up and output only)
      dealii::parallel::fullydistributed::Triangulation<2> tria;
      dealii::FESystem<2>                                  fe;
      dealii::DoFHandler<2>                                dof_handler;

      // The models of the time loop, on the flat arrays
      Mesh::FlatMesh                            mesh;
      Material::BulkForces                      bulk_forces;
      Cohesive::CohesiveForces                  cohesive_forces;
      Heat::Parameters                          heat_parameters;
      std::unique_ptr<Heat::TemperatureField>   heat; // null with Mode = off
      std::unique_ptr<Contact::ContactLaws>     contact_laws;
      std::unique_ptr<Contact::ContactSurfaces> contact; // null if disabled
      /** What the steps book on this process. */
      EnergyLedger   energy_local;
      StableTimeStep stable_step;
      TimeStepping   stepping;

      // Output
      std::vector<std::unique_ptr<Postprocess::Postprocessor>> postprocessors;
      std::vector<std::string>  postprocessor_names; // in the same order
      std::vector<HistoryPoint> history_points;      // every process

      /** Where the loop of run() stands; in the checkpoints. */
      struct OutputSchedule
      {
        double       next_history    = 0; //!< s
        double       next_field      = 0; //!< s
        double       next_checkpoint = 0; //!< s (simulated time)
        unsigned int field_cycle     = 0; //!< number of the next output
        /** Time of the last field output (s; none yet: -1). */
        double last_field_time = -1;
        /** Wall time of the run before this process started it (s, a
         * resumed run's earlier parts). */
        double earlier_wall_time = 0;
      };
      OutputSchedule schedule;
      /** Wall time (s) at which this process started the loop. */
      double loop_start_wall = 0;
      /** set_up_memory_mb() */
      double set_up_memory = 0;

      int stopped_by = 0; // see stop_signal()
    };
  } // namespace Solver
} // namespace pbx

#endif
