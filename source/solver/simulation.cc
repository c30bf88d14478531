// The impact simulation: parameters and set-up. The time loop is
// TimeStepping's (time_stepping.cc), the run with its output
// simulation_run.cc and the postprocessors (source/postprocess/).

#include <pbx/base/parameter_file.h>
#include <pbx/contact/flat_mesh_view.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/fe/fe_simplex_p.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>
#if defined(__SSE__)
#  include <xmmintrin.h>
#endif

namespace pbx
{
  namespace Solver
  {
    namespace
    {
      /**
       * Refuse an Output/Directory that cannot become a writable folder,
       * without creating anything: the path, or its closest existing
       * ancestor, must be a writable folder. Decided on process 0 and
       * thrown on every process alike.
       */
      void
      check_output_directory(const std::string &directory, const MPI_Comm comm)
      {
        std::string problem;
        if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
          {
            namespace fs = std::filesystem;
            std::error_code ec;
            fs::path        path     = fs::absolute(directory, ec);
            fs::path        existing = path;
            while (!existing.empty() && !fs::exists(existing, ec) &&
                   existing != existing.root_path())
              existing = existing.parent_path();
            if (fs::exists(path, ec) && !fs::is_directory(path, ec))
              problem = "it exists and is not a folder";
            else if (!fs::is_directory(existing, ec))
              problem = "<" + existing.string() + "> is not a folder";
            else if (access(existing.c_str(), W_OK | X_OK) != 0)
              problem =
                "the folder <" + existing.string() + "> cannot be written into";
          }
        problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
        AssertThrow(problem.empty(),
                    dealii::ExcMessage("Output/Directory = " + directory +
                                       " cannot hold the results: " + problem +
                                       "."));
      }
    } // namespace

    // ---------------------------------------------------------------------
    // Parameters
    // ---------------------------------------------------------------------

    void
    Simulation::declare_parameters(dealii::ParameterHandler &prm)
    {
      Mesh::Geometry::declare_parameters(prm);
      Microstructure::Factory::declare_parameters(prm);
      Loading::declare_parameters(prm);
      Phase::declare_parameters(prm, "Grain");
      Phase::declare_parameters(prm, "Binder");
      Cohesive::CohesiveLaws::declare_parameters(prm);
      Heat::Parameters::declare_parameters(prm);
      Contact::ContactLaws::declare_parameters(prm);

      prm.enter_subsection("Time");
      prm.declare_entry("End time",
                        "4e-6",
                        dealii::Patterns::Double(0),
                        "Duration of the simulation. Units: s.");
      prm.declare_entry(
        "Time step",
        "auto",
        dealii::Patterns::Anything(),
        "auto: the safety factor times the stable step computed from the "
        "bulk and cohesive stiffness; or a number (s), which must not exceed "
        "that stable step.");
      prm.declare_entry("Safety factor",
                        "0.8",
                        dealii::Patterns::Double(0.01, 1),
                        "Fraction of the stable step used with Time step = "
                        "auto (dimensionless).");
      prm.declare_entry("Maximum steps",
                        "1e7",
                        dealii::Patterns::Double(0),
                        "A run whose end time needs more steps than this is "
                        "refused before it starts (a time step typed too "
                        "small would run for days), and so is one whose "
                        "heat conduction would need more sub-steps (a "
                        "conductivity typed too large); 0: no limit. Raise "
                        "it to insist (number of steps).");
      prm.leave_subsection();

      prm.enter_subsection("Output");
      prm.declare_entry(
        "Directory",
        "results/default",
        dealii::Patterns::Anything(),
        "Folder for all results (created if missing; must not be named "
        "'output', which the test harness uses).");
      prm.declare_entry("History interval",
                        "1e-8",
                        dealii::Patterns::Double(0),
                        "Time between rows of stress_strain.csv and "
                        "energy.csv (one below the time step: a row at "
                        "every step). Units: s.");
      prm.declare_entry("Field interval",
                        "5e-7",
                        dealii::Patterns::Double(0),
                        "Time between VTU field outputs (0: only the first "
                        "and the last; one below the time step: an output "
                        "at every step). Units: s.");
      prm.declare_entry(
        "Checkpoint interval",
        "0",
        dealii::Patterns::Double(0),
        "Simulated time between checkpoints (checkpoint.h5 in the output "
        "folder, the whole state; pbx-cfem --resume FOLDER goes on from the "
        "last one); 0: none by simulated time. Units: s.");
      prm.declare_entry(
        "Checkpoint wall interval",
        "120",
        dealii::Patterns::Double(0),
        "Wall-clock time between checkpoints; 0: none by wall time. A run "
        "stopped by SIGINT or SIGTERM writes one too. Units: s.");
      prm.declare_entry(
        "Test mode",
        "false",
        dealii::Patterns::Bool(),
        "Print rounded figures without timings or progress (for the test "
        "suite).");
      const auto &postprocessors =
        Postprocess::PostprocessorFactory::registry();
      std::string all;
      for (const auto &[name, entry] : postprocessors.entries())
        all += (all.empty() ? "" : ", ") + name;
      prm.declare_entry(
        "Postprocessors",
        all,
        dealii::Patterns::MultipleSelection(postprocessors.names()),
        "What the run writes, a comma-separated list (default: all). " +
          postprocessors.descriptions());
      Postprocess::PostprocessorFactory::declare_parameters(prm);
      prm.leave_subsection();
    }

