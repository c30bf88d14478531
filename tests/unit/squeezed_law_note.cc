// A run that stops on a squeezed cell says so of the law where the law is
// the cause. A 1.5 mm square with six circular grains, confined, 400 m/s
// with a 0.5 us ramp, 400 K: with the Saint Venant-Kirchhoff law in the
// binder a binder cell is squeezed below a tenth of the initial step at
// 0.59 us, and the message adds that this law softens under large
// compression (its nominal stress peaks at a stretch of 1/sqrt(3) under
// uniaxial strain); with the neo-Hookean binder the same scene reaches its
// end (0.7 us).

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;

namespace
{
  /** The message the run of the scene with @p binder stops with ("" if it
   * reaches its end). */
  std::string
  stop_message(const std::string &binder)
  {
    pbx_tests::SimulationFromText s(
      "subsection Geometry\n set Side length = 1.5e-3\n"
      " set Element size = 30e-6\nend\n"
      "subsection Microstructure\n set Type = circles\n"
      " subsection circles\n  set Grains = "
      "6.1453e-04, 7.4019e-04, 3.1933e-04; 9.9285e-04, 8.9722e-04, "
      "3.6571e-04; 2.6870e-04, 7.6900e-04, 7.7638e-05; 9.6841e-04, "
      "4.6524e-05, 2.6349e-04; 1.3606e-03, 1.2932e-03, 1.2666e-04; "
      "1.2177e-04, 5.7159e-04, 1.8967e-04\n end\nend\n"
      "subsection Binder\n set Bulk law = " +
      binder +
      "\nend\n"
      "subsection Loading\n set Impact velocity = 400\n"
      " set Ramp time = 5e-7\n set Lateral sides = confined\n"
      " set Bottom = sliding\n set Initial temperature = 400\nend\n"
      "subsection Time\n set End time = 7e-7\nend\n"
      "subsection Output\n set Directory = results_squeezed_law_note\n"
      " set Test mode = true\nend\n");
    return pbx_tests::run_to_stop(s);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string svk = stop_message("saint venant-kirchhoff");
  check(svk.find("is squeezed to about") != std::string::npos &&
          svk.find("binder cell") != std::string::npos,
        "Saint Venant-Kirchhoff binder: stopped on a squeezed binder cell");
  check(svk.find("The Saint Venant-Kirchhoff law of that phase softens "
                 "under large compression") != std::string::npos,
        "the message names the law as the cause");
  const std::string neo = stop_message("neo-hookean");
  check(neo.empty(), "neo-Hookean binder: the same scene reaches its end", neo);
  return pbx_tests::exit_code();
}
