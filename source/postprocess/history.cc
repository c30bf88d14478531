// The history files: stress_strain.csv and energy.csv, one row every
// Output/History interval; in test mode, every fifth row and the final
// energies on the screen.

#include <pbx/base/output_format.h>
#include <pbx/postprocess/postprocessor.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

namespace pbx
{
  namespace Postprocess
  {
    namespace
    {
      class History : public Postprocessor
      {
      public:
        void
        initialize(const Solver::Simulation &simulation) override
        {
          const MPI_Comm     comm   = simulation.get_mpi_communicator();
          const std::string &folder = simulation.get_output_directory();
          const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
          if (root)
            {
              stress_strain.open(folder + "/stress_strain.csv");
              energy.open(folder + "/energy.csv");
            }
          // decided on process 0, refused on every process alike
          const bool opened =
            dealii::Utilities::MPI::broadcast(comm,
                                              !root ||
                                                (stress_strain && energy),
                                              0);
          AssertThrow(opened,
                      dealii::ExcMessage("Output/Directory = " + folder +
                                         ": cannot write into it"));
          if (!root)
            return;
          stress_strain << std::setprecision(10)
                        << "time,strain,stress,top_reaction,bottom_reaction,"
                           "lateral_stress,cell_area_change\n";
          energy << std::setprecision(10)
                 << "time,external_work,kinetic,strain_energy,"
                    "cohesive_recoverable,fracture_grain,fracture_matrix,"
                    "fracture_interface,viscous,friction_grain,"
                    "friction_matrix,friction_interface,contact_loss,thermal,"
                    "residual\n";
        }

        void
        history_row(const Solver::Simulation &simulation,
                    const HistoryRow         &row) override
        {
          if (!stress_strain.is_open())
            return;
          const HistoryPoint     &point = row.point;
          const Solver::Energies &e     = row.energies;
          stress_strain << point.time << ',' << point.strain << ','
                        << point.stress << ',' << point.top_reaction << ','
                        << point.bottom_reaction << ',' << point.lateral_stress
                        << ',' << point.area_change << '\n';
          energy << simulation.time() << ',' << e.external_work << ','
                 << e.kinetic << ',' << e.strain_energy << ','
                 << e.cohesive_recoverable << ',' << e.fracture[0] << ','
                 << e.fracture[1] << ',' << e.fracture[2] << ',' << e.viscous
                 << ',' << e.friction[0] << ',' << e.friction[1] << ','
                 << e.friction[2] << ',' << e.contact_loss << ',' << e.thermal
                 << ',' << e.residual() << '\n';
          stress_strain.flush();
          energy.flush();
        }

        void
        finish(const Solver::Simulation &simulation, const RunEnd &) override
        {
          stress_strain.close();
          energy.close();
          if (!simulation.in_test_mode())
            return;
          const Solver::Energies e = simulation.energies(); // collective
          if (dealii::Utilities::MPI::this_mpi_process(
                simulation.get_mpi_communicator()) != 0)
            return;
          const auto &history = simulation.get_history();
          std::cout << "stress-strain (every 5th row): time/us, strain/%, "
                       "stress, top and bottom reactions, lateral stress/MPa\n";
          for (std::size_t i = 0; i < history.size(); i += 5)
            {
              const HistoryPoint &p = history[i];
              std::cout << "  " << rounded(p.time * 1e6, 6) << " "
                        << rounded(p.strain * 100, 6) + 0.;
              for (const double s : {p.stress,
                                     p.top_reaction,
                                     p.bottom_reaction,
                                     p.lateral_stress})
                // below 1 kPa: 0 (the bottom before the wave arrives
                // holds round-off)
                std::cout << " "
                          << (std::abs(s) < 1e3 ? 0. :
                                                  rounded(s * 1e-6, 6) + 0.);
              std::cout << "\n";
            }
          std::cout << "energies at t = " << rounded(simulation.time() * 1e6, 6)
                    << " us (J/m): external " << rounded(e.external_work, 5)
                    << ", kinetic " << rounded(e.kinetic, 5) << ", strain "
                    << rounded(e.strain_energy, 5) << ", cohesive "
                    << rounded(e.cohesive_recoverable, 5) << ", fracture "
                    << rounded(e.fracture[0] + e.fracture[1] + e.fracture[2], 5)
                    << "\n";
        }

        void
        save(const Solver::Simulation &simulation,
             Checkpoint::Writer       &writer) const override
        {
          const MPI_Comm comm = simulation.get_mpi_communicator();
          for (const auto *name : {"/stress_strain.csv", "/energy.csv"})
            save_file_size(comm,
                           simulation.get_output_directory() + name,
                           writer);
        }

        void
        load(const Solver::Simulation &simulation,
             Checkpoint::Reader       &reader) override
        {
          const MPI_Comm     comm   = simulation.get_mpi_communicator();
          const std::string &folder = simulation.get_output_directory();
          restore_file_size(comm, folder + "/stress_strain.csv", reader);
          restore_file_size(comm, folder + "/energy.csv", reader);
          if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
            return;
          stress_strain.open(folder + "/stress_strain.csv", std::ios::app);
          energy.open(folder + "/energy.csv", std::ios::app);
          stress_strain << std::setprecision(10);
          energy << std::setprecision(10);
        }

      private:
        std::ofstream stress_strain, energy; // process 0
      };
    } // namespace

    PBX_REGISTER_POSTPROCESSOR(
      History,
      "history",
      "stress_strain.csv (time, nominal strain, the specimen's stress, top and "
      "bottom reactions, lateral stress, the change of the cells' summed area "
      "over L^2) and energy.csv "
      "(every term of the energy ledger and its residual), a row every "
      "Output/History interval")
  } // namespace Postprocess
} // namespace pbx
