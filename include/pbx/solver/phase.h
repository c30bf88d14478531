#ifndef pbx_solver_phase_h
#define pbx_solver_phase_h

#include <pbx/material/bulk_law.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>

namespace pbx
{
  namespace Solver
  {
    /** A phase: its density, specific heat and bulk law (subsections
     * "Grain" and "Binder"). */
    struct Phase
    {
      std::string                        name;
      double                             density       = 0;
      double                             specific_heat = 0;
      std::unique_ptr<Material::BulkLaw> law;

      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const std::string        &name);

      /** Read the subsection @p name; an error names the phase and its law.
       */
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::string &name);
    };
  } // namespace Solver
} // namespace pbx

#endif
