// The summary: summary.txt at the end of the run (written atomically), with
// the figures of the stress-strain curve, the hot spots, the cracks,
// contact, the ledger, the steps and their cost; in test mode, rounded
// figures on the screen.

#include <pbx/base/output_format.h>
#include <pbx/heat/temperature_field.h>
#include <pbx/postprocess/postprocessor.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <sstream>
#include <sys/resource.h>

namespace pbx
{
  namespace Postprocess
  {
    namespace
    {
      /** The area the cells share over L^2 at the peak and its largest value
       * over the run: confined specimens only (the free sides of an
       * unconfined one bound no area). */
      std::string
      overlap_lines(const Solver::Simulation &simulation,
                    const CurveFigures       &curve)
      {
        if (!simulation.get_loading().confined)
          return "overlap_at_peak: n/a\nlargest_overlap: n/a\n";
        double largest = 0;
        for (const auto &p : simulation.get_history())
          largest = std::max(largest, p.overlap());
        std::ostringstream s;
        s << "overlap_at_peak: " << curve.peak.overlap() << "\n"
          << "largest_overlap: " << largest << "\n";
        return s.str();
      }

      /** What the step's parts cost on the least and the most loaded
       * process (ms per step): their difference is the load imbalance,
       * which the more loaded process makes the others wait for inside
       * communication. Nothing on one process. */
      std::string
      balance_lines(const Solver::TimeStepping::Statistics &stats,
                    const unsigned int                      n_steps,
                    const MPI_Comm                          comm)
      {
        const std::array<std::pair<const char *, double>, 4> parts = {
          {{"cell_loop", stats.cell_seconds},
           {"face_loop", stats.face_seconds},
           {"contact", stats.contact_seconds},
           {"communication", stats.communication_seconds}}};
        std::ostringstream s;
        if (dealii::Utilities::MPI::n_mpi_processes(comm) == 1)
          return s.str();
        for (const auto &[name, seconds] : parts)
          {
            const double ms = 1e3 * seconds / n_steps;
            s << name << "_ms_per_step_smallest_process: "
              << dealii::Utilities::MPI::min(ms, comm) << "\n"
              << name << "_ms_per_step_largest_process: "
              << dealii::Utilities::MPI::max(ms, comm) << "\n";
          }
        return s.str();
      }

      class Summary : public Postprocessor
      {
      public:
        void
        history_row(const Solver::Simulation &, const HistoryRow &row) override
        {
          const auto &friction = row.energies.friction;
          if (friction_onset_strain < 0 &&
              friction[0] + friction[1] + friction[2] > 0)
            friction_onset_strain = row.point.strain;
        }

