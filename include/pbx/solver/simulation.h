#ifndef pbx_solver_simulation_h
#define pbx_solver_simulation_h

#include <pbx/cohesive/bilinear_law.h>
#include <pbx/cohesive/cohesive_forces.h>
#include <pbx/contact/contact_laws.h>
#include <pbx/contact/contact_surfaces.h>
#include <pbx/contact/flat_mesh_view.h>
#include <pbx/heat/temperature_field.h>
#include <pbx/material/bulk_forces.h>
#include <pbx/material/bulk_law.h>
#include <pbx/mesh/crossed_mesh.h>
#include <pbx/mesh/flat_mesh.h>
#include <pbx/microstructure/microstructure.h>
#include <pbx/solver/energy_ledger.h>
#include <pbx/solver/stable_time_step.h>
#include <pbx/solver/time_stepping.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace pbx
{
  namespace Solver
  {
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    /** A phase: its density, specific heat and bulk law (subsections
     * "Grain" and "Binder"). */
    struct Phase
    {
      std::string                        name;
      double                             density       = 0;
      double                             specific_heat = 0;
      std::unique_ptr<Material::BulkLaw> law;

      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const std::string        &name);

      void
      parse_parameters(dealii::ParameterHandler &prm, const std::string &name);
    };

    /** Loading (subsection "Loading", doc/theory.md). */
    struct Loading
    {
      bool   confined            = true;
      bool   sliding_bottom      = false;
      double impact_velocity     = 50;   //!< V0 (m/s)
      double ramp_time           = 1e-6; //!< t_ramp (s)
      double initial_temperature = 300;  //!< K

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);

      /** Top velocity (m/s, y, negative = down) at time t. */
      double
      velocity(const double t) const
      {
        return -impact_velocity * (t < ramp_time ? t / ramp_time : 1.);
      }

      /** Top displacement (m, y) at time t. */
      double
      displacement(const double t) const
      {
        return t < ramp_time ? -impact_velocity * t * t / (2 * ramp_time) :
                               -impact_velocity * (t - 0.5 * ramp_time);
      }

      /** Top acceleration (m/s^2, y) at time t. */
      double
      acceleration(const double t) const
      {
        return t < ramp_time ? -impact_velocity / ramp_time : 0.;
      }
    };

    /** One row of the stress-strain history. */
    struct HistoryPoint
    {
      double time, strain, stress;
    };

    /**
     * The time loop cannot go on (an inverted cell, a solution that is no
     * longer finite); thrown on every process at once. Simulation::run()
     * writes the results so far before it passes the message on.
     */
    class StepFailure : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /**
     * An impact simulation: set-up from a parameter file, then the explicit
     * time loop on the flat arrays of FlatMesh.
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
       * the results so far are written (stop_signal()). */
      void
      run();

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
      time_step() const
      {
        return dt;
      }

      /** Smallest step taken so far (s; the adaptive step control). */
      double
      smallest_time_step() const
      {
        return smallest_dt;
      }

      const StableTimeStep &
      stable_time_step() const
      {
        return stable_step;
      }

      double
      time() const
      {
        return current_time;
      }

      unsigned int
      step_number() const
      {
        return n_steps;
      }

      /** Displacement (owned and ghost entries, local numbering). */
      const Vector &
      get_displacement() const
      {
        return displacement;
      }

      /** lambda_max of the two node pairs of every face of FlatMesh. */
      const std::vector<double> &
      face_states() const
      {
        return cohesive_forces.states();
      }

      const Cohesive::CohesiveLaws &
      cohesive_laws() const
      {
        return *cohesive;
      }

    private:
      /**
       * One central-difference step of length dt, or shorter so as not to
       * pass @p stop_time.
       */
      void
      make_one_step(const bool with_energy, const double stop_time);

      /** Internal forces at the current displacement (into force), the bulk
       * laws advanced over @p step. */
      template <bool with_energy>
      void
      compute_forces(const double step);

      /**
       * Stop free nodes at the impactor face and the anvil (rigid,
       * frictionless planes) after the predictor of a step of length @p dt
       * in which the top moves from @p u_top_old to @p u_top_new (m).
       * Returns the impactor's impulse on the specimen (N s/m). With
       * @p only, again after a correction that moved those local dofs (the
       * ones contact has moved) by at most @p reach (m).
       */
      double
      hold_at_supports(const double                     dt,
                       const double                     u_top_old,
                       const double                     u_top_new,
                       const std::vector<unsigned int> *only  = nullptr,
                       const double                     reach = 0);

      /** Shorten (or restore) dt for the current deformation; throws
       * StepFailure when it has fallen below minimum_step_fraction of the
       * initial step. Collective. */
      void
      adapt_time_step();

      void
      print_setup_report() const;

      void
      write_history_row(std::ostream &stress_strain, std::ostream &energy);

      void
      write_fields(const unsigned int cycle);

      void
      write_cracks(const unsigned int cycle);

      void
      write_summary(const double       wall_time,
                    const bool         interrupted,
                    const std::string &stop_reason = "") const;

      /** Throw StepFailure naming the first inverted cell (collective). */
      [[noreturn]] void
      report_inverted_cell(const unsigned int cell) const;

      std::vector<std::pair<double, std::string>> solution_records,
        crack_records;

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
      double                                          end_time;
      std::string                                     requested_time_step;
      double                                          safety_factor;
      double                                          maximum_steps;
      double                                          history_interval;
      double                                          field_interval;
      bool                                            test_mode;

      // deal.II objects (set-up and output only)
      dealii::parallel::fullydistributed::Triangulation<2> tria;
      dealii::FESystem<2>                                  fe;
      dealii::DoFHandler<2>                                dof_handler;

      // Flat data of the time loop
      Mesh::FlatMesh                            mesh;
      Heat::Parameters                          heat_parameters;
      std::unique_ptr<Heat::TemperatureField>   heat; // null with Mode = off
      std::unique_ptr<Contact::ContactLaws>     contact_laws;
      std::unique_ptr<Contact::ContactSurfaces> contact; // null if disabled
      double                                    max_penetration_local = 0;
      /** Whether any process has contact to correct (set each step). */
      bool            contact_active = false;
      StableTimeStep  stable_step;
      StepSizeControl step_control;
      /** (local y dof, reference y) of the free y components of owned
       * nodes, which the support planes hold (hold_at_supports()). */
      std::vector<std::pair<unsigned int, double>> support_nodes;
      /** The same by local dof (NaN where none). */
      std::vector<double> support_y;
      /** Entries of support_nodes within one element of a support plane
       * after the last first pass of hold_at_supports(). */
      std::vector<unsigned int> near_support;
      /** Impulses of the impactor on the specimen besides m a - f of its
       * nodes (contact at its nodes, its face on other nodes) and the step,
       * (N s/m, s), of the last support_window steps: their mean force is
       * part of the nominal stress. */
      static constexpr unsigned int                         support_window = 64;
      std::array<std::pair<double, double>, support_window> support_impulses;
      /** Largest bulk eigenvalue of the deformed cells at the last force
       * evaluation (1/s^2), over all processes. */
      double bulk_omega2 = 0;
      /** Flat index of the cell that has it, if this process's. */
      unsigned int worst_cell = ~0u;
      /** A run stops when the deformation needs a step below this fraction
       * of the initial one. */
      static constexpr double minimum_step_fraction = 0.1;
      double                  smallest_dt           = 0;
      unsigned int            n_step_changes        = 0;
      double                  dt                    = 0;
      double                  current_time          = 0;
      unsigned int            n_steps               = 0;

      Vector displacement, velocity, force;
      /** With contact: the corrector's scratch vector. */
      Vector contact_scratch;
      /** Top dof -> index into top_dofs, and the contact impulses of the
       * step on each top dof as a force (N/m). */
      std::unordered_map<unsigned int, unsigned int> top_slot;
      Material::BulkForces                           bulk_forces;
      Cohesive::CohesiveForces                       cohesive_forces;
      std::vector<double>       top_reaction;   // per top dof, at the last step
      std::vector<double>       top_increment;  // per top dof, scratch
      std::vector<HistoryPoint> history_points; // rank 0
      std::string               input_text;

      // Ledger (local sums, summed over processes on demand)
      EnergyLedger energy_local;
      double       friction_onset_strain = -1; // none yet

      // Wall time spent in the steps, and in their cell and face loops (s).
      double step_seconds = 0, cell_seconds = 0, face_seconds = 0,
             contact_seconds = 0;
      int stopped_by         = 0; // see stop_signal()
      // Jacobi sweeps of the contact corrector, summed over the steps.
      unsigned long contact_sweeps = 0;
    };
  } // namespace Solver
} // namespace pbx

#endif
