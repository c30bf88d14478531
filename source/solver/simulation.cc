// The impact simulation: parameters, set-up and the explicit time loop.
//
// The loop follows doc/theory.md (time integration and loading). deal.II
// builds the mesh, the DG numbering and the ghost exchange; everything that
// happens once per step runs on the flat arrays of FlatMesh:
//
//   v^{n+1/2} = v^n + dt/2 a^n                 (free dofs)
//   u^{n+1}   = u^n + dt v^{n+1/2}             (prescribed dofs: exact u(t))
//   f^{n+1}   = f_bulk(u^{n+1}) + f_coh(u^{n+1})
//   a^{n+1}   = f^{n+1} / m                    (lumped mass rho A / 3)
//   v^{n+1}   = v^{n+1/2} + dt/2 a^{n+1}
//
// The reaction r = m a_prescribed - f on the loaded dofs gives the nominal
// stress and, integrated with the trapezoidal rule over the displacement
// increments, the external work (the loading is displacement-controlled).

#include <pbx/cohesive/face_frame.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/fe/fe_simplex_p.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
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
      /** The message of a deal.II exception without the frame around it. */
      std::string
      message_of(const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info(info);
        std::string text = info.str();
        text.erase(0, text.find_first_not_of(" \n"));
        text.erase(text.find_last_not_of(" \n") + 1);
        return text;
      }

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
    Phase::declare_parameters(dealii::ParameterHandler &prm,
                              const std::string        &name)
    {
      const bool grain = (name == "Grain");
      prm.enter_subsection(name);
      prm.declare_entry(
        "Bulk law",
        grain ? "saint venant-kirchhoff" : "viscoelastic",
        dealii::Patterns::Selection(Material::BulkLawFactory::names()),
        "Constitutive law of the phase; each law reads the subsection of its "
        "name. " +
          Material::BulkLawFactory::registry().descriptions());
      prm.declare_entry("Density",
                        grain ? "1580" : "900",
                        dealii::Patterns::Double(0),
                        "Mass density rho (paper Table 1). Units: kg/m^3.");
      prm.declare_entry("Specific heat",
                        grain ? "1254" : "1500",
                        dealii::Patterns::Double(0),
                        "Specific heat c (paper Table 1), used by the "
                        "temperature field. Units: J/(kg K).");
      Material::BulkLawFactory::declare_parameters(prm, name);
      prm.leave_subsection();
    }

    void
    Phase::parse_parameters(dealii::ParameterHandler &prm,
                            const std::string        &phase_name)
    {
      name = phase_name;
      prm.enter_subsection(phase_name);
      density       = prm.get_double("Density");
      specific_heat = prm.get_double("Specific heat");
      AssertThrow(density > 0 && specific_heat > 0,
                  dealii::ExcMessage(phase_name +
                                     ": Density and Specific heat must be "
                                     "positive."));
      const std::string law_name = prm.get("Bulk law");
      try
        {
          law = Material::BulkLawFactory::create(law_name, prm);
        }
      catch (const dealii::ExceptionBase &e)
        {
          // Say which phase's law refused its parameters.
          AssertThrow(false,
                      dealii::ExcMessage(phase_name + " (Bulk law = " +
                                         law_name + "): " + message_of(e)));
        }
      prm.leave_subsection();
    }

    void
    Loading::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      prm.declare_entry(
        "Lateral sides",
        "confined",
        dealii::Patterns::Selection("confined|unconfined"),
        "confined: the left and right sides are periodic (nominally "
        "uniaxial strain); unconfined: they are traction-free (nominally "
        "uniaxial stress). The bottom is fixed; the top moves down.");
      prm.declare_entry(
        "Bottom",
        "fixed",
        dealii::Patterns::Selection("fixed|sliding"),
        "fixed: the bottom nodes are held in x and y (the paper's rigid "
        "boundary); sliding: held in y only (and in x at x = 0), a "
        "frictionless support for a uniform uniaxial state.");
      prm.declare_entry("Impact velocity",
                        "50",
                        dealii::Patterns::Double(),
                        "V0: downward velocity of the top surface after the "
                        "ramp (a negative value pulls the top up). Units: "
                        "m/s.");
      prm.declare_entry("Ramp time",
                        "1e-6",
                        dealii::Patterns::Double(1e-15),
                        "t_ramp: the top velocity rises linearly from 0 to "
                        "V0 over this time. Units: s.");
      prm.declare_entry("Initial temperature",
                        "300",
                        dealii::Patterns::Double(0),
                        "T_i: uniform initial temperature. Units: K.");
      prm.leave_subsection();
    }

    void
    Loading::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      confined            = prm.get("Lateral sides") == "confined";
      sliding_bottom      = prm.get("Bottom") == "sliding";
      impact_velocity     = prm.get_double("Impact velocity");
      ramp_time           = prm.get_double("Ramp time");
      initial_temperature = prm.get_double("Initial temperature");
      prm.leave_subsection();
      AssertThrow(initial_temperature > 0,
                  dealii::ExcMessage(
                    "Loading: Initial temperature must be positive (K)."));
    }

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
      Heat::Parameters::declare_parameters(prm);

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
                        "small would run for days); 0: no limit. Raise it "
                        "to insist (number of steps).");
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
                        "energy.csv. Units: s.");
      prm.declare_entry("Field interval",
                        "5e-7",
                        dealii::Patterns::Double(0),
                        "Time between VTU field outputs (0: only the first "
                        "and the last). Units: s.");
      prm.declare_entry(
        "Test mode",
        "false",
        dealii::Patterns::Bool(),
        "Print rounded figures without timings or progress (for the test "
        "suite).");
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
      , input_text(input_text)
    {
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
              << " K: " << message_of(e);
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
      output_directory = prm.get("Directory");
      history_interval = prm.get_double("History interval");
      field_interval   = prm.get_double("Field interval");
      test_mode        = prm.get_bool("Test mode");
      prm.leave_subsection();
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
      {
        dealii::Triangulation<2> serial;
        Mesh::make_crossed_square(serial,
                                  geometry.side_length,
                                  geometry.n_squares);
        Mesh::assign_phases(serial, *microstructure);
        if (loading.confined)
          Mesh::make_periodic_in_x(serial);
        Mesh::distribute(serial, tria, loading.confined);
      }
      dof_handler.distribute_dofs(fe);
      mesh.build(dof_handler, geometry.side_length, loading.sliding_bottom);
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
        }
      if (heat_parameters.mode != Heat::Mode::off)
        {
          heat = std::make_unique<Heat::TemperatureField>(heat_parameters);
          heat->setup(tria,
                      mesh,
                      {{phases[0].density, phases[1].density}},
                      {{phases[0].specific_heat, phases[1].specific_heat}},
                      loading.initial_temperature);
        }

      displacement.reinit(mesh.partitioner);
      velocity.reinit(mesh.partitioner);
      force.reinit(mesh.partitioner);
      mesh.compute_masses({{phases[0].density, phases[1].density}},
                          contact != nullptr);
      if (contact)
        {
          contact_scratch.reinit(mesh.partitioner);
          for (unsigned int k = 0; k < mesh.top_dofs.size(); ++k)
            top_slot[mesh.top_dofs[k]] = k;
        }
      support_impulses.fill({0., 0.});
      // Free y components of owned nodes, for the support planes.
      {
        std::vector<bool> prescribed(mesh.inverse_mass.size(), false);
        for (const auto *dofs : {&mesh.fixed_dofs, &mesh.top_dofs})
          for (const unsigned int i : *dofs)
            prescribed[i] = true;
        support_nodes.clear();
        support_y.assign(mesh.inverse_mass.size(),
                         std::numeric_limits<double>::quiet_NaN());
        for (unsigned int c = 0; c < mesh.n_cells; ++c)
          for (unsigned int a = 0; a < 3; ++a)
            {
              const unsigned int i = mesh.cell_dofs[6 * c + 2 * a + 1];
              if (i < prescribed.size() && !prescribed[i])
                {
                  support_y[i] = mesh.cell_vertices[6 * c + 2 * a + 1];
                  support_nodes.emplace_back(i, support_y[i]);
                }
            }
      }

      bulk_forces.initialize(mesh,
                             {{phases[0].law.get(), phases[1].law.get()}},
                             loading.initial_temperature);
      // A pre-cracked specimen: faces failed at t = 0, in contact if contact
      // is on; their fracture energy is not part of the run's ledger.
      energy_local.initial_fracture =
        cohesive_forces.initialize(mesh, *cohesive);
      if (contact)
        for (const auto &[k, pair] : cohesive_forces.new_failures())
          contact->register_failed_pair(k, pair);
      top_reaction.assign(mesh.top_dofs.size(), 0);
      top_increment.assign(mesh.top_dofs.size(), 0);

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
      stable_step = estimate_stable_time_step(mesh,
                                              mesh.mass,
                                              stiffness,
                                              *cohesive,
                                              &cell_omega2);
      if (requested_time_step == "auto")
        {
          // The largest step below the safety factor times the stable step
          // that divides the end time into whole steps.
          dt = safety_factor * stable_step.combined;
          dt = end_time / std::ceil(end_time / dt * (1 - 1e-12));
        }
      else
        {
          dt = dealii::Utilities::string_to_double(requested_time_step);
          std::ostringstream s;
          s << "Time/Time step = " << dt
            << " s exceeds the stable step of this mesh, "
            << stable_step.combined << " s (bulk limit " << stable_step.bulk
            << " s, cohesive limit " << stable_step.cohesive
            << " s). Use a step below " << stable_step.combined
            << " s or 'auto'.";
          AssertThrow(dt <= stable_step.combined, dealii::ExcMessage(s.str()));
        }
      {
        const double       n_estimated = std::ceil(end_time / dt * (1 - 1e-12));
        std::ostringstream s;
        s << "Time/Time step = " << dt << " s: Time/End time = " << end_time
          << " s takes about " << n_estimated
          << " steps, more than Time/Maximum steps = " << maximum_steps
          << ". Use a larger step or 'auto', or raise Time/Maximum steps to "
             "insist.";
        AssertThrow(maximum_steps == 0 || n_estimated <= maximum_steps,
                    dealii::ExcMessage(s.str()));
      }
      // The deformation may shorten the step (StepSizeControl); a given
      // step counts as that fraction of the stable one.
      step_control.initialize(mesh,
                              stable_step,
                              cell_omega2,
                              dt,
                              dt / stable_step.combined);
      smallest_dt = dt;

      // Initial forces (zero at rest, but computed for consistency).
      displacement.update_ghost_values();
      compute_forces<true>(dt);
      print_setup_report();
    }

    // ---------------------------------------------------------------------
    // Forces: bulk cells, then cohesive faces
    // ---------------------------------------------------------------------

    template <bool with_energy>
    void
    Simulation::compute_forces(const double step)
    {
      const auto    start = std::chrono::steady_clock::now();
      const double *u     = displacement.begin();
      double       *f     = force.begin();
      force               = 0;

      // Deformation gradient F = I + sum_a u_a (x) grad_X N_a per triangle,
      // and with it the largest bulk eigenvalue of the deformed cells, for
      // the step control (theory.md).
      const auto deformation =
        bulk_forces.update_deformation(mesh,
                                       u,
                                       [this](const unsigned int c,
                                              const double      *Fc) {
                                         return step_control.omega2(c, Fc);
                                       });
      const unsigned int inverted_cell       = deformation.inverted_cell;
      const double       omega2              = deformation.omega2;
      worst_cell                             = deformation.worst_cell;
      constexpr unsigned int numbers_invalid = Material::BulkForces::invalid;

      // An inverted cell (det F <= 0, or not finite) ends the run on every
      // process, with where and when. One reduction per step, which also
      // tells every process whether any has contact to correct from the next
      // step on and gives the largest eigenvalue.
      const std::array<double, 2> local = {
        {double(int(inverted_cell != numbers_invalid) |
                (contact && contact->active() ? 2 : 0)),
         omega2}};
      std::array<double, 2> global;
      dealii::Utilities::MPI::max(dealii::ArrayView<const double>(local.data(),
                                                                  2),
                                  comm,
                                  dealii::ArrayView<double>(global.data(), 2));
      const int flags = static_cast<int>(global[0]);
      contact_active  = flags & 2;
      bulk_omega2     = global[1];
      if (omega2 < bulk_omega2)
        worst_cell = numbers_invalid; // another process has it
      if (flags & 1)
        report_inverted_cell(inverted_cell);

      // Stress by each phase's law, on its contiguous batch of cells; then
      // f_a -= A P grad N_a.
      energy_local.viscous +=
        bulk_forces.update_stresses(mesh, step, heat.get());
      bulk_forces.add_internal_forces(mesh, f);

      const auto cells_done = std::chrono::steady_clock::now();
      cell_seconds += std::chrono::duration<double>(cells_done - start).count();

      // Cohesive faces (Cohesive::CohesiveForces); the pairs that failed
      // are handed over to contact.
      const auto faces =
        cohesive_forces.add_forces<with_energy>(mesh, *cohesive, u, f);
      if (contact)
        for (const auto &[k, pair] : cohesive_forces.new_failures())
          contact->register_failed_pair(k, pair);
      energy_local.contact_loss += faces.released;
      if (with_energy)
        energy_local.cohesive_recoverable = faces.recoverable;
      face_seconds += std::chrono::duration<double>(
                        std::chrono::steady_clock::now() - cells_done)
                        .count();
      force.compress(dealii::VectorOperation::add);
    }

    template void
    Simulation::compute_forces<true>(const double);
    template void
    Simulation::compute_forces<false>(const double);

    // ---------------------------------------------------------------------
    // The central-difference step
    // ---------------------------------------------------------------------

    void
    Simulation::make_one_step(const bool with_energy, const double stop_time)
    {
      const auto        step_start   = std::chrono::steady_clock::now();
      const std::size_t n_owned      = mesh.inverse_mass.size();
      const double     *inverse_mass = mesh.inverse_mass.data();
      double           *u            = displacement.begin();
      double           *v            = velocity.begin();
      const double     *f            = force.begin();
      // The step: dt, or what is left before the stop time.
      const double remaining = stop_time - current_time;
      const double dt =
        remaining < this->dt * (1 + 1e-9) ? remaining : this->dt;
      const double t_new = current_time + dt;

      // v^{n+1/2} = v^n + dt/2 a^n ;  u^{n+1} = u^n + dt v^{n+1/2}
      const double half_dt = 0.5 * dt;
      for (std::size_t i = 0; i < n_owned; ++i)
        {
          v[i] += half_dt * f[i] * inverse_mass[i];
          u[i] += dt * v[i];
        }
      // Prescribed motion: bottom fixed, top at the exact ramp displacement.
      for (const unsigned int i : mesh.fixed_dofs)
        u[i] = v[i] = 0;
      const double         u_top  = loading.displacement(t_new);
      std::vector<double> &du_top = top_increment;
      for (unsigned int k = 0; k < mesh.top_dofs.size(); ++k)
        {
          const unsigned int i = mesh.top_dofs[k];
          du_top[k]            = u_top - u[i] + dt * v[i];
          u[i]                 = u_top;
          v[i]                 = du_top[k] / dt; // the motion of this step
        }
      double support_impulse =
        hold_at_supports(dt, loading.displacement(current_time), u_top);
      displacement.update_ghost_values();

      // Contact: correct the predicted motion by impulses so that failed
      // faces and free surfaces do not interpenetrate (doc/contact.md).
      if (contact)
        {
          const auto contact_start = std::chrono::steady_clock::now();
          if (contact_active)
            {
              Contact::StepState state;
              state.time_step    = dt;
              state.displacement = &displacement;
              state.velocity     = &velocity;
              state.force        = &force;
              state.inverse_mass = &mesh.free_inverse_mass;
              contact->correct(state, contact_scratch);
              contact_sweeps += contact->last_sweeps();
              const auto &ledger = contact->step_ledger();
              // what the contact pushed on the top nodes the impactor
              // pushes back
              for (const auto &[i, impulse] : ledger.boundary_impulses)
                if (top_slot.find(i) != top_slot.end())
                  support_impulse -= impulse;
              for (unsigned int t = 0; t < 3; ++t)
                energy_local.friction[t] += ledger.friction.work[t];
              energy_local.contact_loss += ledger.normal_loss;
              max_penetration_local = std::max(max_penetration_local,
                                               contact->last_max_penetration());
              if (heat)
                for (const auto &h : contact->heat())
                  heat->add_node_heat(h.dof, h.heat);
              // the corrections must not push nodes through the supports
              support_impulse +=
                hold_at_supports(dt,
                                 loading.displacement(current_time),
                                 u_top,
                                 &contact->touched_dofs(),
                                 contact->largest_correction());
              displacement.update_ghost_values();
            }
          contact_seconds += std::chrono::duration<double>(
                               std::chrono::steady_clock::now() - contact_start)
                               .count();
        }

      if (with_energy)
        compute_forces<true>(dt);
      else
        compute_forces<false>(dt);

      // v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}
      for (std::size_t i = 0; i < n_owned; ++i)
        v[i] += half_dt * f[i] * inverse_mass[i];
      for (const unsigned int i : mesh.fixed_dofs)
        v[i] = 0;

      // Reaction r = m a_prescribed - f on the top; external work by the
      // trapezoidal rule over the displacement increment.
      const double a_top = loading.acceleration(t_new);
      const double v_top = loading.velocity(t_new);
      double       work  = 0;
      for (unsigned int k = 0; k < mesh.top_dofs.size(); ++k)
        {
          const unsigned int i = mesh.top_dofs[k];
          // m a = f + r
          const double reaction = mesh.mass.local_element(i) * a_top - f[i];
          work += 0.5 * du_top[k] * (top_reaction[k] + reaction);
          top_reaction[k] = reaction;
          v[i]            = v_top;
        }
      // The impulses of the impactor (at its nodes through contact, on
      // other nodes at its face) do the work J v_top; for the nominal stress
      // they are averaged over the last steps, since a single step's
      // impulse over dt is not a force.
      const double v_plane = (u_top - loading.displacement(current_time)) / dt;
      energy_local.external_work += work + support_impulse * v_plane;
      support_impulses[n_steps % support_window] = {support_impulse, dt};

      // Thermal step with the heat of the steps since the last one
      // (operator splitting); the cell temperatures feed the WLF shift of the
      // following mechanical steps.
      if (heat && heat->advance(dt))
        heat->cell_temperatures(bulk_forces.temperatures());
      current_time = t_new;
      ++n_steps;
      adapt_time_step();
      step_seconds += std::chrono::duration<double>(
                        std::chrono::steady_clock::now() - step_start)
                        .count();
    }

    double
    Simulation::hold_at_supports(const double                     dt,
                                 const double                     u_top_old,
                                 const double                     u_top_new,
                                 const std::vector<unsigned int> *only,
                                 const double                     reach)
    {
      // The impactor face y = L + u_top(t) and the anvil y = 0 are rigid,
      // frictionless planes. A free node that the predictor carried through
      // one of them is stopped there by an impulse on its y component (the
      // same hold rule as contact: g^{n+1} >= min(0, g^n)). The impactor's
      // share (returned: its impulse on the specimen, N s/m) is part of its
      // reaction and work; what the node loses beyond the work of the plane
      // is booked in contact_loss.
      const double  L       = geometry.side_length;
      const double  top_old = L + u_top_old, top_new = L + u_top_new;
      const double  v_plane = (u_top_new - u_top_old) / dt;
      double       *u = displacement.begin(), *v = velocity.begin();
      const double *f           = force.begin();
      double        impulse_top = 0, loss = 0;
      const auto    hold = [&](const unsigned int i, const double Y) {
        const double y = Y + u[i], y_old = y - dt * v[i];
        double       du = 0, plane_velocity = 0;
        bool         at_top = false;
        if (top_new - y < std::min(0., top_old - y_old))
          {
            du             = (top_new - y) - std::min(0., top_old - y_old);
            plane_velocity = v_plane;
            at_top         = true;
          }
        else if (y < std::min(0., y_old))
          du = std::min(0., y_old) - y;
        else
          return;
        const double v_old = v[i] - dt * f[i] * mesh.inverse_mass[i];
        const double J     = mesh.mass.local_element(i) * du / dt;
        v[i] += du / dt;
        u[i] += du;
        // work of J on the node, J (v^{n+1/2,+} + v^{n-1/2,+})/2
        loss += J * plane_velocity - 0.5 * J * (v[i] + v_old);
        if (at_top)
          impulse_top += J;
      };
      // A node farther than the band from both planes after the first pass
      // cannot be carried through one by a later correction shorter than
      // the band: then only the nodes within it are checked again.
      const double band = geometry.element_size;
      if (only == nullptr)
        {
          near_support.clear();
          for (unsigned int k = 0; k < support_nodes.size(); ++k)
            {
              const auto &[i, Y] = support_nodes[k];
              hold(i, Y);
              const double y = Y + u[i];
              if (y < band || top_new - y < band)
                near_support.push_back(k);
            }
        }
      else if (reach <= band)
        for (const unsigned int k : near_support)
          hold(support_nodes[k].first, support_nodes[k].second);
      else
        for (const unsigned int i : *only)
          if (i < support_y.size() && !std::isnan(support_y[i]))
            hold(i, support_y[i]);
      energy_local.contact_loss += loss;
      return impulse_top;
    }

    void
    Simulation::adapt_time_step()
    {
      const double target = step_control.step_for(bulk_omega2);
      // Steps on the levels dt0 0.95^k, so that a law that caches per-step
      // coefficients recomputes them seldom: the largest level below the
      // target, and back up only with 5 % room to spare. Changes of the
      // bound below 0.1 % are ignored: the bound itself (element
      // eigenvalue and Gershgorin estimates) is an upper bound with more
      // slack than that, and a step that follows round-off would be shorter
      // than dt0 from the first compression on.
      const double initial = step_control.initial_step();
      double       level   = initial;
      while (level > target * (1 + 1e-3) && level > 1e-6 * initial)
        level *= 0.95;
      if (level < dt * (1 - 1e-9) || level > dt * (1 + 1e-9))
        {
          if (level > dt && level * 1.05 > target)
            return; // not enough room to grow yet
          dt          = level;
          smallest_dt = std::min(smallest_dt, dt);
          ++n_step_changes;
        }
      if (dt < minimum_step_fraction * initial)
        {
          // (time, phase, x, y, ratio) of the worst cell
          std::vector<double> mine(5, std::numeric_limits<double>::quiet_NaN());
          if (worst_cell != ~0u)
            {
              const double worst_ratio =
                step_control.ratio(worst_cell,
                                   bulk_forces.deformation_gradient(
                                     worst_cell));
              const double *X = &mesh.cell_vertices[6 * worst_cell];
              mine            = {current_time,
                                 double(worst_cell >= mesh.phase_begin[1]),
                                 (X[0] + X[2] + X[4]) / 3,
                                 (X[1] + X[3] + X[5]) / 3,
                                 worst_ratio};
            }
          for (const auto &row : dealii::Utilities::MPI::all_gather(comm, mine))
            if (!std::isnan(row[2]))
              {
                std::ostringstream message;
                message << "At t = " << row[0] << " s the "
                        << (row[1] > 0 ? "grain" : "binder") << " cell at ("
                        << row[2] * 1e3 << ", " << row[3] * 1e3
                        << ") mm (reference position) is squeezed to about 1/"
                        << std::sqrt(row[4])
                        << " of its height, so that the stable step has "
                           "fallen below "
                        << minimum_step_fraction
                        << " of the initial one: the mesh cannot follow the "
                           "deformation there. A finer mesh may help.";
                throw StepFailure(message.str());
              }
        }
    }

    void
    Simulation::report_inverted_cell(const unsigned int cell) const
    {
      // (time, phase, x, y, det F) of this process's first inverted cell, or
      // a row of NaN
      std::vector<double> mine(5, std::numeric_limits<double>::quiet_NaN());
      if (cell != ~0u)
        {
          const double *X  = &mesh.cell_vertices[6 * cell];
          const double *Fc = bulk_forces.deformation_gradient(cell);
          mine             = {current_time,
                              double(cell >= mesh.phase_begin[1]),
                              (X[0] + X[2] + X[4]) / 3,
                              (X[1] + X[3] + X[5]) / 3,
                              Fc[0] * Fc[3] - Fc[1] * Fc[2]};
        }
      const auto all = dealii::Utilities::MPI::all_gather(comm, mine);
      for (const auto &row : all)
        if (!std::isnan(row[2]))
          {
            std::ostringstream message;
            message << "At t = " << row[0] << " s the "
                    << (row[1] > 0 ? "grain" : "binder") << " cell centred at ("
                    << row[2] * 1e3 << ", " << row[3] * 1e3
                    << ") mm is inverted (det F = " << row[4]
                    << "): the mesh cannot follow the deformation there. A "
                       "longer Loading/Ramp time, a lower Impact velocity or "
                       "a finer mesh may help.";
            throw StepFailure(message.str());
          }
      throw StepFailure("A cell is inverted (det F is not finite).");
    }
  } // namespace Solver
} // namespace pbx
