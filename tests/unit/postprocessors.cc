// The postprocessors: the registry (every name with a description), the
// selection Output/Postprocessors (only the selected outputs are written,
// an unknown name is refused; the temperature histogram asked for with heat
// off says that it is not written), output intervals far below the time step
// (an output at every step, and the run ends), and the figures of the
// stress-strain curve against a curve whose peak and slope are known
// exactly.

#include <pbx/postprocess/curve_analysis.h>
#include <pbx/postprocess/postprocessor.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../simulation_helper.h"
#include "../tests.h"

namespace
{
  /** What the last run_with() printed while it ran. */
  std::string printed;

  /** Run a small uniform specimen for 0.1 us into @p folder, writing what
   * @p selection names, with more entries of Output in @p output and others
   * in @p other. The set-up report is compared; what the run prints is
   * not (it is kept in printed). */
  unsigned int
  run_with(const std::string &folder,
           const std::string &selection,
           const std::string &output   = "",
           const std::string &end_time = "1e-7",
           const std::string &other    = "")
  {
    std::filesystem::remove_all(folder);
    pbx_tests::SimulationFromText s(
      pbx_tests::small_block(end_time) + other +
      "subsection Output\n set Directory = " + folder +
      "\n set Postprocessors = " + selection + "\n" + output +
      " set Test mode = true\nend\n");
    std::ostringstream quiet;
    auto *const        console = std::cout.rdbuf(quiet.rdbuf());
    try
      {
        s->run();
      }
    catch (...)
      {
        std::cout.rdbuf(console);
        throw;
      }
    std::cout.rdbuf(console);
    printed = quiet.str();
    return s->get_history().size() - 1; // the steps (a row at t = 0)
  }

  /** Lines of a file, or files in a folder whose name begins with
   * @p prefix. */
  unsigned int
  count_lines(const std::string &file)
  {
    std::ifstream in(file);
    std::string   line;
    unsigned int  n = 0;
    while (std::getline(in, line))
      ++n;
    return n;
  }

  unsigned int
  count_files(const std::string &folder, const std::string &prefix)
  {
    unsigned int n = 0;
    for (const auto &entry : std::filesystem::directory_iterator(folder))
      n += entry.path().filename().string().rfind(prefix, 0) == 0;
    return n;
  }

