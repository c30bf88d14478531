// Reading a parameter file, and how a run ends on a signal. A file that
// includes itself (directly or through another), a folder, a missing
// include and includes nested too deep are refused with a message naming
// the files and the line; a chain of includes is read. An empty file is
// told apart from one that sets something. Error messages with a huge
// value are shortened. The line of an entry that a check after parsing
// names is found (Section/Entry or Section: Entry). A SIGTERM during run()
// stops it with the results written and stop_signal() = SIGTERM (pbx-cfem then
// exits with 128 + 15); summary.txt and the .pvd records are in place, no
// partial file left. Defaults built from numbers are declared with every
// digit: the default cohesive laws are those of the paper's Table 2 to the
// last bit.

#include <pbx/base/parameter_file.h>
#include <pbx/cohesive/bilinear_law.h>

#include <deal.II/base/parameter_handler.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;

namespace
{
  void
  write(const std::string &name, const std::string &text)
  {
    std::ofstream(name) << text;
  }

  /** The error of read_parameter_file(@p name) on one line, or "". */
  std::string
  error_of(const std::string &name)
  {
    try
      {
        pbx::read_parameter_file(name);
      }
    catch (const std::exception &e)
      {
        return pbx::collapse_white_space(e.what());
      }
    return "";
  }

  void
  expect_error(const std::string              &what,
               const std::string              &name,
               const std::vector<std::string> &expected)
  {
    const std::string message = error_of(name);
    bool              all     = !message.empty();
    for (const std::string &e : expected)
      all = all && message.find(e) != std::string::npos;
    check(all, what + ": refused, naming " + expected.front());
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  write("self.prm", "# a scene\ninclude self.prm\n");
  expect_error("a file that includes itself",
               "self.prm",
               {"self.prm", "Line 2", "cycle"});

  write("a.prm", "include b.prm\n");
  write("b.prm", "subsection Time\n set End time = 1e-7\nend\ninclude a.prm\n");
  expect_error("two files that include each other",
               "a.prm",
               {"b.prm", "Line 4", "a.prm", "cycle"});

  std::filesystem::create_directories("a_folder");
  expect_error("a folder", "a_folder", {"a_folder", "folder"});
  write("includes_folder.prm", "include a_folder\n");
  expect_error("an include of a folder",
               "includes_folder.prm",
               {"a_folder", "includes_folder.prm", "line 1"});
  expect_error("a missing file", "missing.prm", {"missing.prm"});
  write("includes_missing.prm", "\ninclude missing.prm\n");
  expect_error("an include of a missing file",
               "includes_missing.prm",
               {"missing.prm", "line 2 of", "<includes_missing.prm>"});

  for (unsigned int i = 0; i < 20; ++i)
    write("deep_" + std::to_string(i) + ".prm",
          "include deep_" + std::to_string(i + 1) + ".prm\n");
  write("deep_20.prm", "\n");
  expect_error("includes nested 20 deep", "deep_0.prm", {"deeper than 16"});

  write("chain_0.prm", "include chain_1.prm\n# include chain_0.prm\n");
  write("chain_1.prm", "  include   chain_2.prm  # the last\n");
  write("chain_2.prm", "subsection Time\n set End time = 1e-7\nend\n");
  check(error_of("chain_0.prm").empty(),
        "a chain of three includes (and a commented-out self include) is "
        "read");

  check(!pbx::sets_anything(""), "an empty file sets nothing");
  check(!pbx::sets_anything("# only a comment\n\n   \n# set x = 1\n"),
        "comments set nothing");
  check(pbx::sets_anything("subsection Time\n set End time = 1e-7\nend\n"),
        "a set line sets something");
  check(pbx::sets_anything("include chain_2.prm\n"),
        "an include line may set something");

  const std::string huge(100000, '7');
  const std::string short_message =
    pbx::shortened("The value <" + huge + "> is not a number.\nsecond line\n");
  check(short_message.size() < 1200 &&
          short_message.find("characters left out") != std::string::npos &&
          short_message.find("is not a number.") != std::string::npos &&
          short_message.find("\nsecond line\n") != std::string::npos,
        "a 100 kB value in a message is cut to its ends");
  check(pbx::shortened("short\nlines\n") == "short\nlines\n",
        "short lines are kept as they are");
  const std::string explanation =
    "Microstructure/multifaceted: grains of diameter up to 160 um (mean + 4 "
    "SD) are too large for a square of side 900 um: the largest grain must "
    "fit several times into the square (diameter below about 112.5 um). Use "
    "a smaller mean diameter or SD, or a larger square. " +
    std::string(200, '.');
  check(pbx::shortened(explanation) == explanation,
        "an explanation of 450 characters is kept whole");

  // The line of an entry a check after parsing names.
  {
    const std::string declared =
      "subsection Time\n  set End time = 4e-6\n  set Time step = auto\nend\n"
      "subsection Contact\n  set Tolerance = 0.05\n  subsection Laws\n"
      "    set Friction coefficient = 0.5\n  end\nend\n";
    const std::string text = "# scene\nsubsection Time\n"
                             "  set   End time   = 1e-6 # short\nend\n"
                             "subsection Contact\n subsection Laws\n"
                             "  set Friction coefficient = -1\n end\nend\n";
    check(pbx::where_set("Time/End time must be positive (s).",
                         declared,
                         text,
                         "s.prm") ==
            "(Time/End time is set on line 3 of s.prm.)",
          "an entry named as Section/Entry: its line");
    check(pbx::where_set("Contact/Laws: Friction coefficient must be >= 0.",
                         declared,
                         text,
                         "s.prm") ==
            "(Contact/Laws/Friction coefficient is set on line 7 of s.prm.)",
          "an entry named as Section: Entry, in a nested subsection");
    check(pbx::where_set("Time/Time step = 1e-15 s: Time/End time = 4e-6 s",
                         declared,
                         text,
                         "s.prm") ==
            "(s.prm does not set Time/Time step: its default applies.)",
          "of two entries the first named; an entry left at its default");
    // An entry set in an included file, inside a subsection of the
    // including one, and set again later in the including file.
    std::ofstream("where_included.prm") << "# time\nset Time step = 1e-15\n";
    const std::string including = "subsection Time\n"
                                  " include where_included.prm\n"
                                  "end\n"
                                  "set Dimension = 2\n";
    check(pbx::where_set("Time/Time step = 1e-15 s: too small",
                         declared,
                         including,
                         "s.prm") ==
            "(Time/Time step is set on line 2 of where_included.prm.)",
          "an entry set in an included file: that file and line");
    check(pbx::where_set("Time/Time step = 1e-15 s: too small",
                         declared,
                         including +
                           "subsection Time\n set Time step = 2e-15\nend\n",
                         "s.prm") ==
            "(Time/Time step is set on line 6 of s.prm.)",
          "set again after the include: the line that holds");
    check(pbx::where_set("The mesh is too coarse.", declared, text, "s.prm")
            .empty(),
          "a message that names no entry: nothing");
  }

  // Defaults built from numbers keep every digit: with std::to_string the
  // interface's 4.62 um of Table 2 was declared as "0.000005" and read as
  // 5 um.
  {
    const double values[] = {4.62e-6,
                             0.1 + 0.2,
                             1. / 3.,
                             5.31844e-10,
                             2.156e9,
                             -1e300,
                             4.9e-324,
                             0.,
                             35e6};
    bool         all      = true;
    for (const double x : values)
      all = all && std::strtod(pbx::exact_string(x).c_str(), nullptr) == x;
    check(all, "exact_string() reads back to the same double");
    check(pbx::exact_string(4.62e-6) == "4.62e-06" &&
            pbx::exact_string(0.69) == "0.69",
          "exact_string() writes the shortest such text");

    dealii::ParameterHandler prm;
    pbx::Cohesive::CohesiveLaws::declare_parameters(prm);
    const pbx::Cohesive::CohesiveLaws laws(prm);
    const double table_2[3][2] = {{5.0e-6, 100.0e6},  // grain
                                  {10.0e-6, 38.4e6},  // matrix
                                  {4.62e-6, 35.0e6}}; // interface
    bool         paper         = true;
    for (unsigned int t = 0; t < 3; ++t)
      {
        const auto &p = laws.law(t).parameters();
        paper = paper && p.critical_normal_separation == table_2[t][0] &&
                p.critical_tangential_separation == table_2[t][0] &&
                p.maximum_traction == table_2[t][1];
      }
    check(paper,
          "the default cohesive laws are those of Table 2 to the last bit "
          "(interface: 4.62 um, 35 MPa)");
  }

  // A SIGTERM during a long run.
  {
    const std::string out = "interrupted_run";
    std::filesystem::remove_all(out);
    pbx_tests::SimulationFromText s(
      "subsection Geometry\n set Side length = 0.3e-3\n"
      " set Element size = 30e-6\nend\n"
      "subsection Microstructure\n set Type = uniform\nend\n"
      // slow, so that it is still running when the signal comes
      "subsection Loading\n set Impact velocity = 1\nend\n"
      "subsection Time\n set End time = 1e-3\nend\n"
      "subsection Output\n set Directory = " +
      out + "\n set Field interval = 0\n set Test mode = true\nend\n");
    std::thread killer([] {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      std::raise(SIGTERM);
    });
    // what the run prints depends on when the signal came: not compared
    std::ostringstream quiet;
    auto *const        console = std::cout.rdbuf(quiet.rdbuf());
    s->run();
    std::cout.rdbuf(console);
    killer.join();
    check(s->stop_signal() == SIGTERM, "SIGTERM stops the run");
    check(s->time() < 1e-3, "before its end time");
    std::ifstream summary(out + "/summary.txt");
    std::string   text((std::istreambuf_iterator<char>(summary)),
                     std::istreambuf_iterator<char>());
    check(text.find("interrupted: yes") != std::string::npos,
          "with the results so far written (interrupted: yes)");
    // summary.txt and the .pvd records are written whole, then renamed
    bool whole = true;
    for (const std::string name : {"summary.txt", "solution.pvd", "cracks.pvd"})
      whole = whole && std::filesystem::exists(out + "/" + name) &&
              !std::filesystem::exists(out + "/" + name + ".tmp");
    check(whole, "summary.txt and the .pvd files in place, no partial files");
  }
  return pbx_tests::exit_code();
}
