#ifndef pbx_contact_heat_partition_h
#define pbx_contact_heat_partition_h

#include <pbx/cohesive/bilinear_law.h>
#include <pbx/heat/thermal_properties.h>

#include <array>
#include <cmath>

namespace pbx
{
  namespace Contact
  {
    using Heat::ThermalProperties;

    /**
     * The split of frictional heat between the two sides of a contact (paper
     * eq. 17):
     * @f[
     *   \frac{h_1}{h_2} = \sqrt{\frac{k_1\rho_1c_1}{k_2\rho_2c_2}}, \qquad
     *   h_1 + h_2 = q, \qquad
     *   h_1 = q\,\frac{e_1}{e_1 + e_2}
     * @f]
     * with the effusivities e_i = sqrt(k_i rho_i c_i). Two sides of the same
     * phase get half each.
     */
    class HeatPartition
    {
    public:
      HeatPartition() = default;

      /** From the properties of phase 0 (binder) and phase 1 (grain). */
      explicit HeatPartition(const std::array<ThermalProperties, 2> &phases)
      {
        const auto split =
          Heat::split_frictional_heat(1., phases[0], phases[1]);
        fraction[0][0] = fraction[1][1] = 0.5;
        fraction[0][1]                  = split.first;
        fraction[1][0]                  = split.second;
      }

      /** Fraction of the heat that goes to a side of @p phase when the other
       * side has @p other_phase. */
      double
      share(const unsigned int phase, const unsigned int other_phase) const
      {
        return fraction[phase][other_phase];
      }

      /**
       * Split @p heat (J/m) produced between a side of phase @p phase_1 and
       * one of phase @p phase_2: h1 + h2 = heat, h1/h2 by eq. 17.
       */
      void
      split(const double       heat,
            const unsigned int phase_1,
            const unsigned int phase_2,
            double            &h1,
            double            &h2) const
      {
        h1 = heat * fraction[phase_1][phase_2];
        h2 = heat - h1;
      }

    private:
      double fraction[2][2] = {{0.5, 0.5}, {0.5, 0.5}};
    };

    /**
     * Frictional work (J/m) booked by interface type: the columns
     * friction_grain, friction_matrix, friction_interface of energy.csv.
     */
    struct FrictionLedger
    {
      std::array<double, Cohesive::n_interface_types> work = {{0, 0, 0}};

      void
      add(const unsigned int type, const double w)
      {
        work[type] += w;
      }

      double
      total() const
      {
        return work[0] + work[1] + work[2];
      }
    };
  } // namespace Contact
} // namespace pbx

#endif
