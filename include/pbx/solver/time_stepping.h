#ifndef pbx_solver_time_stepping_h
#define pbx_solver_time_stepping_h

#include <pbx/mesh/flat_mesh.h>
#include <pbx/solver/stable_time_step.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace pbx
{
  namespace Solver
  {
    /**
     * The step length of the explicit scheme as the mesh deforms.
     *
     * The stable step of StableTimeStep is computed on the reference
     * geometry. A triangle that the deformation squeezes to a sliver vibrates
     * faster: for a linear triangle the element eigenvalue scales with the
     * squared gradients of its shape functions, which in the current
     * configuration are grad_x N_a = F^{-T} grad_X N_a. So every few steps
     * the current bulk bound is taken as
     * @f[ \omega_b^2 = \max_c\ \omega_{c,0}^2\,
     *     \frac{\max_a |F_c^{-T}\nabla_X N_a|^2}{\max_a |\nabla_X N_a|^2}, @f]
     * with omega_{c,0}^2 the reference element eigenvalue of cell c,
     * evaluated every step with F, and the step is shortened to
     * safety x 2/sqrt(omega_b^2 + omega_coh^2) (the cohesive bound does not
     * change with the deformation). It grows back
     * to the initial step when the cells recover. Without this a binder cell
     * squeezed between two grains to a fifth of its height at 7 % strain
     * became unstable at the reference step and flung its nodes out at
     * thousands of m/s.
     */
    class StepSizeControl
    {
    public:
      /**
       * @p initial_step is the step of the reference geometry (s), @p safety
       * the fraction of the stable step used, @p cell_omega2 the reference
       * element eigenvalue of every cell (1/s^2).
       */
      void
      initialize(const Mesh::FlatMesh      &mesh,
                 const StableTimeStep      &reference,
                 const std::vector<double> &cell_omega2,
                 const double               initial_step,
                 const double               safety);

      /**
       * The factor r_c by which the deformation gradient @p Fc (4 values)
       * raises the eigenvalue of flat cell @p c: max_a |F^-T grad_X N_a|^2 /
       * max_a |grad_X N_a|^2 (the squared reference height over the current
       * one). Cheap: the time loop evaluates it for every cell and step
       * along with F.
       */
      double
      ratio(const unsigned int c, const double *Fc) const
      {
        const double *g       = &mesh->cell_gradients[6 * c];
        const double  inv_J   = 1. / (Fc[0] * Fc[3] - Fc[1] * Fc[2]);
        double        largest = 0;
        for (unsigned int a = 0; a < 3; ++a)
          {
            // F^-T grad N = [[F_yy, -F_yx], [-F_xy, F_xx]] grad N / J
            const double gx = Fc[3] * g[2 * a] - Fc[2] * g[2 * a + 1];
            const double gy = -Fc[1] * g[2 * a] + Fc[0] * g[2 * a + 1];
            largest         = std::max(largest, gx * gx + gy * gy);
          }
        return largest * inv_J * inv_J * inverse_gradient2[c];
      }

      /** omega_c0^2 r_c of cell @p c (1/s^2). */
      double
      omega2(const unsigned int c, const double *Fc) const
      {
        return omega2_reference[c] * ratio(c, Fc);
      }

      /** The step (s) for the largest bulk eigenvalue @p omega2_bulk over
       * all cells: safety x 2/sqrt(omega2_bulk + omega_coh^2). */
      double
      step_for(const double omega2_bulk) const
      {
        return safety * 2. / std::sqrt(omega2_bulk + omega2_cohesive);
      }

      double
      initial_step() const
      {
        return initial;
      }

    private:
      const Mesh::FlatMesh *mesh = nullptr;
      std::vector<double>   omega2_reference;  // omega_c0^2 (1/s^2)
      std::vector<double>   inverse_gradient2; // 1 / max_a |grad_X N_a|^2
      double                omega2_cohesive = 0;
      double                initial         = 0;
      double                safety          = 0;
    };
  } // namespace Solver
} // namespace pbx

#endif
