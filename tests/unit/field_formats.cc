// The field output formats on 1 and 2 processes: Output/Format = vtu writes
// a .vtu per process, a .pvtu record and solution.pvd; hdf5 writes one
// solution_NNNN.h5 for all processes (an HDF5 file) and solution.xdmf,
// which names those files, the triangles and the fields. summary.txt has
// the cost of each part of the step on the least and the most loaded
// process on more than one process only.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../simulation_helper.h"
#include "../tests.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using pbx_tests::check;
  const MPI_Comm     comm  = MPI_COMM_WORLD;
  const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  const auto         rank_0_prints = [&] {
    if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
      std::cout.setstate(std::ios::failbit);
  };
  rank_0_prints();

  for (const std::string format : {"vtu", "hdf5"})
    {
      const std::string folder = "fields_" + format;
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        std::filesystem::remove_all(folder);
      MPI_Barrier(comm);
      {
        std::ostringstream quiet; // the run's own output is not compared
        auto *const        console = std::cout.rdbuf(quiet.rdbuf());
        pbx_tests::SimulationFromText s(
          pbx_tests::small_block("1e-7") +
          "subsection Output\n set Directory = " + folder +
          "\n set Format = " + format +
          "\n set Field interval = 5e-8\n set Test mode = true\nend\n");
        s->run();
        std::cout.rdbuf(console); // (clears the stream's state)
        rank_0_prints();
      }
      MPI_Barrier(comm);
      const auto exists = [&](const std::string &name) {
        return std::filesystem::exists(folder + "/" + name);
      };
      if (format == "vtu")
        {
          // key: value lines of summary.txt
          std::istringstream summary(
            pbx_tests::text_of(folder + "/summary.txt"));
          std::map<std::string, double> value;
          for (std::string line; std::getline(summary, line);)
            if (const auto colon = line.find(": "); colon != std::string::npos)
              value[line.substr(0, colon)] =
                std::atof(line.c_str() + colon + 2);
          bool balance = true;
          for (const std::string part :
               {"cell_loop", "face_loop", "contact", "communication"})
            {
              const std::string key = part + "_ms_per_step_";
              const bool        has = value.count(key + "smallest_process") &&
                               value.count(key + "largest_process");
              balance = balance && (ranks > 1 ? has : !has) &&
                        (!has || value[key + "smallest_process"] <=
                                   value[key + "largest_process"]);
            }
          check(balance,
                "summary.txt: each part's cost on the least and the most "
                "loaded process, on more than one process only");
          bool pieces = true;
          for (unsigned int r = 0; r < ranks; ++r)
            pieces =
              pieces && exists("solution_0002." + std::to_string(r) + ".vtu");
          check(exists("solution.pvd") && exists("solution_0002.pvtu") &&
                  pieces,
                "vtu: solution.pvd, the records and a piece per process");
          check(!exists("solution.xdmf"), "vtu: no xdmf");
        }
      else
        {
          bool hdf5_files = true;
          for (const std::string n : {"0000", "0001", "0002"})
            hdf5_files = hdf5_files &&
                         pbx_tests::text_of(folder + "/solution_" + n + ".h5")
                             .compare(0, 8, "\x89HDF\r\n\x1a\n") == 0;
          check(hdf5_files, "hdf5: three outputs, each an HDF5 file");
          check(!exists("solution_0000.1.vtu") && !exists("solution.pvd") &&
                  !exists("solution_0000.0.vtu"),
                "hdf5: one file per output for all processes, no VTU");
          const std::string xdmf =
            pbx_tests::text_of(folder + "/solution.xdmf");
          check(xdmf.find("solution_0002.h5:/nodes") != std::string::npos &&
                  xdmf.find("TopologyType=\"Triangle\" "
                            "NumberOfElements=\"400\"") != std::string::npos &&
                  xdmf.find("Dimensions=\"1200 2\"") != std::string::npos &&
                  xdmf.find("Name=\"von_mises\"") != std::string::npos &&
                  xdmf.find("Name=\"displacement\"") != std::string::npos,
                "hdf5: solution.xdmf names the files, the 400 triangles "
                "with their own 1200 vertices (DG) and the fields");
          check(exists("cracks.pvd"), "hdf5: the cracks stay VTU");
        }
    }
  return pbx_tests::exit_code();
}