  bool
  exists(const std::string &folder, const std::string &name)
  {
    return std::filesystem::exists(folder + "/" + name);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using pbx_tests::check;
  namespace P = pbx::Postprocess;

  // The registry.
  {
    const auto &entries   = P::PostprocessorFactory::registry().entries();
    bool        described = true;
    for (const auto &[name, entry] : entries)
      {
        std::cout << "postprocessor: " << name << std::endl;
        described = described && entry.description.size() > 20;
      }
    bool all = true;
    for (const std::string name :
         {"cracks", "fields", "history", "summary", "temperature histogram"})
      all = all && entries.count(name) == 1;
    check(all, "the five outputs are registered postprocessors");
    check(described, "each with a description");
  }

  // Curve figures. Linear up to the peak at strain 5 % with slope 7 GPa,
  // then softening; the slope is fitted between 20 % and 80 % of the peak;
  // the peak is inside the run when the stress falls by 2 % after it.
  {
    std::vector<P::HistoryPoint> curve;
    const double                 E = 7e9, peak_strain = 0.05;
    for (unsigned int i = 0; i <= 100; ++i)
      {
        const double e = 0.001 * i;
        curve.push_back({1e-8 * i,
                         e,
                         e <= peak_strain ?
                           E * e :
                           E * peak_strain - 20e9 * (e - peak_strain)});
      }
    const P::CurveFigures figures = P::analyse_curve(curve);
    check(figures.peak.strain == 0.05 && figures.peak.stress == E * 0.05,
          "peak at the last row of the rising branch");
    check(pbx_tests::relative_error(figures.prepeak_slope, E) < 1e-12,
          "pre-peak slope exact on a linear rise",
          std::to_string(figures.prepeak_slope));
    check(figures.peak_inside, "the stress falls after the peak: inside");
    // The same curve in tension (a specimen pulled apart): the peak of
    // tension, the same slope.
    std::vector<P::HistoryPoint> tension = curve;
    for (auto &p : tension)
      {
        p.strain = -p.strain;
        p.stress = -p.stress;
      }
    const P::CurveFigures pulled = P::analyse_curve(tension);
    check(pulled.peak.strain == -0.05 && pulled.peak.stress == -E * 0.05 &&
            pbx_tests::relative_error(pulled.prepeak_slope, E) < 1e-12 &&
            pulled.peak_inside,
          "in tension: the peak of tension, the same slope, inside");
    curve.resize(51); // the rising branch alone
    check(!P::analyse_curve(curve).peak_inside,
          "a curve that ends on its largest stress: peak not inside");
    // A curve with a single row in the window has no slope.
    std::vector<P::HistoryPoint> three(3);
    three[1].strain                   = 0.01;
    three[1].stress                   = 1e6;
    three[2].strain                   = 0.02;
    three[2].stress                   = 0.5e6;
    const P::CurveFigures short_curve = P::analyse_curve(three);
    check(std::isnan(short_curve.prepeak_slope),
          "fewer than two rows in the window: no slope (NaN)");
    const P::CurveFigures empty = P::analyse_curve({});
    check(empty.peak.stress == 0 && std::isnan(empty.prepeak_slope),
          "an empty curve: peak 0, no slope");
  }

  // The selection.
  {
    const std::string a = "only_history";
    run_with(a, "history");
    check(exists(a, "stress_strain.csv") && exists(a, "energy.csv"),
          "history: stress_strain.csv and energy.csv written");
    check(!exists(a, "summary.txt") && !exists(a, "solution.pvd") &&
            !exists(a, "cracks.pvd"),
          "history: no summary, fields or cracks");

    const std::string b = "summary_and_fields";
    run_with(b, "summary, fields");
    check(exists(b, "summary.txt") && exists(b, "solution.pvd") &&
            exists(b, "solution_0000.pvtu"),
          "summary, fields: summary.txt and the fields written");
    check(!exists(b, "stress_strain.csv") && !exists(b, "cracks.pvd"),
          "summary, fields: no history files, no cracks");

    // Asked for with heat off: not written, and the run says so.
    const std::string c = "histogram_heat_off";
    run_with(c,
             "temperature histogram",
             "",
             "1e-8",
             "subsection Heat\n set Mode = off\nend\n");
    check(!exists(c, "temperature_histogram.csv") &&
            printed.find("temperature histogram: not written, Heat/Mode = "
                         "off") != std::string::npos,
          "temperature histogram with heat off: not written, and said");
  }

  // Output intervals far below the time step: a row or a field output at
  // every step, and the run ends (adding such an interval to the next
  // output time one by one never got past the time).
  {
    const std::string f = "schedule";
    for (const std::string history : {"1e-30", "1e-18"})
      {
        const unsigned int steps =
          run_with(f,
                   "history",
                   " set History interval = " + history + "\n",
                   "1e-8");
        // the header, the row at t = 0 and one per step
        check(steps > 10 && count_lines(f + "/stress_strain.csv") == steps + 2,
              "History interval = " + history + ": a row at every step");
      }
    const unsigned int steps =
      run_with(f,
               "fields",
               " set Field interval = 1e-30\n set Checkpoint interval = "
               "1e-30\n set History interval = 1e-30\n",
               "1e-8");
    check(steps > 10 && count_files(f, "solution_") == 2 * (steps + 1),
          "Field and Checkpoint interval = 1e-30: fields at every step, "
          "and the run ends");
  }

  // An unknown name is refused when the file is read.
  {
    dealii::ParameterHandler prm;
    pbx::Solver::Simulation::declare_parameters(prm);
    bool refused = false;
    try
      {
        prm.parse_input_from_string(
          "subsection Output\n set Postprocessors = history, sumary\nend\n",
          "test");
      }
    catch (const dealii::ExceptionBase &)
      {
        refused = true;
      }
    check(refused, "an unknown postprocessor name is refused");
  }
  return pbx_tests::exit_code();
}
