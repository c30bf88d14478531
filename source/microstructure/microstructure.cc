#include <pbx/microstructure/microstructure.h>


namespace pbx
{
  namespace Microstructure
  {
    namespace Factory
    {
      Registry<Declarer, Creator> &
      registry()
      {
        static Registry<Declarer, Creator> r("microstructure type");
        return r;
      }

      void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        const std::string names = registry().names();
        prm.enter_subsection("Microstructure");
        prm.declare_entry("Type",
                          "circles",
                          dealii::Patterns::Selection(names),
                          "Which microstructure fills the square; each type "
                          "reads the subsection of the same name. " +
                            registry().descriptions());
        for (const auto &[name, entry] : registry().entries())
          entry.declarer(prm);
        prm.leave_subsection();
      }

      std::unique_ptr<Microstructure>
      create(dealii::ParameterHandler &prm,
             const double              side_length,
             const double              element_size)
      {
        prm.enter_subsection("Microstructure");
        const std::string type  = prm.get("Type");
        const auto       &entry = registry().get(type);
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
        auto m = entry.creator(prm, side_length);
        prm.leave_subsection();
        return m;
      }
    } // namespace Factory
  }   // namespace Microstructure
} // namespace pbx
