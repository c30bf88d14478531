// The run of Simulation: the main loop over the steps with the events of the
// postprocessors, the progress line, the state the postprocessors read, and
// the set-up report.

#include <pbx/base/output_format.h>
#include <pbx/base/parameter_file.h>
#include <pbx/cohesive/zone_criteria.h>
#include <pbx/microstructure/statistics.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace pbx
{
  namespace Solver
  {
    namespace
    {
      volatile std::sig_atomic_t interrupt_requested = 0;

      extern "C" void
      on_interrupt(int signal)
      {
        interrupt_requested = signal;
      }

      /**
       * Moves an output time @p next (s) past @p t (s) in steps of
       * @p interval (s). Within a thousand intervals one by one, as the
       * output times have always been accumulated; farther (an interval
       * far below the time step) it jumps to within one interval of @p t
       * first, and an interval below the resolution of the time moves it
       * just past @p t: then every step writes. (Adding the interval one
       * by one, an interval of 1e-30 s never got there.) @p interval > 0:
       * the parameters refuse a history interval of 0, and a field or
       * checkpoint interval of 0 never comes due.
       */
      void
      advance_output_time(double &next, const double interval, const double t)
      {
        const double infinity = std::numeric_limits<double>::infinity();
        if (next + 1000 * interval <= t)
          next += interval * std::floor((t - next) / interval);
        while (next <= t)
          {
            const double later = next + interval;
            next = later > next ? later : std::nextafter(t, infinity);
          }
      }
    } // namespace


    Energies
    Simulation::energies() const
    {
      // This process's share, then one reduction.
      Energies e;
      e.external_work        = energy_local.external_work;
      e.kinetic              = stepping.kinetic_energy();
      e.strain_energy        = bulk_forces.strain_energy(mesh);
      e.cohesive_recoverable = energy_local.cohesive_recoverable;
      e.fracture             = cohesive_forces.fracture_energy(mesh, *cohesive);
      for (unsigned int t = 0; t < 3; ++t)
        e.fracture[t] -= energy_local.initial_fracture[t];
      e.viscous      = energy_local.viscous;
      e.friction     = energy_local.friction;
      e.contact_loss = energy_local.contact_loss;
      e.thermal      = heat ? heat->total_heat() : 0.;
      return e.sum_over_processes(comm);
    }

    HistoryPoint
    Simulation::nominal_state() const
    {
      // One reduction: the two reactions, the integrals of P_xx, P_yy and
      // the cells' area change.
      const auto P = bulk_forces.integrated_stress_and_area_change(mesh);
      std::array<double, 5> sums = {
        {stepping.top_force(), stepping.bottom_force(), P[0], P[1], P[2]}};
      dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(sums),
                                  comm,
                                  dealii::ArrayView<double>(sums));
      const double t = stepping.time();
      const double L = geometry.side_length;
      // Compression positive: the platen pushes down (negative force), the
      // anvil up, and a compressed cell has P_yy < 0.
      // (+ 0. turns the -0 of an unloaded specimen into 0)
      HistoryPoint point;
      point.time            = t;
      point.strain          = -loading.displacement(t) / L;
      point.stress          = -sums[3] / (L * L) + 0.;
      point.top_reaction    = -sums[0] / L + 0.;
      point.bottom_reaction = sums[1] / L + 0.;
      point.lateral_stress  = -sums[2] / (L * L) + 0.;
      point.area_change     = sums[4] / (L * L) + 0.;
      return point;
    }

    std::array<unsigned int, 3>
    Simulation::failed_faces() const
    {
      const std::array<unsigned int, 3> local =
        cohesive_forces.count_failed(mesh);
      std::array<unsigned int, 3> global;
      dealii::Utilities::MPI::sum(dealii::ArrayView<const unsigned int>(local),
                                  comm,
                                  dealii::ArrayView<unsigned int>(global));
      return global;
    }

    double
    Simulation::max_contact_penetration() const
    {
      return dealii::Utilities::MPI::max(stepping.statistics().max_penetration,
                                         comm);
    }

    // ---------------------------------------------------------------------
    // Set-up report: mesh, phases, time step and cohesive-zone criteria
    // ---------------------------------------------------------------------

    void
    Simulation::print_setup_report() const
    {
      const auto precision = [this](const double x) {
        return test_mode ? rounded(x, 4) : x;
      };
      const double       h       = geometry.element_size;
      const double       dt      = stepping.time_step();
      const unsigned int n_cells = tria.n_global_active_cells();
      unsigned int n_grain_local = mesh.phase_begin[2] - mesh.phase_begin[1];
      const unsigned int n_grain =
        dealii::Utilities::MPI::sum(n_grain_local, comm);
      const unsigned int n_faces =
        dealii::Utilities::MPI::sum(mesh.n_faces, comm);
      const unsigned int n_periodic =
        dealii::Utilities::MPI::sum(mesh.n_periodic_faces, comm);
      std::array<unsigned int, 3> type_count_local = {{0, 0, 0}}, type_count;
      for (const unsigned char t : mesh.face_type)
        ++type_count_local[t];
      dealii::Utilities::MPI::sum(dealii::ArrayView<const unsigned int>(
                                    type_count_local),
                                  comm,
                                  dealii::ArrayView<unsigned int>(type_count));

      pcout << "pbx-cfem: " << microstructure->description() << ", "
            << (loading.confined ? "confined" : "unconfined")
            << (loading.stuck_top ? ", top stuck in x" : "")
            << ", V0 = " << loading.impact_velocity << " m/s\n"
            << "  mesh: " << geometry.n_squares << " x " << geometry.n_squares
            << " crossed squares, h = " << h * 1e6 << " um, " << n_cells
            << " triangles";
      if (!test_mode)
        pcout << " on " << dealii::Utilities::MPI::n_mpi_processes(comm)
              << " process(es)";
      pcout << "\n"
            << "  grain area fraction on the mesh: "
            << precision(double(n_grain) / n_cells) << "\n"
            << "  cohesive faces: " << n_faces << " (grain " << type_count[0]
            << ", matrix " << type_count[1] << ", interface " << type_count[2]
            << "; periodic " << n_periodic << ")\n";

      pcout << "  stable step: bulk " << precision(stable_step.bulk * 1e9)
            << " ns, cohesive " << precision(stable_step.cohesive * 1e9)
            << " ns, combined " << precision(stable_step.combined * 1e9)
            << " ns (limited by the " << stable_step.limited_by()
            << " stiffness; h/c_d = "
            << precision(stable_step.wave_transit * 1e9) << " ns)\n"
            << "  time step: " << precision(dt * 1e9) << " ns"
            << (requested_time_step == "auto" ?
                  " (auto, safety factor " + format(safety_factor) + ")" :
                  std::string(" (given)"))
            << ", about " << std::ceil(end_time / dt) << " steps\n";
      // Element-size criteria for cohesive surfaces (Cohesive::ZoneCriteria)
      pcout << "  cohesive-zone criteria at h = " << h * 1e6 << " um:\n";
      for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
        {
          // Modulus of the bulk beside the surface: the softer phase for
          // the zone length, the stiffer one for the stiffness ratio.
          const auto  &a    = *phases[t == Cohesive::matrix ? 0 : 1].law;
          const auto  &b    = *phases[t == Cohesive::grain ? 1 : 0].law;
          const auto  &soft = a.youngs_modulus() <= b.youngs_modulus() ? a : b;
          const double E_stiff =
            std::max(a.youngs_modulus(), b.youngs_modulus());
          const auto criteria =
            Cohesive::zone_criteria(cohesive->law(t).parameters(),
                                    soft.youngs_modulus(),
                                    soft.poissons_ratio(),
                                    E_stiff,
                                    h);
          pcout << "    " << std::setw(9) << std::left << Cohesive::type_name(t)
                << std::right << " zone length "
                << precision(criteria.zone_length * 1e6)
                << " um = " << precision(criteria.zone_elements) << " h "
                << (criteria.resolved() ? "(resolved)" :
                                          "(NOT resolved: refine)")
                << ", E/(K0 h) = " << precision(criteria.stiffness_ratio) << " "
                << (criteria.stiff_enough() ? "(ok)" :
                                              "(large: the surfaces soften "
                                              "the bulk; lower eta0 or h)")
                << "\n";
        }
      pcout << std::flush;
    }

    // ---------------------------------------------------------------------
    // Output
    // ---------------------------------------------------------------------

    double
    Simulation::max_temperature() const
    {
      return heat ? heat->hot_spot_statistics().max_temperature :
                    loading.initial_temperature;
    }

    // ---------------------------------------------------------------------
    // The run
    // ---------------------------------------------------------------------

    void
    Simulation::advance_to(const double time)
    {
      stepping.advance_to(time);
    }

    void
    Simulation::output_history_row()
    {
      const Postprocess::HistoryRow row = {nominal_state(), energies()};
      history_points.push_back(row.point);
      for (const auto &p : postprocessors)
        p->history_row(*this, row);
    }

    void
    Simulation::output_fields()
    {
      stepping.update_ghost_values();
      for (const auto &p : postprocessors)
        p->fields(*this, schedule.field_cycle);
      ++schedule.field_cycle;
      schedule.last_field_time = stepping.time();
    }

    void
    Simulation::write_microstructure() const
    {
      if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      std::filesystem::create_directories(output_directory);
      const auto statistics =
        Microstructure::measure_statistics(*microstructure,
                                           geometry.side_length,
                                           geometry.element_size);
      Microstructure::write_statistics_csv(statistics,
                                           output_directory +
                                             "/microstructure.csv");
      Microstructure::write_phase_png(*microstructure,
                                      geometry.side_length,
                                      std::min(1000u, 10 * geometry.n_squares),
                                      output_directory + "/microstructure.png");
      Microstructure::print_statistics(statistics, std::cout);
    }

    // ---------------------------------------------------------------------
    // Checkpoints
    // ---------------------------------------------------------------------

    namespace
    {
      double
      wall_clock()
      {
        return std::chrono::duration<double>(
                 std::chrono::steady_clock::now().time_since_epoch())
          .count();
      }
    } // namespace

    void
    Simulation::write_checkpoint() const
    {
      Checkpoint::Writer writer;
      writer.part("time stepping");
      stepping.save(writer);
      writer.part("bulk");
      bulk_forces.save(writer);
      writer.part("cohesive faces");
      cohesive_forces.save(writer);
      writer.part("contact");
      if (contact)
        contact->save(writer);
      writer.part("heat");
      if (heat)
        heat->save(writer);
      writer.part("run");
      writer.put(energy_local);
      writer.put(history_points);
      OutputSchedule now = schedule;
      now.earlier_wall_time += wall_clock() - loop_start_wall;
      writer.put(now);
      for (unsigned int i = 0; i < postprocessors.size(); ++i)
        {
          writer.part("postprocessor " + postprocessor_names[i]);
          postprocessors[i]->save(*this, writer);
        }
      Checkpoint::Info info;
      info.version     = Checkpoint::format_version;
      info.n_processes = dealii::Utilities::MPI::n_mpi_processes(comm);
      info.time        = stepping.time();
      info.step        = stepping.step_number();
      info.parameters  = prm_text;
      Checkpoint::write(checkpoint_file(), writer, info, comm);
    }

    namespace
    {
      /**
       * Call @p load, which reads this process's parts, on every process;
       * what it throws on one is thrown on all, with that process's message
       * (a checkpoint that does not fit fails on the process whose part does
       * not, and the others must not wait for it in a collective call).
       */
      template <typename Load>
      void
      load_on_every_process(const Load &load, const MPI_Comm comm)
      {
        std::string problem;
        try
          {
            load();
          }
        catch (const dealii::ExceptionBase &e)
          {
            problem = message_of(e);
          }
        catch (const std::exception &e)
          {
            problem = e.what();
          }
        problem = Checkpoint::first_problem(problem, comm);
        AssertThrow(problem.empty(), dealii::ExcMessage(problem));
      }
    } // namespace

    void
    Simulation::load_checkpoint()
    {
      Checkpoint::Reader reader = Checkpoint::read(checkpoint_file(), comm);
      // The models first, all of them local; the postprocessors cut their
      // files back only when every process has its state.
      load_on_every_process(
        [&] {
          reader.part("time stepping");
          stepping.load(reader);
          reader.part("bulk");
          bulk_forces.load(reader);
          reader.part("cohesive faces");
          cohesive_forces.load(reader);
          reader.part("contact");
          if (contact)
            contact->load(reader);
          reader.part("heat");
          if (heat)
            heat->load(reader);
          reader.part("run");
          reader.get(energy_local);
          reader.get(history_points);
          reader.get(schedule);
        },
        comm);
      for (unsigned int i = 0; i < postprocessors.size(); ++i)
        load_on_every_process(
          [&] {
            reader.part("postprocessor " + postprocessor_names[i]);
            postprocessors[i]->load(*this, reader);
            if (i + 1 == postprocessors.size())
              reader.finish();
          },
          comm);
      if (postprocessors.empty())
        load_on_every_process([&] { reader.finish(); }, comm);
    }

    // ---------------------------------------------------------------------
    // The time loop
    // ---------------------------------------------------------------------

    void
    Simulation::run()
    {
      const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
      // The output folder and the parameter files, on process 0; a failure
      // stops every process alike.
      std::string problem;
      if (root)
        try
          {
            std::filesystem::create_directories(output_directory);
            std::ofstream(output_directory + "/parameters.prm")
              << (input_text.empty() ? prm_text : input_text);
            std::ofstream(output_directory + "/parameters_used.prm")
              << prm_text;
            if (access(output_directory.c_str(), W_OK | X_OK) != 0)
              problem = "cannot write into it";
            // A checkpoint of an earlier run in this folder is not this
            // run's.
            std::filesystem::remove(checkpoint_file());
            std::filesystem::remove(checkpoint_file() + ".tmp");
          }
        catch (const std::exception &e)
          {
            problem = e.what();
          }
      problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
      AssertThrow(problem.empty(),
                  dealii::ExcMessage("Output/Directory = " + output_directory +
                                     ": " + problem));
      write_microstructure();
      for (const auto &p : postprocessors)
        p->initialize(*this);
      schedule              = OutputSchedule();
      schedule.next_history = history_interval;
      schedule.next_field = field_interval > 0 ? field_interval : 2 * end_time;
      schedule.next_checkpoint =
        checkpoint_interval > 0 ? checkpoint_interval : 2 * end_time;
      loop_start_wall = wall_clock();
      output_history_row();
      output_fields();
      run_steps();
    }

    void
    Simulation::resume()
    {
      // (The constructor has checked that the folder can be written into.)
      load_checkpoint();
      loop_start_wall = wall_clock();
      pcout << "Resuming at t = " << stepping.time() << " s, step "
            << stepping.step_number() << ".\n";
      run_steps();
    }

    void
    Simulation::run_steps()
    {
      const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
      auto       previous_int  = std::signal(SIGINT, on_interrupt);
      auto       previous_term = std::signal(SIGTERM, on_interrupt);
      interrupt_requested      = 0;
      stopped_by               = 0;

      const bool   progress      = root && !test_mode && isatty(STDOUT_FILENO);
      const double start_time    = stepping.time();
      double       next_progress = 1.0;
      double       next_checkpoint_wall =
        checkpoint_wall_interval > 0 ? checkpoint_wall_interval : -1;
      bool         interrupted = false;
      const double tolerance   = 1e-9 * stepping.initial_time_step();
      std::string  stop_reason;
      try
        {
          while (stepping.time() < end_time - tolerance)
            {
              const double t  = stepping.time();
              const double dt = stepping.time_step();
              const bool   history_due =
                t + dt >= schedule.next_history - tolerance ||
                t + 2 * dt >= end_time;
              stepping.make_one_step(history_due, end_time);
              const double t_new = stepping.time();
              if (history_due)
                {
                  output_history_row();
                  advance_output_time(schedule.next_history,
                                      history_interval,
                                      t_new + tolerance);
                }
              if (t_new >= schedule.next_field - tolerance)
                {
                  output_fields();
                  advance_output_time(schedule.next_field,
                                      field_interval,
                                      t_new + tolerance);
                }
              const double elapsed = wall_clock() - loop_start_wall;
              if (progress && elapsed >= next_progress)
                {
                  const HistoryPoint p   = history_points.back();
                  const double       eta = elapsed * (end_time - t_new) /
                                     std::max(t_new - start_time, 1e-30);
                  std::cout
                    << "\r  step " << stepping.step_number()
                    << "  t = " << std::fixed << std::setprecision(3)
                    << t_new * 1e6 << " us  strain = " << std::setprecision(2)
                    << p.strain * 100 << " %  stress = " << std::setprecision(1)
                    << p.stress * 1e-6 << " MPa  ETA " << duration(eta)
                    << "    " << std::defaultfloat << std::flush;
                  next_progress = elapsed + 1.0;
                }
              if (!std::isfinite(history_points.back().stress))
                throw StepFailure(
                  "The solution is no longer finite at step " +
                  std::to_string(stepping.step_number()) +
                  "; the time step may be too large for this scene.");
              bool checkpoint_due =
                t_new >= schedule.next_checkpoint - tolerance;
              if (checkpoint_due)
                advance_output_time(schedule.next_checkpoint,
                                    checkpoint_interval,
                                    t_new + tolerance);
              if (stepping.step_number() % 64 == 0)
                {
                  // One reduction for the signals and the wall clock.
                  std::array<int, 2> flags = {
                    {int(interrupt_requested),
                     next_checkpoint_wall > 0 &&
                       elapsed >= next_checkpoint_wall}};
                  dealii::Utilities::MPI::max(dealii::ArrayView<const int>(
                                                flags),
                                              comm,
                                              dealii::ArrayView<int>(flags));
                  stopped_by = flags[0];
                  if (flags[1])
                    {
                      checkpoint_due       = true;
                      next_checkpoint_wall = elapsed + checkpoint_wall_interval;
                    }
                  if (stopped_by != 0)
                    {
                      interrupted    = true;
                      checkpoint_due = Checkpoint::available();
                    }
                }
              if (checkpoint_due)
                try
                  {
                    write_checkpoint();
                  }
                catch (const dealii::ExceptionBase &e)
                  {
                    // Thrown on every process alike; the run goes on.
                    pcout << "\nWarning: no checkpoint at t = "
                          << stepping.time() << " s: " << message_of(e) << "\n";
                  }
              if (interrupted)
                break;
            }
        }
      catch (const StepFailure &failure)
        {
          // Everything so far is written as for an interruption; the error
          // follows.
          interrupted = true;
          stop_reason = failure.what();
        }
      if (progress)
        std::cout << "\n";
      if (interrupted && stop_reason.empty())
        {
          pcout << "\nInterrupted at t = " << stepping.time()
                << " s: writing the results so far"
                << (Checkpoint::available() ?
                      "; pbx-cfem --resume " + output_directory +
                        " goes on from here.\n" :
                      std::string(".\n"));
          output_history_row();
        }
      if (schedule.last_field_time < stepping.time())
        output_fields();
      std::signal(SIGINT, previous_int);
      std::signal(SIGTERM, previous_term);

      Postprocess::RunEnd end;
      end.interrupted = interrupted;
      end.stop_reason = stop_reason;
      end.wall_time =
        schedule.earlier_wall_time + wall_clock() - loop_start_wall;
      for (const auto &p : postprocessors)
        p->finish(*this, end);
      if (!stop_reason.empty())
        {
          std::ostringstream where;
          where << " The results up to t = " << stepping.time() << " s are in "
                << output_directory << "/.";
          AssertThrow(false, dealii::ExcMessage(stop_reason + where.str()));
        }
      // A finished run has nothing to resume.
      if (!interrupted && root)
        std::filesystem::remove(checkpoint_file());
      if (!test_mode)
        pcout << "results in " << output_directory << "/\n";
    }
  } // namespace Solver
} // namespace pbx
