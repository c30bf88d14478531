// pbx-cfem: cohesive finite element simulation of the impact response of
// polymer-bonded explosives at the scale of their microstructure.
//
//   pbx-cfem FILE.prm              run the scene
//   pbx-cfem --validate FILE.prm   check the file and exit
//   pbx-cfem --microstructure FILE.prm
//                                  write the microstructure (statistics,
//                                  phase map) and exit
//   pbx-cfem --resume FOLDER       go on with the run whose checkpoint is
//                                  in FOLDER
//   pbx-cfem --print-parameters    print every parameter with its doc

#include <pbx/base/parameter_file.h>
#include <pbx/solver/simulation.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
  void
  print_usage()
  {
    std::cerr << "Usage: pbx-cfem FILE.prm\n"
              << "       pbx-cfem --validate FILE.prm\n"
              << "       pbx-cfem --microstructure FILE.prm\n"
              << "       pbx-cfem --resume FOLDER\n"
              << "       pbx-cfem --print-parameters\n";
  }

} // namespace

int
main(int argc, char **argv)
{
#if defined(OPEN_MPI)
  // Open MPI between the processes of one node: messages up to 32 kB are
  // copied through shared memory (eager) instead of going by a single copy
  // between the processes (a process_vm_readv system call each); the ghost
  // exchanges of the default scene on two processes are above 16 kB and
  // within 32 kB (a limit of 16 kB changed nothing), and the contact
  // sweeps make two per sweep (doc/cluster.md: the step 1.87-1.90 ->
  // 1.69-1.71 ms). A value set in the environment is kept. Open MPI 5
  // names the component sm.
#  if defined(OMPI_MAJOR_VERSION) && OMPI_MAJOR_VERSION >= 5
  setenv("OMPI_MCA_btl_sm_eager_limit", "32768", 0);
#  else
  setenv("OMPI_MCA_btl_vader_eager_limit", "32768", 0);
#  endif
#endif
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::string stage = "reading the parameters";
  // For the line of an entry a check after parsing refuses.
  std::string file, text, declared;
  bool        parsed = false;
  const auto  where  = [&](const std::string &message) {
    const std::string line = parsed && stage.rfind("running", 0) != 0 ?
                                 pbx::where_set(message, declared, text, file) :
                                 std::string();
    return line.empty() ? line : "    " + line + "\n";
  };
  try
    {
      dealii::ParameterHandler prm;
      pbx::Solver::Simulation::declare_parameters(prm);
      {
        std::ostringstream s;
        prm.print_parameters(s, dealii::ParameterHandler::ShortText);
        declared = s.str();
      }

      const std::vector<std::string> args(argv + 1, argv + argc);
      if (args.size() == 1 && args[0] == "--print-parameters")
        {
          if (root)
            prm.print_parameters(std::cout, dealii::ParameterHandler::Text);
          return 0;
        }
      const bool validate = args.size() == 2 && args[0] == "--validate";
      const bool microstructure_only =
        args.size() == 2 && args[0] == "--microstructure";
      const bool resume = args.size() == 2 && args[0] == "--resume";
      if (resume)
        {
          // The scene is the checkpoint's own, in the folder it is in now.
          std::string folder = args[1];
          while (folder.size() > 1 && folder.back() == '/')
            folder.pop_back();
          file  = folder + "/checkpoint.h5";
          stage = "reading the checkpoint " + file;
          const pbx::Checkpoint::Info info =
            pbx::Checkpoint::read_info(file, MPI_COMM_WORLD);
          const unsigned int n =
            dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
          AssertThrow(info.n_processes == n,
                      dealii::ExcMessage(
                        "It was written by " +
                        std::to_string(info.n_processes) +
                        (info.n_processes == 1 ? " process" : " processes") +
                        "; resume it on as many (mpirun -np " +
                        std::to_string(info.n_processes) + "), not " +
                        std::to_string(n) + "."));
          std::istringstream input(info.parameters);
          prm.parse_input(input, file);
          prm.enter_subsection("Output");
          prm.set("Directory", folder);
          prm.leave_subsection();
          stage = "setting up the run of " + file;
          pbx::Solver::Simulation simulation(prm, MPI_COMM_WORLD);
          simulation.setup();
          stage = "resuming " + file;
          simulation.resume();
          return simulation.stop_signal() != 0 ?
                   128 + simulation.stop_signal() :
                   0;
        }
      if (!validate && !microstructure_only &&
          (args.size() != 1 || args[0].rfind("--", 0) == 0))
        {
          if (root)
            print_usage();
          return 2;
        }
      file = args.back();
      text = pbx::read_parameter_file(file);
      if (root && !pbx::sets_anything(text))
        std::cerr << "Warning: " << file
                  << " sets no parameter: this is the default scene.\n";
      stage = "parsing " + file;
      std::istringstream input(text);
      prm.parse_input(input, file);
      parsed = true;
      stage  = "checking " + file;
      pbx::Solver::Simulation simulation(prm, MPI_COMM_WORLD, text);
      if (microstructure_only)
        {
          simulation.write_microstructure();
          return 0;
        }
      // The set-up makes the checks that need the mesh (the time step
      // against the stable step, the number of steps); it writes nothing.
      stage = "setting up " + file;
      simulation.setup();
      if (validate)
        {
          if (root)
            std::cout << file << ": OK" << std::endl;
          return 0;
        }
      stage = "running " + file;
      simulation.run();
      // Stopped by SIGINT or SIGTERM: the results so far are written, and
      // the exit status says so, as the shell's does for a killed process.
      if (simulation.stop_signal() != 0)
        return 128 + simulation.stop_signal();
    }
  catch (dealii::ExceptionBase &exc)
    {
      // The message alone: what the input problem is, no stack trace.
      if (root)
        {
          std::ostringstream message;
          exc.print_info(message);
          std::cerr << "\nError while " << stage << ":\n"
                    << pbx::shortened(message.str()) << where(message.str())
                    << "Aborting!" << std::endl;
        }
      return 1;
    }
  catch (std::exception &exc)
    {
      if (root)
        std::cerr << "\nError while " << stage << ":\n"
                  << pbx::shortened(exc.what()) << "\n"
                  << where(exc.what()) << "Aborting!" << std::endl;
      return 1;
    }
  catch (...)
    {
      if (root)
        std::cerr << "\nUnknown error while " << stage << ". Aborting!"
                  << std::endl;
      return 1;
    }
  return 0;
}
