#include <pbx/cohesive/zone_criteria.h>

#include <cmath>

namespace pbx
{
  namespace Cohesive
  {
    ZoneCriteria
    zone_criteria(const BilinearParameters &p,
                  const double              E_soft,
                  const double              nu_soft,
                  const double              E_stiff,
                  const double              h)
    {
      ZoneCriteria result;
      result.zone_length = 9 * M_PI / 32 * E_soft / (1 - nu_soft * nu_soft) *
                           p.fracture_energy() /
                           (p.maximum_traction * p.maximum_traction);
      result.zone_elements   = result.zone_length / h;
      result.stiffness_ratio = E_stiff / (p.initial_stiffness() * h);
      return result;
    }
  } // namespace Cohesive
} // namespace pbx
