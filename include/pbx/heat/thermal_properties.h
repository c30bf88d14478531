#ifndef pbx_heat_thermal_properties_h
#define pbx_heat_thermal_properties_h

#include <cmath>
#include <utility>

namespace pbx
{
  namespace Heat
  {
    /** Thermal properties of one phase. */
    struct ThermalProperties
    {
      double density       = 0; //!< rho (kg/m^3)
      double specific_heat = 0; //!< c (J/(kg K))
      double conductivity  = 0; //!< k (W/(m K))

      /** Thermal effusivity sqrt(k rho c) (J/(m^2 K s^(1/2))). */
      double
      effusivity() const
      {
        return std::sqrt(conductivity * density * specific_heat);
      }
    };

    /**
     * Eq. 17: the parts (Q_1, Q_2) of a frictional heat @p q generated
     * between materials @p m1 and @p m2, Q_1 + Q_2 = q and
     * Q_1 / Q_2 = sqrt(k_1 rho_1 c_1 / (k_2 rho_2 c_2)); half each if neither
     * conducts.
     */
    inline std::pair<double, double>
    split_frictional_heat(const double             q,
                          const ThermalProperties &m1,
                          const ThermalProperties &m2)
    {
      const double e1 = m1.effusivity(), e2 = m2.effusivity();
      if (e1 + e2 == 0)
        return {0.5 * q, 0.5 * q};
      const double q1 = q * e1 / (e1 + e2);
      return {q1, q - q1};
    }
  } // namespace Heat
} // namespace pbx

#endif
