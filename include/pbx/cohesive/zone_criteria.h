#ifndef pbx_cohesive_zone_criteria_h
#define pbx_cohesive_zone_criteria_h

#include <pbx/cohesive/bilinear_law.h>

namespace pbx
{
  namespace Cohesive
  {
    /**
     * The element-size criteria of a cohesive law on a mesh of size h
     * (doc/theory.md, cohesive-zone criteria):
     * - resolution of the cohesive zone, whose length is
     *   l_cz = 9 pi/32 E' Phi0 / T_max^2 with E' = E/(1 - nu^2) of the
     *   softer bulk beside the surface: l_cz / h >= 3;
     * - stiffness reduction by the compliance of intact surfaces:
     *   E/(K0 h) <= 0.1 with E of the stiffer bulk (under 10 % softer).
     */
    struct ZoneCriteria
    {
      double zone_length     = 0; //!< l_cz (m)
      double zone_elements   = 0; //!< l_cz / h
      double stiffness_ratio = 0; //!< E/(K0 h)

      bool
      resolved() const
      {
        return zone_elements >= 3;
      }

      bool
      stiff_enough() const
      {
        return stiffness_ratio <= 0.1;
      }
    };

    /**
     * The criteria of the law @p p at element size @p h (m), with the
     * Young's modulus @p E_soft (Pa) and Poisson's ratio @p nu_soft of the
     * softer bulk and the Young's modulus @p E_stiff (Pa) of the stiffer.
     */
    ZoneCriteria
    zone_criteria(const BilinearParameters &p,
                  const double              E_soft,
                  const double              nu_soft,
                  const double              E_stiff,
                  const double              h);
  } // namespace Cohesive
} // namespace pbx

#endif
