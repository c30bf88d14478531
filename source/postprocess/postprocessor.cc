#include <pbx/base/atomic_file.h>
#include <pbx/postprocess/postprocessor.h>

#include <deal.II/base/utilities.h>

#include <algorithm>

namespace pbx
{
  namespace Postprocess
  {
    void
    write_on_root(const MPI_Comm     comm,
                  const std::string &path,
                  const std::string &text)
    {
      std::string problem;
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        try
          {
            write_atomically(path, text);
          }
        catch (const std::exception &e)
          {
            problem = e.what();
          }
      problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
      AssertThrow(problem.empty(),
                  dealii::ExcMessage("Cannot write " + path + ": " + problem));
    }

    namespace PostprocessorFactory
    {
      Registry<Declarer, Creator> &
      registry()
      {
        static Registry<Declarer, Creator> r("postprocessor");
        return r;
      }

      void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        for (const auto &[name, entry] : registry().entries())
          entry.declarer(prm);
      }

      std::vector<std::unique_ptr<Postprocessor>>
      create(const std::string &selection, dealii::ParameterHandler &prm)
      {
        const auto names = dealii::Utilities::split_string_list(selection, ',');
        for (const auto &name : names)
          registry().get(name); // an unknown name is an error
        std::vector<std::unique_ptr<Postprocessor>> result;
        for (const auto &[name, entry] : registry().entries())
          if (std::find(names.begin(), names.end(), name) != names.end())
            result.push_back(entry.creator(prm));
        return result;
      }
    } // namespace PostprocessorFactory
  }   // namespace Postprocess
} // namespace pbx
