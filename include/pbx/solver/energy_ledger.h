#ifndef pbx_solver_energy_ledger_h
#define pbx_solver_energy_ledger_h

#include <deal.II/base/mpi.h>

#include <array>

namespace pbx
{
  namespace Solver
  {
    /**
     * What the time loop books on one process: the energies that are
     * increments of the steps and cannot be recomputed from the state
     * (J/m). Simulation::energies() adds what the state gives (kinetic,
     * strain, fracture energies) and sums over the processes.
     */
    struct EnergyLedger
    {
      /** Work of the prescribed top motion and of the impactor face. */
      double external_work = 0;
      /** Viscous dissipation of the binder. */
      double viscous = 0;
      /** Energy held by the cohesive faces at the last force evaluation
       * with energies. */
      double cohesive_recoverable = 0;
      /** Frictional heat by interface type. */
      std::array<double, 3> friction = {{0, 0, 0}};
      /** Taken out by contact and the support planes (Energies). */
      double contact_loss = 0;
      /** Fracture energy of the faces failed at t = 0, by type: not booked
       * as fracture of the run. */
      std::array<double, 3> initial_fracture = {{0, 0, 0}};
    };

    /** The energy ledger (J/m), named as the columns of energy.csv. */
    struct Energies
    {
      double external_work = 0;
      /** The kinetic energy of the scheme (TimeStepping::kinetic_energy()). */
      double                kinetic              = 0;
      double                strain_energy        = 0;
      double                cohesive_recoverable = 0;
      std::array<double, 3> fracture             = {{0, 0, 0}};
      double                viscous              = 0;
      std::array<double, 3> friction             = {{0, 0, 0}};
      /**
       * Taken out of the mechanics by contact: the loss of the inelastic
       * normal corrections, and the compression energy of node pairs that
       * fail in compression (their penalty K0 Delta_n^2/2 is not carried
       * over by the kinematic contact).
       */
      double contact_loss = 0;
      /** Heat in the temperature field (not summed: the field's total is
       * already global). */
      double thermal = 0;

      /** External work minus everything else. */
      double
      residual() const
      {
        return external_work - kinetic - strain_energy - cohesive_recoverable -
               fracture[0] - fracture[1] - fracture[2] - viscous - friction[0] -
               friction[1] - friction[2] - contact_loss;
      }

      /** These energies of one process summed over all processes, in one
       * reduction (collective); thermal is left as it is. */
      Energies
      sum_over_processes(const MPI_Comm comm) const
      {
        std::array<double, 12> v = {{external_work,
                                     kinetic,
                                     strain_energy,
                                     cohesive_recoverable,
                                     fracture[0],
                                     fracture[1],
                                     fracture[2],
                                     viscous,
                                     friction[0],
                                     friction[1],
                                     friction[2],
                                     contact_loss}};
        MPI_Allreduce(MPI_IN_PLACE,
                      v.data(),
                      v.size(),
                      MPI_DOUBLE,
                      MPI_SUM,
                      comm);
        Energies e;
        e.external_work        = v[0];
        e.kinetic              = v[1];
        e.strain_energy        = v[2];
        e.cohesive_recoverable = v[3];
        e.fracture             = {{v[4], v[5], v[6]}};
        e.viscous              = v[7];
        e.friction             = {{v[8], v[9], v[10]}};
        e.contact_loss         = v[11];
        e.thermal              = thermal;
        return e;
      }
    };
  } // namespace Solver
} // namespace pbx

#endif
