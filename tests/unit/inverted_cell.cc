// A run the mesh cannot follow stops cleanly on every process: a binder
// block hit at 3000 m/s with a 1 ns ramp, contact off (failed faces let
// the material through), inverts a cell near the impact face. (Which stop
// comes first is chaotic at this speed: with an end time of 1e-7 s, whose
// step is a little shorter, a binder cell is squeezed below a tenth of the
// initial step first, the other clean stop.) run() writes the
// results so far (energy.csv up to then, summary.txt with interrupted: yes and
// stopped_by naming the cell) and then throws one error, on 1 and 2 processes
// alike, that says where and when. (The energies at the stop differ between 1
// and 2 processes: at 3000 m/s the faces fail chaotically, one face more on 2
// processes.)

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (!root)
    std::cout.setstate(std::ios::failbit); // rank 0 prints
  const std::string             directory = "results_inverted_cell";
  pbx_tests::SimulationFromText s(
    "subsection Geometry\n set Side length = 0.3e-3\n"
    " set Element size = 30e-6\nend\n"
    "subsection Microstructure\n set Type = uniform\n"
    " subsection uniform\n  set Phase = binder\n end\nend\n"
    "subsection Loading\n set Impact velocity = 3000\n"
    " set Ramp time = 1e-9\nend\n"
    "subsection Time\n set End time = 2e-7\nend\n"
    "subsection Contact\n set Enabled = false\nend\n"
    "subsection Output\n set Directory = " +
    directory + "\n set Test mode = true\nend\n");
  const std::string flat = pbx_tests::run_to_stop(s);
  // "At t = <time> s the binder cell centred at (<x>, <y>) mm is inverted"
  const std::size_t at   = flat.find("At t = "),
                    cell = flat.find(" s the binder cell centred at (");
  check(at != std::string::npos && cell != std::string::npos &&
          flat.find("inverted") != std::string::npos &&
          flat.find("det F = -") != std::string::npos,
        "the error says when and names the inverted cell");
  const std::string when =
    at != std::string::npos && cell != std::string::npos ?
      flat.substr(at, cell - at) :
      std::string("?");
  const double t = when.size() > 7 ? std::atof(when.substr(7).c_str()) : 0;
  check(t > 0 && t < 2e-7, "it stopped before the end time");
  if (root)
    {
      std::ifstream     summary(directory + "/summary.txt");
      std::stringstream text;
      text << summary.rdbuf();
      check(text.str().find("interrupted: yes") != std::string::npos &&
              text.str().find("stopped_by: " + when + " s the binder cell") !=
                std::string::npos,
            "summary.txt written, with the same reason");
      std::ifstream energy(directory + "/energy.csv");
      unsigned int  rows = 0;
      for (std::string line; std::getline(energy, line);)
        ++rows;
      check(rows > 5, "energy.csv holds the history up to the failure");
    }
  return pbx_tests::exit_code();
}
