// The run driver of Simulation: the loop over steps with its history, field
// and summary output, the progress line and the set-up report.

#include <pbx/base/atomic_file.h>
#include <pbx/microstructure/statistics.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/numerics/data_out.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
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

      /** Round to @p digits significant digits (for test output). */
      double
      rounded(const double x, const int digits)
      {
        if (x == 0 || !std::isfinite(x))
          return x;
        const double scale =
          std::pow(10., digits - 1 - std::floor(std::log10(std::abs(x))));
        return std::round(x * scale) / scale;
      }

      /** Element-wise sum of a vector over all processes. */
      std::vector<unsigned int>
      sum_over_processes(std::vector<unsigned int> v, const MPI_Comm comm)
      {
        MPI_Allreduce(MPI_IN_PLACE,
                      v.data(),
                      v.size(),
                      MPI_UNSIGNED,
                      MPI_SUM,
                      comm);
        return v;
      }

      /** A number with the stream's default (6-digit) precision. */
      std::string
      format(const double x)
      {
        std::ostringstream s;
        s << x;
        return s.str();
      }

      std::string
      duration(const double seconds)
      {
        std::ostringstream s;
        if (seconds < 120)
          s << std::fixed << std::setprecision(0) << seconds << " s";
        else
          s << std::fixed << std::setprecision(1) << seconds / 60 << " min";
        return s.str();
      }
    } // namespace


    Energies
    Simulation::energies() const
    {
      // This process's share, then one reduction.
      Energies e;
      e.external_work = energy_local.external_work;
      const double *v = velocity.begin();
      for (std::size_t i = 0; i < mesh.inverse_mass.size(); ++i)
        e.kinetic += 0.5 * v[i] * v[i] / mesh.inverse_mass[i];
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
      double force_y = 0;
      for (const double r : top_reaction)
        force_y += r;
      // the impactor's impulses, averaged over the last steps
      double impulse = 0, duration = 0;
      for (const auto &[j, dt_j] : support_impulses)
        {
          impulse += j;
          duration += dt_j;
        }
      if (duration > 0)
        force_y += impulse / duration;
      force_y        = dealii::Utilities::MPI::sum(force_y, comm);
      const double L = geometry.side_length;
      // Compression positive: the platen pushes down (negative reaction).
      return {current_time,
              -loading.displacement(current_time) / L,
              -force_y / L};
    }

    std::array<unsigned int, 3>
    Simulation::failed_faces() const
    {
      const auto                counts = cohesive_forces.count_failed(mesh);
      std::vector<unsigned int> local(counts.begin(), counts.end());
      const auto                global = sum_over_processes(local, comm);
      return {{global[0], global[1], global[2]}};
    }

    double
    Simulation::max_contact_penetration() const
    {
      return dealii::Utilities::MPI::max(max_penetration_local, comm);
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
      const double       L = geometry.side_length, h = geometry.element_size;
      const unsigned int n_cells = tria.n_global_active_cells();
      unsigned int n_grain_local = mesh.phase_begin[2] - mesh.phase_begin[1];
      const unsigned int n_grain =
        dealii::Utilities::MPI::sum(n_grain_local, comm);
      const unsigned int n_faces =
        dealii::Utilities::MPI::sum(mesh.n_faces, comm);
      const unsigned int n_periodic =
        dealii::Utilities::MPI::sum(mesh.n_periodic_faces, comm);
      std::vector<unsigned int> type_count_local(3, 0);
      for (const unsigned char t : mesh.face_type)
        ++type_count_local[t];
      const auto type_count = sum_over_processes(type_count_local, comm);

      pcout << "pbx-cfem: " << microstructure->description() << ", "
            << (loading.confined ? "confined" : "unconfined")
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

      // Element-size criteria for cohesive surfaces (doc/theory.md):
      // resolution of the cohesive zone, l_cz = 9 pi/32 E' Phi0 / T_max^2
      // (E' = E/(1-nu^2)), needs l_cz / h >= 3; stiffness reduction by the
      // compliance of intact surfaces, E/(K0 h) <= 0.1 (under 10 % softer).
      pcout << "  cohesive-zone criteria at h = " << h * 1e6 << " um:\n";
      for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
        {
          // Modulus of the bulk beside the surface: the softer phase for
          // the zone length, the stiffer one for the stiffness ratio.
          const auto  &a = *phases[t == Cohesive::matrix ? 0 : 1].law;
          const auto  &b = *phases[t == Cohesive::grain ? 1 : 0].law;
          const double E_soft =
            std::min(a.youngs_modulus(), b.youngs_modulus());
          const double E_stiff =
            std::max(a.youngs_modulus(), b.youngs_modulus());
          const double nu_soft = 0.25; // E' ~ E/(1-nu^2): 0.25 is conservative
          const auto  &p       = cohesive->law(t).parameters();
          const double l_cz = 9 * M_PI / 32 * E_soft / (1 - nu_soft * nu_soft) *
                              p.fracture_energy() /
                              (p.maximum_traction * p.maximum_traction);
          const double ratio = E_stiff / (p.initial_stiffness() * h);
          pcout << "    " << std::setw(9) << std::left << Cohesive::type_name(t)
                << std::right << " zone length " << precision(l_cz * 1e6)
                << " um = " << precision(l_cz / h) << " h "
                << (l_cz / h >= 3 ? "(resolved)" : "(NOT resolved: refine)")
                << ", E/(K0 h) = " << precision(ratio) << " "
                << (ratio <= 0.1 ? "(ok)" :
                                   "(large: the surfaces soften "
                                   "the bulk; lower eta0 or h)")
                << "\n";
        }
      (void)L;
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

    void
    Simulation::write_history_row(std::ostream &stress_strain,
                                  std::ostream &energy)
    {
      const HistoryPoint point = nominal_state();
      const Energies     e     = energies();
      history_points.push_back(point);
      if (friction_onset_strain < 0 &&
          e.friction[0] + e.friction[1] + e.friction[2] > 0)
        friction_onset_strain = point.strain;
      if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      stress_strain << point.time << ',' << point.strain << ',' << point.stress
                    << '\n';
      energy << current_time << ',' << e.external_work << ',' << e.kinetic
             << ',' << e.strain_energy << ',' << e.cohesive_recoverable << ','
             << e.fracture[0] << ',' << e.fracture[1] << ',' << e.fracture[2]
             << ',' << e.viscous << ',' << e.friction[0] << ',' << e.friction[1]
             << ',' << e.friction[2] << ',' << e.contact_loss << ','
             << e.thermal << ',' << e.residual() << '\n';
      stress_strain.flush();
      energy.flush();
    }

    void
    Simulation::write_fields(const unsigned int cycle)
    {
      displacement.update_ghost_values();
      velocity.update_ghost_values();
      const unsigned int    n_active = tria.n_active_cells();
      dealii::Vector<float> phase(n_active), von_mises(n_active), sxx(n_active),
        syy(n_active), sxy(n_active), damage(n_active), temperature(n_active),
        viscous(n_active);
      for (unsigned int c = 0; c < mesh.n_cells; ++c)
        {
          const unsigned int i  = mesh.cell_active_index[c];
          const double      *Fc = bulk_forces.deformation_gradient(c),
                       *Pc      = bulk_forces.stress(c);
          const double J        = Fc[0] * Fc[3] - Fc[1] * Fc[2];
          // Cauchy stress sigma = P F^T / J, in-plane components.
          const double s00 = (Pc[0] * Fc[0] + Pc[1] * Fc[1]) / J;
          const double s11 = (Pc[2] * Fc[2] + Pc[3] * Fc[3]) / J;
          const double s01 = (Pc[0] * Fc[2] + Pc[1] * Fc[3]) / J;
          sxx[i]           = s00;
          syy[i]           = s11;
          sxy[i]           = s01;
          von_mises[i] =
            std::sqrt(s00 * s00 - s00 * s11 + s11 * s11 + 3 * s01 * s01);
          phase[i]       = (c >= mesh.phase_begin[1]) ? 1 : 0;
          temperature[i] = bulk_forces.temperatures()[c];
          viscous[i]     = bulk_forces.cumulative_dissipation()[c];
        }
      for (unsigned int k = 0; k < mesh.n_faces; ++k)
        {
          const double d = cohesive_forces.damage(mesh, *cohesive, k);
          for (unsigned int s = 0; s < 2; ++s)
            if (mesh.face_cells[2 * k + s] >= 0)
              {
                const unsigned int i =
                  mesh.cell_active_index[mesh.face_cells[2 * k + s]];
                damage[i] = std::max<float>(damage[i], d);
              }
        }

      dealii::DataOut<2> data_out;
      data_out.attach_dof_handler(dof_handler);
      std::vector<
        dealii::DataComponentInterpretation::DataComponentInterpretation>
        vector_interpretation(
          2,
          dealii::DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(displacement,
                               std::vector<std::string>(2, "displacement"),
                               dealii::DataOut<2>::type_dof_data,
                               vector_interpretation);
      data_out.add_data_vector(velocity,
                               std::vector<std::string>(2, "velocity"),
                               dealii::DataOut<2>::type_dof_data,
                               vector_interpretation);
      data_out.add_data_vector(phase, "phase");
      if (heat)
        heat->add_to_data_out(data_out);
      else
        data_out.add_data_vector(temperature, "temperature");
      data_out.add_data_vector(sxx, "stress_xx");
      data_out.add_data_vector(syy, "stress_yy");
      data_out.add_data_vector(sxy, "stress_xy");
      data_out.add_data_vector(von_mises, "von_mises");
      data_out.add_data_vector(damage, "damage");
      data_out.add_data_vector(viscous, "viscous_dissipation_density");
      data_out.build_patches();
      dealii::DataOutBase::VtkFlags flags(
        current_time,
        cycle,
        true,
        dealii::DataOutBase::VtkFlags::best_speed);
      data_out.set_flags(flags);
      const std::string name =
        data_out.write_vtu_with_pvtu_record(output_directory + "/",
                                            "solution",
                                            cycle,
                                            comm,
                                            4);
      solution_records.emplace_back(current_time, name);
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ostringstream pvd;
          dealii::DataOutBase::write_pvd_record(pvd, solution_records);
          write_atomically(output_directory + "/solution.pvd", pvd.str());
        }
      write_cracks(cycle);
      if (heat)
        {
          std::ofstream histogram;
          if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
            {
              histogram.open(output_directory + "/temperature_histogram.csv",
                             cycle == 0 ? std::ios::out : std::ios::app);
              histogram << std::setprecision(10);
              if (cycle == 0)
                histogram << Heat::TemperatureField::histogram_header() << '\n';
            }
          heat->write_histogram(histogram, current_time);
        }
    }

    void
    Simulation::write_cracks(const unsigned int cycle)
    {
      // Failed faces as line cells in the current configuration (mid-surface
      // of the two sides), with their interface type. One ASCII VTU piece per
      // process and a PVTU record.
      const double      *u     = displacement.begin();
      const unsigned int rank  = dealii::Utilities::MPI::this_mpi_process(comm);
      const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
      std::vector<unsigned int> failed;
      for (unsigned int k = 0; k < mesh.n_faces; ++k)
        if (cohesive_forces.face_failed(k))
          failed.push_back(k);
      const std::string stem =
        "cracks_" + dealii::Utilities::int_to_string(cycle, 4);
      {
        std::ofstream out(output_directory + "/" + stem + "." +
                          dealii::Utilities::int_to_string(rank, 4) + ".vtu");
        out << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
            << "<UnstructuredGrid>\n<Piece NumberOfPoints=\""
            << 2 * failed.size() << "\" NumberOfCells=\"" << failed.size()
            << "\">\n<Points>\n<DataArray type=\"Float64\" "
               "NumberOfComponents=\"3\" format=\"ascii\">\n";
        out << std::setprecision(9);
        for (const unsigned int k : failed)
          for (unsigned int pair = 0; pair < 2; ++pair)
            {
              const unsigned int *e = &mesh.face_dofs[8 * k + 4 * pair];
              out << mesh.face_vertices[4 * k + 2 * pair] +
                       0.5 * (u[e[0]] + u[e[2]])
                  << ' '
                  << mesh.face_vertices[4 * k + 2 * pair + 1] +
                       0.5 * (u[e[1]] + u[e[3]])
                  << " 0\n";
            }
        out << "</DataArray>\n</Points>\n<Cells>\n"
            << "<DataArray type=\"Int32\" Name=\"connectivity\" "
               "format=\"ascii\">\n";
        for (unsigned int i = 0; i < failed.size(); ++i)
          out << 2 * i << ' ' << 2 * i + 1 << '\n';
        out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" "
               "format=\"ascii\">\n";
        for (unsigned int i = 0; i < failed.size(); ++i)
          out << 2 * (i + 1) << '\n';
        out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
               "format=\"ascii\">\n";
        for (unsigned int i = 0; i < failed.size(); ++i)
          out << "3\n";
        out << "</DataArray>\n</Cells>\n<CellData Scalars=\"type\">\n"
            << "<DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n";
        for (const unsigned int k : failed)
          out << int(mesh.face_type[k]) << '\n';
        out << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n"
            << "</VTKFile>\n";
      }
      if (rank == 0)
        {
          std::ofstream out(output_directory + "/" + stem + ".pvtu");
          out << "<?xml version=\"1.0\"?>\n"
              << "<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\">\n"
              << "<PUnstructuredGrid GhostLevel=\"0\">\n"
              << "<PPoints><PDataArray type=\"Float64\" "
                 "NumberOfComponents=\"3\"/></PPoints>\n"
              << "<PCellData Scalars=\"type\"><PDataArray type=\"Int32\" "
                 "Name=\"type\"/></PCellData>\n";
          for (unsigned int r = 0; r < ranks; ++r)
            out << "<Piece Source=\"" << stem << "."
                << dealii::Utilities::int_to_string(r, 4) << ".vtu\"/>\n";
          out << "</PUnstructuredGrid>\n</VTKFile>\n";
          crack_records.emplace_back(current_time, stem + ".pvtu");
          std::ostringstream pvd;
          dealii::DataOutBase::write_pvd_record(pvd, crack_records);
          write_atomically(output_directory + "/cracks.pvd", pvd.str());
        }
    }

    void
    Simulation::write_summary(const double       wall_time,
                              const bool         interrupted,
                              const std::string &stop_reason) const
    {
      const auto failed = failed_faces();
      // faces handed to contact, node pairs and slave nodes in contact now
      std::vector<unsigned int> contact_counts(3, 0);
      if (contact)
        {
          const auto c      = contact->statistics();
          contact_counts[0] = c.faces;
          contact_counts[1] = c.closed_pairs;
          contact_counts[2] = c.closed_slaves;
        }
      contact_counts = sum_over_processes(contact_counts, comm);
      const double       max_penetration = max_contact_penetration();
      const Energies     e               = energies();
      std::ostringstream heat_summary;
      if (heat)
        heat->write_summary(heat_summary);
      else
        heat_summary << "max_temperature: " << loading.initial_temperature
                     << "\n";
      if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
        return;

      // Peak of the nominal stress and the pre-peak slope: least-squares
      // slope of stress against strain over the rows before the peak whose
      // stress lies between 20 % and 80 % of the peak.
      HistoryPoint peak{0, 0, 0};
      std::size_t  i_peak = 0;
      for (std::size_t i = 0; i < history_points.size(); ++i)
        if (history_points[i].stress > peak.stress)
          {
            peak   = history_points[i];
            i_peak = i;
          }
      double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
      for (std::size_t i = 0; i <= i_peak && i < history_points.size(); ++i)
        {
          const auto &p = history_points[i];
          if (p.stress >= 0.2 * peak.stress && p.stress <= 0.8 * peak.stress)
            {
              sx += p.strain;
              sy += p.stress;
              sxx += p.strain * p.strain;
              sxy += p.strain * p.stress;
              n += 1;
            }
        }
      const double slope = n >= 2 && (n * sxx - sx * sx) > 0 ?
                             (n * sxy - sx * sy) / (n * sxx - sx * sx) :
                             std::nan("");
      const double residual_relative =
        e.external_work != 0 ? e.residual() / e.external_work : 0;

      std::ostringstream s;
      s << "peak_stress: " << peak.stress << "\n"
        << "strain_at_peak: " << peak.strain << "\n"
        << "prepeak_slope: " << slope << "\n"
        << "friction_onset_strain: "
        << (friction_onset_strain < 0 ? std::string("none") :
                                        format(friction_onset_strain))
        << "\n"
        << heat_summary.str() << "failed_faces_grain: " << failed[0] << "\n"
        << "failed_faces_matrix: " << failed[1] << "\n"
        << "failed_faces_interface: " << failed[2] << "\n"
        << "contact_faces: " << contact_counts[0] << "\n"
        << "contact_closed_pairs: " << contact_counts[1] << "\n"
        << "contact_closed_nodes: " << contact_counts[2] << "\n"
        << "contact_max_penetration: " << max_penetration << "\n"
        << "contact_sweeps_per_step: "
        << static_cast<double>(contact_sweeps) / std::max(1u, n_steps) << "\n"
        << "energy_residual_relative: " << residual_relative << "\n"
        << "steps: " << n_steps << "\n"
        << "time_step: " << step_control.initial_step() << "\n"
        << "time_step_min: " << smallest_dt << "\n"
        << "time_step_changes: " << n_step_changes << "\n"
        << "end_time: " << current_time << "\n"
        << "interrupted: " << (interrupted ? "yes" : "no") << "\n"
        << (stop_reason.empty() ? std::string() :
                                  "stopped_by: " + stop_reason + "\n")
        << "wall_time: " << wall_time << "\n"
        << "step_time_ms: " << 1e3 * step_seconds / std::max(1u, n_steps)
        << "\n"
        << "cell_loop_ns_per_cell: "
        << 1e9 * cell_seconds / std::max(1u, n_steps) /
             std::max(1u, mesh.n_cells)
        << "\n"
        << "face_loop_ns_per_face: "
        << 1e9 * face_seconds / std::max(1u, n_steps) /
             std::max(1u, mesh.n_faces)
        << "\n"
        << "contact_ms_per_step: "
        << 1e3 * contact_seconds / std::max(1u, n_steps) << "\n";
      write_atomically(output_directory + "/summary.txt", s.str());

      if (test_mode)
        {
          std::cout << "summary:\n"
                    << "  peak_stress/MPa: " << rounded(peak.stress * 1e-6, 5)
                    << "\n  strain_at_peak/%: " << rounded(peak.strain * 100, 5)
                    << "\n  failed_faces: " << failed[0] << " " << failed[1]
                    << " " << failed[2] << "\n  steps: " << n_steps << "\n";
        }
      else
        std::cout << "\n" << s.str();
    }

    // ---------------------------------------------------------------------
    // The run
    // ---------------------------------------------------------------------

    void
    Simulation::advance_to(const double time)
    {
      while (current_time < time - 1e-9 * dt)
        make_one_step(current_time + 2 * dt >= time, time);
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

    void
    Simulation::run()
    {
      const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
      // The output folder and the history files, on process 0; a failure
      // stops every process alike.
      std::ofstream stress_strain, energy;
      std::string   problem;
      if (root)
        try
          {
            std::filesystem::create_directories(output_directory);
            std::ofstream(output_directory + "/parameters.prm")
              << (input_text.empty() ? prm_text : input_text);
            std::ofstream(output_directory + "/parameters_used.prm")
              << prm_text;
            stress_strain.open(output_directory + "/stress_strain.csv");
            energy.open(output_directory + "/energy.csv");
            if (!stress_strain || !energy)
              problem = "cannot write into it";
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
      if (root)
        {
          stress_strain << std::setprecision(10) << "time,strain,stress\n";
          energy << std::setprecision(10)
                 << "time,external_work,kinetic,strain_energy,"
                    "cohesive_recoverable,fracture_grain,fracture_matrix,"
                    "fracture_interface,viscous,friction_grain,"
                    "friction_matrix,friction_interface,contact_loss,thermal,"
                    "residual\n";
        }

      auto previous_int   = std::signal(SIGINT, on_interrupt);
      auto previous_term  = std::signal(SIGTERM, on_interrupt);
      interrupt_requested = 0;
      stopped_by          = 0;

      dealii::Timer timer;
      write_history_row(stress_strain, energy);
      unsigned int cycle = 0;
      write_fields(cycle++);

      const bool progress     = root && !test_mode && isatty(STDOUT_FILENO);
      double     next_history = history_interval;
      double next_field = field_interval > 0 ? field_interval : 2 * end_time;
      double next_progress_wall = 1.0;
      bool   interrupted        = false;
      const double tolerance    = 1e-9 * dt;
      std::string  stop_reason;
      try
        {
          while (current_time < end_time - tolerance)
            {
              const bool history_due =
                current_time + dt >= next_history - tolerance ||
                current_time + 2 * dt >= end_time;
              make_one_step(history_due, end_time);
              if (history_due)
                {
                  write_history_row(stress_strain, energy);
                  while (next_history <= current_time + tolerance)
                    next_history += history_interval;
                }
              if (current_time >= next_field - tolerance)
                {
                  write_fields(cycle++);
                  while (next_field <= current_time + tolerance)
                    next_field += field_interval;
                }
              if (progress && timer.wall_time() >= next_progress_wall)
                {
                  const HistoryPoint p       = history_points.back();
                  const double       elapsed = timer.wall_time();
                  const double eta = elapsed * (end_time / current_time - 1);
                  std::cout << "\r  step " << n_steps << "  t = " << std::fixed
                            << std::setprecision(3) << current_time * 1e6
                            << " us  strain = " << std::setprecision(2)
                            << p.strain * 100
                            << " %  stress = " << std::setprecision(1)
                            << p.stress * 1e-6 << " MPa  ETA " << duration(eta)
                            << "    " << std::defaultfloat << std::flush;
                  next_progress_wall = elapsed + 1.0;
                }
              if (n_steps % 64 == 0)
                {
                  stopped_by =
                    dealii::Utilities::MPI::max(int(interrupt_requested), comm);
                  if (stopped_by != 0)
                    {
                      interrupted = true;
                      break;
                    }
                }
              const HistoryPoint &last = history_points.back();
              if (!std::isfinite(last.stress))
                throw StepFailure(
                  "The solution is no longer finite at step " +
                  std::to_string(n_steps) +
                  "; the time step may be too large for this scene.");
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
          pcout << "\nInterrupted at t = " << current_time
                << " s: writing the results so far.\n";
          write_history_row(stress_strain, energy);
        }
      if (solution_records.empty() ||
          solution_records.back().first < current_time)
        write_fields(cycle++);
      std::signal(SIGINT, previous_int);
      std::signal(SIGTERM, previous_term);

      const Energies e = energies();
      if (test_mode)
        {
          pcout << "stress-strain (every 5th row): time/us, strain/%, "
                   "stress/MPa\n";
          for (std::size_t i = 0; i < history_points.size(); i += 5)
            pcout << "  " << rounded(history_points[i].time * 1e6, 6) << " "
                  << rounded(history_points[i].strain * 100, 6) + 0. << " "
                  << rounded(history_points[i].stress * 1e-6, 6) + 0. << "\n";
        }
      if (test_mode)
        pcout << "energies at t = " << rounded(current_time * 1e6, 6)
              << " us (J/m): external " << rounded(e.external_work, 5)
              << ", kinetic " << rounded(e.kinetic, 5) << ", strain "
              << rounded(e.strain_energy, 5) << ", cohesive "
              << rounded(e.cohesive_recoverable, 5) << ", fracture "
              << rounded(e.fracture[0] + e.fracture[1] + e.fracture[2], 5)
              << "\n";
      write_summary(timer.wall_time(), interrupted, stop_reason);
      if (!stop_reason.empty())
        {
          std::ostringstream where;
          where << " The results up to t = " << current_time << " s are in "
                << output_directory << "/.";
          AssertThrow(false, dealii::ExcMessage(stop_reason + where.str()));
        }
      if (!test_mode)
        pcout << "results in " << output_directory << "/\n";
    }
  } // namespace Solver
} // namespace pbx