    Simulation::Simulation(dealii::ParameterHandler &prm,
                           const MPI_Comm            comm,
                           const std::string        &input_text)
      : comm(comm)
      , pcout(std::cout, dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      , tria(comm)
      , fe(dealii::FE_SimplexDGP<2>(1), 2)
      , dof_handler(tria)
      , stepping(comm)
    {
      this->input_text = input_text;
      geometry.parse_parameters(prm);
      loading.parse_parameters(prm);
      phases[0].parse_parameters(prm, "Binder");
      phases[1].parse_parameters(prm, "Grain");
      for (const Phase &phase : phases)
        try
          {
            phase.law->check_temperature(loading.initial_temperature);
          }
        catch (const dealii::ExceptionBase &e)
          {
            std::ostringstream s;
            s << "Loading/Initial temperature = " << loading.initial_temperature
              << " K: " << phase.name << ": " << message_of(e);
            AssertThrow(false, dealii::ExcMessage(s.str()));
          }
      cohesive = std::make_unique<Cohesive::CohesiveLaws>(prm);
      heat_parameters.parse_parameters(prm);
      contact_laws   = std::make_unique<Contact::ContactLaws>(prm);
      microstructure = Microstructure::Factory::create(prm,
                                                       geometry.side_length,
                                                       geometry.element_size);

      prm.enter_subsection("Time");
      end_time            = prm.get_double("End time");
      requested_time_step = prm.get("Time step");
      safety_factor       = prm.get_double("Safety factor");
      maximum_steps       = prm.get_double("Maximum steps");
      prm.leave_subsection();
      if (requested_time_step != "auto")
        {
          double value = 0;
          try
            {
              value = dealii::Utilities::string_to_double(requested_time_step);
            }
          catch (...)
            {
              value = -1;
            }
          AssertThrow(value > 0,
                      dealii::ExcMessage("Time/Time step: <" +
                                         requested_time_step +
                                         "> is neither 'auto' nor a positive "
                                         "number of seconds."));
        }
      AssertThrow(end_time > 0,
                  dealii::ExcMessage("Time/End time must be positive (s)."));

      prm.enter_subsection("Output");
      output_directory            = prm.get("Directory");
      history_interval            = prm.get_double("History interval");
      field_interval              = prm.get_double("Field interval");
      checkpoint_interval         = prm.get_double("Checkpoint interval");
      checkpoint_wall_interval    = prm.get_double("Checkpoint wall interval");
      test_mode                   = prm.get_bool("Test mode");
      const std::string selection = prm.get("Postprocessors");
      postprocessors =
        Postprocess::PostprocessorFactory::create(selection, prm);
      postprocessor_names =
        Postprocess::PostprocessorFactory::selected_names(selection);
      prm.leave_subsection();
      AssertThrow(checkpoint_interval == 0 || Checkpoint::available(),
                  dealii::ExcMessage(
                    "Output/Checkpoint interval: checkpoints need HDF5, and "
                    "this deal.II is built without it; set it to 0."));
      if (!Checkpoint::available())
        checkpoint_wall_interval = 0;
      if (selection.empty())
        pcout << "Warning: Output/Postprocessors is empty: the run writes no "
                 "results but the parameter and microstructure files.\n";
      AssertThrow(!output_directory.empty(),
                  dealii::ExcMessage("Output/Directory must not be empty."));
      {
        std::string tail = output_directory;
        while (!tail.empty() && tail.back() == '/')
          tail.pop_back();
        tail = tail.substr(tail.find_last_of('/') + 1);
        AssertThrow(tail != "output",
                    dealii::ExcMessage(
                      "Output/Directory must not be named 'output' (the test "
                      "harness uses that name for a file)."));
      }
      AssertThrow(history_interval > 0,
                  dealii::ExcMessage(
                    "Output/History interval must be positive (s)."));
      check_output_directory(output_directory, comm);

      std::ostringstream text;
      prm.print_parameters(text, dealii::ParameterHandler::ShortText);
      prm_text = text.str();
    }

    Simulation::~Simulation()
    {
      dof_handler.clear();
    }

    // ---------------------------------------------------------------------
    // Set-up: mesh, phases, flat arrays, masses, stable step
    // ---------------------------------------------------------------------

    void
    Simulation::setup()
    {
#if defined(__SSE__)
      // Flush subnormal floats to zero (FTZ and DAZ in MXCSR) for the time
      // loop: ahead of the wave front the binder history decays into
      // subnormals, and each operation on one costs about a hundred cycles
      // (measured: the first 0.5 us of the default scene took 6.3-9.0 ms per
      // step, cell loop 82-96 ns per cell; flushed 5.1-5.4 ms and 58 ns).
      // Results change at round-off at most (no test output changed).
      _mm_setcsr(_mm_getcsr() | 0x8040);
#endif
      Mesh::distribute(
        [this](dealii::Triangulation<2> &serial) {
          Mesh::make_crossed_square(serial,
                                    geometry.side_length,
                                    geometry.n_squares);
          Mesh::assign_phases(serial, *microstructure);
          if (loading.confined)
            Mesh::make_periodic_in_x(serial);
        },
        tria,
        loading.confined,
        geometry.group_size);
      {
        rusage usage;
        getrusage(RUSAGE_SELF, &usage);
        set_up_memory = usage.ru_maxrss / 1024.; // kB on Linux
      }
      dof_handler.distribute_dofs(fe);
      mesh.build(dof_handler,
                 geometry.side_length,
                 loading.sliding_bottom,
                 loading.stuck_top);
      if (contact_laws->enabled)
        {
          std::array<Heat::ThermalProperties, 2> thermal;
          for (unsigned int p = 0; p < 2; ++p)
            thermal[p] = {phases[p].density,
                          phases[p].specific_heat,
                          heat_parameters.conductivity[p]};
          contact = std::make_unique<Contact::ContactSurfaces>(
            *contact_laws,
            Contact::make_mesh_view(mesh,
                                    geometry.side_length,
                                    geometry.element_size,
                                    loading.confined),
            Contact::HeatPartition(thermal));
          contact->collect_heat(heat_parameters.mode != Heat::Mode::off);
          // Closed cracks carry compression by the intact faces' penalty K0
          // until contact releases their pairs (doc/contact.md).
          std::array<double, Cohesive::n_interface_types> k0;
          for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
            k0[t] = cohesive->law(t).compression_stiffness();
          contact->set_pair_penalty(k0);
          cohesive_forces.hold_failed_pairs();
        }
      if (heat_parameters.mode != Heat::Mode::off)
        {
          heat = std::make_unique<Heat::TemperatureField>(heat_parameters);
          heat->setup(tria,
                      mesh,
                      {{phases[0].density, phases[1].density}},
                      {{phases[0].specific_heat, phases[1].specific_heat}},
                      loading.initial_temperature);
          if (heat_parameters.mode == Heat::Mode::conduction)
            {
              // Conduction is sub-cycled below its own stable step: a
              // conductivity far too large (or a heat capacity far too
              // small) would make that step vanish and the run never end.
              const double tau        = heat->stable_time_step();
              const double n_substeps = std::ceil(end_time / tau);
              if (maximum_steps > 0 && n_substeps > maximum_steps)
                {
                  std::ostringstream s;
                  s << "Heat: conduction is stable only in sub-steps of " << tau
                    << " s here (from the conductivities, "
                    << heat_parameters.conductivity[0] << " and "
                    << heat_parameters.conductivity[1]
                    << " W/(m K) for binder and grains, their densities and "
                       "specific heats and the element size), so Time/End "
                       "time = "
                    << end_time << " s takes about " << n_substeps
                    << " sub-steps, more than Time/Maximum steps = "
                    << maximum_steps
                    << ". Check the conductivities' units (W/(m K)) and the "
                       "specific heats' (J/(kg K)), set Heat/Mode = "
                       "adiabatic, or raise Time/Maximum steps to insist.";
                  AssertThrow(false, dealii::ExcMessage(s.str()));
                }
            }
        }

      mesh.compute_masses({{phases[0].density, phases[1].density}},
                          contact != nullptr);

      bulk_forces.initialize(mesh,
                             {{phases[0].law.get(), phases[1].law.get()}},
                             loading.initial_temperature);
      // A pre-cracked specimen: faces failed at t = 0, in contact if contact
      // is on; their fracture energy is not part of the run's ledger.
      energy_local.initial_fracture =
        cohesive_forces.initialize(mesh, *cohesive);
      if (contact)
        {
          for (const auto &[k, pair] : cohesive_forces.new_failures())
            contact->register_failed_pair(k, pair);
          // Faces join the holds across vertices before they fail
          // (doc/contact.md, "Overlaps made before failure").
          if (std::isfinite(contact_laws->damaged_separation))
            cohesive_forces.watch_damage(mesh,
                                         *cohesive,
                                         contact_laws->damaged_separation);
        }

      // Stable step from the bulk and the cohesive stiffness.
      std::array<PhaseStiffness, 2> stiffness;
      for (unsigned int p = 0; p < 2; ++p)
        {
          stiffness[p].mu = phases[p].law->shear_modulus();
          stiffness[p].lambda =
            phases[p].law->dilatational_modulus() - 2 * stiffness[p].mu;
          stiffness[p].density = phases[p].density;
        }
      std::vector<double> cell_omega2;
      stable_step     = estimate_stable_time_step(mesh,
                                              mesh.mass,
                                              stiffness,
                                              *cohesive,
                                              &cell_omega2);
      const double dt = choose_time_step(requested_time_step,
                                         safety_factor,
                                         end_time,
                                         maximum_steps,
                                         stable_step);

      Model model;
      model.mesh            = &mesh;
      model.loading         = &loading;
      model.side_length     = geometry.side_length;
      model.element_size    = geometry.element_size;
      model.bulk_forces     = &bulk_forces;
      model.cohesive_forces = &cohesive_forces;
      model.cohesive        = cohesive.get();
      model.contact         = contact.get();
      model.heat            = heat.get();
      model.ledger          = &energy_local;
      // The deformation may shorten the step (StepSizeControl); a given
      // step counts as that fraction of the stable one.
      stepping.initialize(model,
                          stable_step,
                          cell_omega2,
                          dt,
                          dt / stable_step.combined);
      print_setup_report();
    }

  } // namespace Solver
} // namespace pbx
