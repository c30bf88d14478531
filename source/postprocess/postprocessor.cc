#include <pbx/postprocess/postprocessor.h>

#include <deal.II/base/utilities.h>

#include <algorithm>

namespace pbx
{
  namespace Postprocess
  {
    namespace PostprocessorFactory
    {
      Registry<Declarer, Creator> &
      registry()
      {
        static Registry<Declarer, Creator> r("postprocessor");
        return r;
      }

      std::vector<std::unique_ptr<Postprocessor>>
      create(const std::string &selection)
      {
        const auto names = dealii::Utilities::split_string_list(selection, ',');
        for (const auto &name : names)
          registry().get(name); // an unknown name is an error
        std::vector<std::unique_ptr<Postprocessor>> result;
        for (const auto &[name, entry] : registry().entries())
          if (std::find(names.begin(), names.end(), name) != names.end())
            result.push_back(entry.creator());
        return result;
      }
    } // namespace PostprocessorFactory
  }   // namespace Postprocess
} // namespace pbx
