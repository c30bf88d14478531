// Checkpoint and resume, on 1 and 2 processes. A two-grain specimen, hit
// unconfined at 200 m/s with contact, friction and heat conduction, runs
// three ways: uninterrupted; stopped by a SIGTERM mid-run (it writes a
// checkpoint and exits as interrupted); then resumed from that checkpoint.
// The resumed run's history, energies, temperature histogram and field and
// crack records must equal the uninterrupted run's byte for byte, though
// the stopped run wrote rows past its checkpoint and a partial
// checkpoint.h5.tmp lies beside it, as a kill -9 while writing would leave.
// The stop falls after faces have failed and contact is at work (with a
// vertex depth of 10 nm, so that nodes of held pairs are held across
// vertices too, whose candidates a resumed run finds afresh). The same
// again with the holds across vertices before failure, where the faces
// still watched for damage come from the checkpoint: faces have been set up
// for contact before they fail when it stops. Then the refusals: a
// checkpoint cut short, a missing one and (on 2 processes) one resumed on
// another number of processes.

#include <pbx/base/parameter_file.h>
#include <pbx/postprocess/postprocessor.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../simulation_helper.h"
#include "../tests.h"

namespace
{
  /** Sends the process a SIGTERM at the first history row at or after
   * Output/Stop at (s); once per run, resumed runs included. */
  class Stopper : public pbx::Postprocess::Postprocessor
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Stop at", "1", dealii::Patterns::Double(0), "s");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      stop_at = prm.get_double("Stop at");
    }

    void
    history_row(const pbx::Solver::Simulation &simulation,
                const pbx::Postprocess::HistoryRow &) override
    {
      if (!fired && simulation.time() >= stop_at)
        {
          fired = true;
          std::raise(SIGTERM);
        }
    }

    void
    save(const pbx::Solver::Simulation &,
         pbx::Checkpoint::Writer &writer) const override
    {
      writer.put(fired);
    }

    void
    load(const pbx::Solver::Simulation &,
         pbx::Checkpoint::Reader &reader) override
    {
      reader.get(fired);
    }

  private:
    double stop_at = 1;
    bool   fired   = false;
  };

  PBX_REGISTER_POSTPROCESSOR(Stopper, "test stopper", "sends a SIGTERM")


  /** The file without the date line deal.II writes into its records. */
  std::string
  without_date(const std::string &name)
  {
    std::istringstream in(pbx_tests::text_of(name));
    std::string        line, result;
    while (std::getline(in, line))
      if (line.rfind("#This file was generated", 0) != 0)
        result += line + '\n';
    return result;
  }

  /** "identical", or where the two files first differ. */
  std::string
  compare(const std::string &a, const std::string &b)
  {
    const std::string x = without_date(a), y = without_date(b);
    if (x.empty())
      return "missing";
    if (x == y)
      return "identical";
    std::size_t i = 0;
    while (i < x.size() && i < y.size() && x[i] == y[i])
      ++i;
    return "differs at line " +
           std::to_string(1 + std::count(x.begin(), x.begin() + i, '\n'));
  }

  std::string
  scene(const std::string &folder,
        const std::string &stop_at,
        const bool         before_failure)
  {
    return pbx_tests::two_grain_specimen() +
           pbx_tests::contact_with_friction("0.5") +
           "subsection Contact\n set Vertex depth = 1e-8\n"
           " set Vertex holds before failure = " +
           (before_failure ? "true" : "false") + "\nend\n" +
           "subsection Loading\n set Lateral sides = unconfined\n"
           " set Impact velocity = 200\n set Ramp time = 2e-8\nend\n"
           "subsection Cohesive law\n set Eta0 = 1e-4\nend\n"
           "subsection Heat\n set Mode = conduction\nend\n"
           "subsection Time\n set End time = 2.4e-7\nend\n"
           "subsection Output\n set Directory = " +
           folder +
           "\n set Field interval = 5e-8\n set Checkpoint interval = 6e-8\n"
           " set Stop at = " +
           stop_at + "\n set Test mode = true\nend\n";
  }

  /** The message of what @p f throws, or "nothing thrown". */
  template <typename F>
  std::string
  error_of(const F &f)
  {
    try
      {
        f();
      }
    catch (const dealii::ExceptionBase &e)
      {
        return pbx::message_of(e);
      }
    catch (const std::exception &e)
      {
        return e.what();
      }
    return "nothing thrown";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using pbx_tests::check;
  const MPI_Comm     comm = MPI_COMM_WORLD;
  const bool         root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  const auto         rank_0_prints = [&] {
    if (!root)
      std::cout.setstate(std::ios::failbit);
  };
  rank_0_prints();
  if (root)
    for (const std::string folder : {"cp_full",
                                     "cp_resumed",
                                     "cp_full_before",
                                     "cp_resumed_before",
                                     "cp_damaged"})
      std::filesystem::remove_all(folder);
  MPI_Barrier(comm);

  // Uninterrupted, stopped and resumed, with failed faces only held across
  // vertices or with the holds before failure.
  const auto stop_and_resume = [&](const bool before_failure) {
    const std::string suffix  = before_failure ? "_before" : "";
    const std::string full    = "cp_full" + suffix,
                      resumed = "cp_resumed" + suffix;
    std::ostringstream quiet; // the runs' own output is not compared
    auto *const        console = std::cout.rdbuf(quiet.rdbuf());
    // Uninterrupted (it writes its checkpoints too).
    {
      pbx_tests::SimulationFromText s(scene(full, "1", before_failure));
      s->run();
    }
    // Stopped after 1e-7 s.
    unsigned int stopped_step = 0, failed_at_stop = 0, signal = 0,
                 rebuilds_at_stop = 0, faces_at_stop = 0;
    bool contact_at_stop = false;
    {
      pbx_tests::SimulationFromText s(scene(resumed, "1e-7", before_failure));
      s->run();
      signal         = s->stop_signal();
      stopped_step   = s->step_number();
      const auto f   = s->failed_faces();
      failed_at_stop = f[0] + f[1] + f[2];
      contact_at_stop =
        dealii::Utilities::MPI::logical_or(s->get_contact()->active(), comm);
      rebuilds_at_stop = s->get_contact()->statistics().rebuilds;
      faces_at_stop =
        dealii::Utilities::MPI::sum(s->get_contact()->statistics().faces, comm);
    }
    // A kill -9 while a checkpoint was being written leaves a part of one.
    // (A copy of the checkpoint for the refusals below: a run that ends
    // removes its checkpoint.)
    if (root)
      {
        std::ofstream(resumed + "/checkpoint.h5.tmp") << "partial";
        if (!before_failure)
          {
            std::filesystem::create_directories("cp_damaged");
            std::filesystem::copy_file(resumed + "/checkpoint.h5",
                                       "cp_damaged/whole.h5");
          }
      }
    MPI_Barrier(comm);
    const pbx::Checkpoint::Info info =
      pbx::Checkpoint::read_info(resumed + "/checkpoint.h5", comm);
    unsigned int rebuilds_after = 0;
    {
      // The scene is the checkpoint's.
      dealii::ParameterHandler prm;
      pbx::Solver::Simulation::declare_parameters(prm);
      prm.parse_input_from_string(info.parameters, "checkpoint");
      pbx::Solver::Simulation s(prm, comm);
      s.setup();
      s.resume();
      rebuilds_after = s.get_contact()->statistics().rebuilds;
    }
    std::cout.rdbuf(console); // (clears the stream's state)
    rank_0_prints();

    std::cout << (before_failure ? "holds before failure: " :
                                   "failed faces only held: ")
              << "stopped by signal " << signal << " at step " << stopped_step
              << ", checkpoint at step " << info.step
              << ", t = " << pbx_tests::rounded(info.time * 1e9, 4)
              << " ns, written by " << info.n_processes << " process(es)\n";
    check(signal == SIGTERM && info.step == stopped_step,
          "the stop wrote a checkpoint of its last step");
    if (before_failure)
      check(faces_at_stop > failed_at_stop && contact_at_stop,
            "faces had been set up for contact before failing when it "
            "stopped");
    else
      check(failed_at_stop > 0 && contact_at_stop,
            "faces had failed and contact was at work when it stopped");
    check(rebuilds_after > rebuilds_at_stop,
          "the contact search was rebuilt after the resume");
    for (const std::string name : {"stress_strain.csv",
                                   "energy.csv",
                                   "temperature_histogram.csv",
                                   "solution.pvd",
                                   "cracks.pvd",
                                   "solution_0004.pvtu",
                                   "cracks_0004.0000.vtu"})
      {
        const std::string result =
          compare(resumed + "/" + name, full + "/" + name);
        check(result == "identical",
              "resumed " + name + " as uninterrupted",
              result);
      }
  };
  stop_and_resume(false);
  stop_and_resume(true);

  // A damaged checkpoint: the file cut short.
  MPI_Barrier(comm); // process 0 removes them
  check(!std::filesystem::exists("cp_resumed/checkpoint.h5") &&
          !std::filesystem::exists("cp_full/checkpoint.h5") &&
          !std::filesystem::exists("cp_resumed_before/checkpoint.h5"),
        "a run that ends leaves no checkpoint");
  if (root)
    {
      std::string bytes = pbx_tests::text_of("cp_damaged/whole.h5");
      std::ofstream("cp_damaged/checkpoint.h5", std::ios::binary)
        << bytes.substr(0, bytes.size() / 2);
    }
  MPI_Barrier(comm);
  std::cout << "cut short: " << error_of([&] {
    pbx::Checkpoint::read("cp_damaged/checkpoint.h5", comm);
  }) << "\n";
  if (root)
    std::filesystem::remove("cp_damaged/checkpoint.h5");
  MPI_Barrier(comm);
  std::cout << "missing: " << error_of([&] {
    pbx::Checkpoint::read("cp_damaged/checkpoint.h5", comm);
  }) << "\n";
  if (ranks > 1)
    {
      // Process 0 alone tries the checkpoint of two.
      std::string message;
      if (root)
        message = error_of(
          [] { pbx::Checkpoint::read("cp_damaged/whole.h5", MPI_COMM_SELF); });
      std::cout << "on 1 process: " << message << "\n";
    }
  return pbx_tests::n_failures() == 0 ? 0 : 1;
}
