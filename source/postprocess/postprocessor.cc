#include <pbx/base/atomic_file.h>
#include <pbx/postprocess/postprocessor.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <filesystem>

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

    void
    save_file_size(const MPI_Comm      comm,
                   const std::string  &path,
                   Checkpoint::Writer &writer)
    {
      if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      std::error_code   ec;
      const std::size_t size = std::filesystem::file_size(path, ec);
      writer.put(ec ? std::size_t(0) : size);
    }

    void
    restore_file_size(const MPI_Comm      comm,
                      const std::string  &path,
                      Checkpoint::Reader &reader)
    {
      std::string problem;
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::size_t size = 0;
          try
            {
              reader.get(size);
            }
          catch (const std::exception &e)
            {
              problem = e.what();
            }
          std::error_code   ec;
          const std::size_t now = std::filesystem::file_size(path, ec);
          if (problem.empty() && (ec || now < size))
            problem = "it is shorter than when the checkpoint was written (" +
                      std::to_string(size) + " bytes): it cannot be resumed";
          if (problem.empty())
            std::filesystem::resize_file(path, size, ec);
          if (problem.empty() && ec)
            problem = ec.message();
        }
      problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
      AssertThrow(problem.empty(),
                  dealii::ExcMessage("Resuming " + path + ": " + problem));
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

      std::vector<std::string>
      selected_names(const std::string &selection)
      {
        const auto names = dealii::Utilities::split_string_list(selection, ',');
        for (const auto &name : names)
          registry().get(name); // an unknown name is an error
        std::vector<std::string> result;
        for (const auto &[name, entry] : registry().entries())
          if (std::find(names.begin(), names.end(), name) != names.end())
            result.push_back(name);
        return result;
      }

      std::vector<std::unique_ptr<Postprocessor>>
      create(const std::string &selection, dealii::ParameterHandler &prm)
      {
        std::vector<std::unique_ptr<Postprocessor>> result;
        for (const auto &name : selected_names(selection))
          result.push_back(registry().get(name).creator(prm));
        return result;
      }
    } // namespace PostprocessorFactory
  }   // namespace Postprocess
} // namespace pbx
