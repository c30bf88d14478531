// The temperature histogram: temperature_histogram.csv, a block of rows
// with every field output (with heat on).

#include <pbx/heat/temperature_field.h>
#include <pbx/postprocess/postprocessor.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/mpi.h>

#include <fstream>
#include <iomanip>
#include <iostream>

namespace pbx
{
  namespace Postprocess
  {
    namespace
    {
      class TemperatureHistogram : public Postprocessor
      {
      public:
        void
        initialize(const Solver::Simulation &simulation) override
        {
          // Asked for, but there is nothing to write: say so, not nothing.
          if (simulation.get_heat() == nullptr &&
              dealii::Utilities::MPI::this_mpi_process(
                simulation.get_mpi_communicator()) == 0)
            std::cout << "  temperature histogram: not written, Heat/Mode = "
                         "off (no temperature field)\n";
        }

        void
        fields(const Solver::Simulation &simulation,
               const unsigned int        cycle) override
        {
          const Heat::TemperatureField *heat = simulation.get_heat();
          if (heat == nullptr)
            return;
          std::ofstream histogram;
          if (dealii::Utilities::MPI::this_mpi_process(
                simulation.get_mpi_communicator()) == 0)
            {
              histogram.open(file_name(simulation),
                             cycle == 0 ? std::ios::out : std::ios::app);
              histogram << std::setprecision(10);
              if (cycle == 0)
                histogram << Heat::TemperatureField::histogram_header() << '\n';
            }
          heat->write_histogram(histogram, simulation.time());
        }

        void
        save(const Solver::Simulation &simulation,
             Checkpoint::Writer       &writer) const override
        {
          if (simulation.get_heat() != nullptr)
            save_file_size(simulation.get_mpi_communicator(),
                           file_name(simulation),
                           writer);
        }

        void
        load(const Solver::Simulation &simulation,
             Checkpoint::Reader       &reader) override
        {
          if (simulation.get_heat() != nullptr)
            restore_file_size(simulation.get_mpi_communicator(),
                              file_name(simulation),
                              reader);
        }

      private:
        static std::string
        file_name(const Solver::Simulation &simulation)
        {
          return simulation.get_output_directory() +
                 "/temperature_histogram.csv";
        }
      };
    } // namespace

    PBX_REGISTER_POSTPROCESSOR(
      TemperatureHistogram,
      "temperature histogram",
      "temperature_histogram.csv with every field output (with heat on): the "
      "area fraction of each phase per temperature bin")
  } // namespace Postprocess
} // namespace pbx
