#ifndef pbx_solver_loading_h
#define pbx_solver_loading_h

#include <deal.II/base/parameter_handler.h>

namespace pbx
{
  namespace Solver
  {
    /**
     * The loading of the specimen (subsection "Loading", doc/theory.md): the
     * top surface moves down with a velocity that rises linearly to V0 over
     * the ramp time (free in x, or stuck); the bottom is fixed (or
     * sliding); the lateral sides are periodic (confined) or free
     * (unconfined).
     */
    struct Loading
    {
      bool   confined            = true;
      bool   sliding_bottom      = false;
      bool   stuck_top           = false; //!< top nodes held in x too
      double impact_velocity     = 50;    //!< V0 (m/s)
      double ramp_time           = 1e-6;  //!< t_ramp (s)
      double initial_temperature = 300;   //!< K

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);

      /** Top velocity (m/s, y, negative = down) at time t. */
      double
      velocity(const double t) const
      {
        return -impact_velocity * (t < ramp_time ? t / ramp_time : 1.);
      }

      /** Top displacement (m, y) at time t. */
      double
      displacement(const double t) const
      {
        return t < ramp_time ? -impact_velocity * t * t / (2 * ramp_time) :
                               -impact_velocity * (t - 0.5 * ramp_time);
      }

      /** Top acceleration (m/s^2, y) at time t. */
      double
      acceleration(const double t) const
      {
        return t < ramp_time ? -impact_velocity / ramp_time : 0.;
      }
    };
  } // namespace Solver
} // namespace pbx

#endif
