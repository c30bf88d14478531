#include <pbx/microstructure/microstructure.h>

#include <map>
#include <utility>

namespace pbx
{
  namespace Microstructure
  {
    namespace Factory
    {
      namespace
      {
        std::map<std::string, std::pair<Declarer, Creator>> &
        registry()
        {
          static std::map<std::string, std::pair<Declarer, Creator>> r;
          return r;
        }
      } // namespace

      bool
      register_type(const std::string &name,
                    const Declarer    &declarer,
                    const Creator     &creator)
      {
        registry()[name] = {declarer, creator};
        return true;
      }

      void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        std::string names;
        for (const auto &entry : registry())
          names += (names.empty() ? "" : "|") + entry.first;
        prm.enter_subsection("Microstructure");
        prm.declare_entry(
          "Type",
          "circles",
          dealii::Patterns::Selection(names),
          "Which microstructure fills the square: " + names +
            ". Each type reads the subsection of the same name.");
        for (const auto &entry : registry())
          entry.second.first(prm);
        prm.leave_subsection();
      }

      std::unique_ptr<Microstructure>
      create(dealii::ParameterHandler &prm,
             const double              side_length,
             const double              element_size)
      {
        prm.enter_subsection("Microstructure");
        const std::string type = prm.get("Type");
        const auto        it   = registry().find(type);
        AssertThrow(it != registry().end(),
                    dealii::ExcMessage("Unknown microstructure type <" + type +
                                       ">."));
        prm.enter_subsection(type);
        try
          {
            prm.set("Mesh element size", element_size);
          }
        catch (const dealii::ParameterHandler::ExcEntryUndeclared &)
          {
            // this type does not measure itself on the mesh
          }
        prm.leave_subsection();
        auto m = it->second.second(prm, side_length);
        prm.leave_subsection();
        return m;
      }
    } // namespace Factory
  }   // namespace Microstructure
} // namespace pbx