        void
        finish(const Solver::Simulation &simulation, const RunEnd &end) override
        {
          const MPI_Comm     comm        = simulation.get_mpi_communicator();
          const auto         failed      = simulation.failed_faces();
          const unsigned int turned_over = dealii::Utilities::MPI::sum(
            simulation.get_cohesive_forces().count_turned_over(),
            comm);
          // faces handed to contact, node pairs and slave nodes in contact
          std::vector<unsigned int> contact_counts(3, 0);
          // full rebuilds of the contact search (each process decides its
          // own): the most of any process
          unsigned int rebuilds = 0;
          if (const auto *contact = simulation.get_contact())
            {
              const auto c      = contact->statistics();
              contact_counts[0] = c.faces;
              contact_counts[1] = c.closed_pairs;
              contact_counts[2] = c.closed_slaves;
              rebuilds          = c.rebuilds;
            }
          rebuilds = dealii::Utilities::MPI::max(rebuilds, comm);
          dealii::Utilities::MPI::sum(
            dealii::ArrayView<const unsigned int>(contact_counts),
            comm,
            dealii::ArrayView<unsigned int>(contact_counts));
          const double max_penetration = simulation.max_contact_penetration();
          const Solver::Energies e     = simulation.energies();
          // peak resident memory of each process (getrusage: kB on Linux)
          rusage usage;
          getrusage(RUSAGE_SELF, &usage);
          const double memory_mb = usage.ru_maxrss / 1024.;
          const double memory_total =
            dealii::Utilities::MPI::sum(memory_mb, comm);
          const double memory_largest =
            dealii::Utilities::MPI::max(memory_mb, comm);
          const double set_up_largest =
            dealii::Utilities::MPI::max(simulation.set_up_memory_mb(), comm);
          const double set_up_smallest =
            dealii::Utilities::MPI::min(simulation.set_up_memory_mb(), comm);
          std::ostringstream heat_summary;
          if (const auto *heat = simulation.get_heat())
            heat->write_summary(heat_summary);
          else
            heat_summary << "max_temperature: "
                         << simulation.get_loading().initial_temperature
                         << "\n";
          const CurveFigures curve = analyse_curve(simulation.get_history());
          const double       residual_relative =
            e.external_work != 0 ? e.residual() / e.external_work : 0;
          const auto        &stepping = simulation.get_time_stepping();
          const auto        &stats    = stepping.statistics();
          const auto        &mesh     = simulation.flat_mesh();
          const unsigned int n_steps  = std::max(1u, simulation.step_number());

          const std::string  balance = balance_lines(stats, n_steps, comm);
          std::ostringstream s;
          s << "peak_stress: " << curve.peak.stress << "\n"
            << "strain_at_peak: " << curve.peak.strain << "\n"
            << "prepeak_slope: "
            << (std::isnan(curve.prepeak_slope) ? std::string("n/a") :
                                                  format(curve.prepeak_slope))
            << "\n"
            << "peak_inside_run: " << (curve.peak_inside ? "yes" : "no") << "\n"
            << "friction_onset_strain: "
            << (friction_onset_strain < 0 ? std::string("none") :
                                            format(friction_onset_strain))
            << "\n"
            << heat_summary.str() << "failed_faces_grain: " << failed[0] << "\n"
            << "failed_faces_matrix: " << failed[1] << "\n"
            << "failed_faces_interface: " << failed[2] << "\n"
            << "turned_over_faces: " << turned_over << "\n"
            << "contact_faces: " << contact_counts[0] << "\n"
            << "contact_closed_pairs: " << contact_counts[1] << "\n"
            << "contact_closed_nodes: " << contact_counts[2] << "\n"
            << "contact_max_penetration: " << max_penetration << "\n"
            << overlap_lines(simulation, curve) << "contact_sweeps_per_step: "
            << static_cast<double>(stats.contact_sweeps) / n_steps << "\n"
            << "contact_search_rebuilds: " << rebuilds << "\n"
            << "energy_residual_relative: " << residual_relative << "\n"
            << "steps: " << simulation.step_number() << "\n"
            << "time_step: " << stepping.initial_time_step() << "\n"
            << "time_step_min: " << stats.smallest_step << "\n"
            << "largest_face_moment_ratio: " << stats.largest_moment_ratio
            << "\n"
            << "time_step_changes: " << stats.step_changes << "\n"
            << "end_time: " << simulation.time() << "\n"
            << "interrupted: " << (end.interrupted ? "yes" : "no") << "\n"
            << (end.stop_reason.empty() ?
                  std::string() :
                  "stopped_by: " + end.stop_reason + "\n")
            << "wall_time: " << end.wall_time << "\n"
            << "step_time_ms: " << 1e3 * stats.step_seconds / n_steps << "\n"
            << "cell_loop_ns_per_cell: "
            << 1e9 * stats.cell_seconds / n_steps / std::max(1u, mesh.n_cells)
            << "\n"
            << "face_loop_ns_per_face: "
            << 1e9 * stats.face_seconds / n_steps / std::max(1u, mesh.n_faces)
            << "\n"
            << "contact_ms_per_step: " << 1e3 * stats.contact_seconds / n_steps
            << "\n"
            << balance << "memory_mb: " << memory_total << "\n"
            << "memory_mb_largest_process: " << memory_largest << "\n"
            << "set_up_memory_mb_largest_process: " << set_up_largest << "\n"
            << "set_up_memory_mb_smallest_process: " << set_up_smallest << "\n";
          write_on_root(comm,
                        simulation.get_output_directory() + "/summary.txt",
                        s.str());
          if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
            return;
          if (simulation.in_test_mode())
            std::cout << "summary:\n"
                      << "  peak_stress/MPa: "
                      << rounded(curve.peak.stress * 1e-6, 5)
                      << "\n  strain_at_peak/%: "
                      << rounded(curve.peak.strain * 100, 5)
                      << "\n  failed_faces: " << failed[0] << " " << failed[1]
                      << " " << failed[2]
                      << "\n  steps: " << simulation.step_number() << "\n";
          else
            std::cout << "\n" << s.str();
        }

        void
        save(const Solver::Simulation &,
             Checkpoint::Writer &writer) const override
        {
          writer.put(friction_onset_strain);
        }

        void
        load(const Solver::Simulation &, Checkpoint::Reader &reader) override
        {
          reader.get(friction_onset_strain);
        }

      private:
        double friction_onset_strain = -1; // none yet
      };
    } // namespace

    PBX_REGISTER_POSTPROCESSOR(
      Summary,
      "summary",
      "summary.txt at the end: peak stress and pre-peak slope, hot spots, "
      "failed faces, contact, the relative energy residual, the steps and "
      "their cost")
  } // namespace Postprocess
} // namespace pbx
