#ifndef pbx_solver_stable_time_step_h
#define pbx_solver_stable_time_step_h

#include <pbx/cohesive/bilinear_law.h>
#include <pbx/mesh/flat_mesh.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <string>
#include <vector>

namespace pbx
{
  namespace Solver
  {
    /** Instantaneous elastic moduli and density of a phase. */
    struct PhaseStiffness
    {
      double lambda  = 0; //!< Pa
      double mu      = 0; //!< Pa
      double density = 0; //!< kg/m^3
    };

    /**
     * The stable step of the explicit central-difference scheme.
     *
     * With lumped mass M, the scheme is stable for dt < 2/omega_max with
     * omega_max^2 the largest eigenvalue of M^-1 K. K = K_bulk + K_cohesive,
     * so omega_max^2 <= omega_bulk^2 + omega_cohesive^2 (Weyl), where
     * - omega_bulk^2 is the largest element eigenvalue of M_e^-1 K_e over all
     *   triangles (an upper bound by the element eigenvalue theorem), with
     *   the instantaneous moduli; for a triangle of altitude h it is close to
     *   (2 c_d / h)^2 with the dilatational wave speed c_d;
     * - omega_cohesive^2 is the Gershgorin bound of the node-pair springs of
     *   stiffness K0 w: max over nodes of sum_j k_ij (1/m_i + 1/sqrt(m_i
     *   m_j)).
     */
    struct StableTimeStep
    {
      double bulk     = 0; //!< 2/omega_bulk (s)
      double cohesive = 0; //!< 2/omega_cohesive (s)
      double combined = 0; //!< 2/sqrt(omega_bulk^2 + omega_cohesive^2) (s)
      /** Smallest of h/c_d over all triangles (s), for reference. */
      double wave_transit = 0;

      /** "bulk" or "cohesive": the smaller of the two limits. */
      std::string
      limited_by() const
      {
        return bulk <= cohesive ? "bulk" : "cohesive";
      }
    };

    /** Largest eigenvalue of M_e^-1 K_e of a linear triangle (1/s^2). */
    double
    element_eigenvalue(const double         *gradients,
                       const double          area,
                       const PhaseStiffness &phase);

    /**
     * Evaluate the limits above on the mesh (collective over the
     * communicator of the mesh's partitioner). With @p cell_omega2 the
     * element eigenvalue of every locally owned cell is stored there.
     */
    StableTimeStep
    estimate_stable_time_step(
      const Mesh::FlatMesh                                     &mesh,
      const dealii::LinearAlgebra::distributed::Vector<double> &mass,
      const std::array<PhaseStiffness, 2>                      &phases,
      const Cohesive::CohesiveLaws                             &cohesive_laws,
      std::vector<double> *cell_omega2 = nullptr);
  } // namespace Solver
} // namespace pbx

#endif
