#ifndef pbx_solver_time_stepping_h
#define pbx_solver_time_stepping_h

#include <pbx/base/checkpoint.h>
#include <pbx/cohesive/bilinear_law.h>
#include <pbx/cohesive/cohesive_forces.h>
#include <pbx/material/bulk_forces.h>
#include <pbx/mesh/flat_mesh.h>
#include <pbx/solver/energy_ledger.h>
#include <pbx/solver/loading.h>
#include <pbx/solver/stable_time_step.h>
#include <pbx/solver/support_planes.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace pbx
{
  namespace Contact
  {
    class ContactSurfaces;
  }
  namespace Heat
  {
    class TemperatureField;
  }
} // namespace pbx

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
     * configuration are grad_x N_a = F^{-T} grad_X N_a. So every step the
     * current bulk bound is taken as
     * @f[ \omega_b^2 = \max_c\ \omega_{c,0}^2\,
     *     \frac{\max_a |F_c^{-T}\nabla_X N_a|^2}{\max_a |\nabla_X N_a|^2}, @f]
     * with omega_{c,0}^2 the reference element eigenvalue of cell c
     * (evaluated with F in the cell loop), and the step is shortened to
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
        const auto   g       = mesh->cell_gradients(c);
        const double inv_J   = 1. / (Fc[0] * Fc[3] - Fc[1] * Fc[2]);
        double       largest = 0;
        for (unsigned int a = 0; a < 3; ++a)
          {
            // F^-T grad N = [[F_yy, -F_yx], [-F_xy, F_xx]] grad N / J
            const double gx = Fc[3] * g[2 * a] - Fc[2] * g[2 * a + 1];
            const double gy = -Fc[1] * g[2 * a] + Fc[0] * g[2 * a + 1];
            largest         = std::max(largest, gx * gx + gy * gy);
          }
        return largest * inv_J * inv_J * inverse_gradient2[c];
      }

      /** omega_c0^2 r_c of cell @p c (1/s^2): the definition, one cell at a
       * time; the time loop takes the same numbers from the lanes version
       * below (unit/time_step_control compares the two to the bit). */
      double
      omega2(const unsigned int c, const double *Fc) const
      {
        return omega2_reference[c] * ratio(c, Fc);
      }

      /**
       * omega2() of the @p n <= n_lanes cells from @p c0 in SIMD lanes, to
       * the bit: @p F their deformation gradients and @p g their reference
       * shape function gradients (grad_X N_a, x then y, a = 0, 1, 2) by
       * component, the lanes past the last cell repeating it
       * (Material::BulkForces::update_deformation()).
       */
      Lanes
      omega2(const unsigned int c0,
             const unsigned int n,
             const Lanes       *F,
             const Lanes       *g) const
      {
        alignas(64) double reference[n_lanes], inverse[n_lanes];
        for (unsigned int l = 0; l < n_lanes; ++l)
          {
            const unsigned int c = c0 + std::min(l, n - 1);
            reference[l]         = omega2_reference[c];
            inverse[l]           = inverse_gradient2[c];
          }
        const Lanes inv_J   = 1. / (F[0] * F[3] - F[1] * F[2]);
        Lanes       largest = Lanes{};
        for (unsigned int a = 0; a < 3; ++a)
          {
            const Lanes gx = F[3] * g[2 * a] - F[2] * g[2 * a + 1];
            const Lanes gy = -F[1] * g[2 * a] + F[0] * g[2 * a + 1];
            const Lanes r  = gx * gx + gy * gy;
            largest        = largest < r ? r : largest; // std::max
          }
        return load_lanes(reference) *
               (largest * inv_J * inv_J * load_lanes(inverse));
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

    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * The time loop cannot go on (an inverted cell, a solution that is no
     * longer finite); thrown on every process at once. Simulation::run()
     * writes the results so far before it passes the message on.
     */
    class StepFailure : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /**
     * The initial step (s): with @p requested = "auto" the largest step
     * below @p safety_factor times the stable step that divides
     * @p end_time (s) into whole steps; else the number of seconds it holds,
     * refused above the stable step. A run that needs more than
     * @p maximum_steps steps (0: no limit) is refused.
     */
    double
    choose_time_step(const std::string    &requested,
                     const double          safety_factor,
                     const double          end_time,
                     const double          maximum_steps,
                     const StableTimeStep &stable_step);

    /**
     * What the step acts on: the parts of the model, set up and owned by
     * Simulation. contact and heat are null when the scene does without
     * them.
     */
    struct Model
    {
      const Mesh::FlatMesh         *mesh            = nullptr;
      const Loading                *loading         = nullptr;
      double                        side_length     = 0; //!< L (m)
      double                        element_size    = 0; //!< h (m)
      Material::BulkForces         *bulk_forces     = nullptr;
      Cohesive::CohesiveForces     *cohesive_forces = nullptr;
      const Cohesive::CohesiveLaws *cohesive        = nullptr;
      Contact::ContactSurfaces     *contact         = nullptr;
      Heat::TemperatureField       *heat            = nullptr;
      /** What the steps book (this process's share). */
      EnergyLedger *ledger = nullptr;
    };

    /**
     * The explicit central-difference step on the flat arrays
     * (doc/theory.md, time integration and loading):
     *
     *   v^{n+1/2} = v^n + dt/2 a^n                 (free dofs)
     *   u^{n+1}   = u^n + dt v^{n+1/2}             (prescribed: exact u(t))
     *   contact and support planes correct u^{n+1}, v^{n+1/2}
     *   f^{n+1}   = f_bulk(u^{n+1}) + f_coh(u^{n+1})
     *   v^{n+1}   = v^{n+1/2} + dt/2 f^{n+1}/m     (lumped mass rho A / 3)
     *
     * then the thermal step (operator splitting) and the step length for the
     * deformation (StepSizeControl). The reaction r = m a_prescribed - f on
     * the loaded dofs gives the top reaction and, integrated with the
     * trapezoidal rule over the displacement increments, the external work
     * (the loading is displacement-controlled).
     */
    class TimeStepping
    {
    public:
      /** Wall time and work of the steps so far. */
      struct Statistics
      {
        double step_seconds    = 0; //!< all of the steps (s)
        double cell_seconds    = 0; //!< their cell loops (s)
        double face_seconds    = 0; //!< their face loops (s)
        double contact_seconds = 0; //!< their contact (s)
        /** Their exchanges of ghost values and force sums and the step's
         * reduction (s): on the less loaded process, mostly waiting. */
        double        communication_seconds = 0;
        unsigned long contact_sweeps        = 0; //!< Jacobi sweeps of contact
        /** Largest penetration left by contact on this process (m). */
        double max_penetration = 0;
        /** The stiffest face moment of the run, against the penalty
         * (Cohesive::CohesiveForces::stiffest_moment()). */
        double       largest_moment_ratio = 0;
        double       smallest_step        = 0; //!< s
        unsigned int step_changes         = 0;
      };

      explicit TimeStepping(const MPI_Comm comm);

      // Model and the step control point into the parts and the mesh.
      TimeStepping(const TimeStepping &) = delete;
      TimeStepping &
      operator=(const TimeStepping &) = delete;

      /**
       * Vectors, support planes and step control for @p model, with the
       * step @p dt (s) that is the fraction @p safety of the @p reference
       * stable step, @p cell_omega2 the reference element eigenvalue of
       * every cell (1/s^2); then the forces at rest.
       */
      void
      initialize(const Model               &model,
                 const StableTimeStep      &reference,
                 const std::vector<double> &cell_omega2,
                 const double               dt,
                 const double               safety);

      /**
       * One step of length dt, or shorter so as not to pass @p stop_time;
       * with @p with_energy the recoverable cohesive energy is updated.
       * Throws StepFailure (on every process) when the mesh cannot follow
       * the deformation.
       */
      void
      make_one_step(const bool with_energy, const double stop_time);

      /** Steps up to @p end_time, with_energy on the last two. */
      void
      advance_to(const double end_time);

      const Vector &
      displacement() const
      {
        return current_u;
      }

      /** The displacement and velocity with their ghost entries up to date
       * (for output). */
      void
      update_ghost_values();

      const Vector &
      velocity() const
      {
        return current_v;
      }

      /**
       * This process's share of the kinetic energy of the scheme (J/m):
       * m |v_n|^2 / 2 - dt^2 |f_n|^2 / (8 m) on the free components, with dt
       * the last step, and m |v_n|^2 / 2 on the prescribed ones, less what
       * the changes of the step length moved (theory.md, "Energy ledger").
       */
      double
      kinetic_energy() const;

      double
      time() const
      {
        return current_time;
      }

      unsigned int
      step_number() const
      {
        return n_steps;
      }

      /** The current step length (s). */
      double
      time_step() const
      {
        return dt;
      }

      /** The step of the reference geometry (s). */
      double
      initial_time_step() const
      {
        return step_control.initial_step();
      }

      /** The force of the top on the specimen, y (N/m, this process's
       * share): the reactions of the loaded dofs and the mean force of the
       * impactor's impulses. */
      double
      top_force() const;

      /** The force of the bottom on the specimen, y (N/m, up positive, this
       * process's share): the reactions -f of the held y dofs at the last
       * force evaluation and the mean force of the anvil's impulses. */
      double
      bottom_force() const;

      const Statistics &
      statistics() const
      {
        return stats;
      }

      /** Write the state that the steps change (checkpoints). */
      void
      save(Checkpoint::Writer &writer) const;

      /** Read it back into a TimeStepping set up for the same scene. */
      void
      load(Checkpoint::Reader &reader);

    private:
      /** Internal forces at the current displacement (into f), the bulk
       * laws advanced over @p step. */
      template <bool with_energy>
      void
      compute_forces(const double step);

      /** Shorten (or restore) dt for the current deformation; throws
       * StepFailure when it has fallen below minimum_step_fraction of the
       * initial step. Collective. */
      void
      adapt_time_step();

      /** The law's compression_note() of @p phase, with a space before it,
       * for the messages of a squeezed or inverted cell. */
      std::string
      compression_note(const unsigned int phase) const;

      /** Throw StepFailure naming the first inverted cell (collective). */
      [[noreturn]] void
      report_inverted_cell(const unsigned int cell) const;

      /** sum |f_i|^2 / m_i over the owned free components (N^2/(kg m)). */
      double
      free_force_norm() const;

      /** Apply the contact corrections of the predicted motion of a step of
       * length @p dt in which the top moves from @p u_top_old to
       * @p u_top_new (at @p v_top_before over the last step, m/s); adds the
       * impulses they cause of the impactor to @p impulse and of the anvil
       * to @p anvil_impulse (N s/m), and the impactor's work to
       * @p impactor_work (J/m). */
      void
      correct_contact(const double dt,
                      const double u_top_old,
                      const double u_top_new,
                      const double v_top_before,
                      double      &impulse,
                      double      &impactor_work,
                      double      &anvil_impulse);

      MPI_Comm comm;
      Model    model;

      /** A run stops when the deformation needs a step below this fraction
       * of the initial one. */
      static constexpr double minimum_step_fraction = 0.1;

      /** u, v and f, owned and ghost entries. */
      Vector          current_u, current_v;
      Vector          current_f;
      Vector          contact_scratch; // with contact
      StepSizeControl step_control;
      SupportPlanes   supports;
      /** Top and bottom y dofs -> index into top_dofs and bottom_dofs
       * (with contact). */
      std::unordered_map<unsigned int, unsigned int> top_slot, bottom_slot;
      std::vector<double> top_reaction;  // per top dof, at the last step
      std::vector<double> top_increment; // per top dof, scratch
      /** 1 for the owned components whose motion is prescribed (fixed and
       * top dofs), 0 for the free ones. */
      std::vector<unsigned char> prescribed;
      /** Whether any process has contact to correct (set each step). */
      bool contact_active = false;
      /** Largest bulk eigenvalue of the deformed cells at the last force
       * evaluation (1/s^2), over all processes. */
      double bulk_omega2 = 0;
      /** Flat index of the cell that has it, if this process's. */
      unsigned int worst_cell = ~0u;
      double       dt         = 0;
      /** The length of the last step taken (s; 0 before the first). */
      double last_step = 0;
      /** What the changes of the step length moved in the kinetic energy of
       * the scheme, (dt_old^2 - dt_new^2) |f|^2 / (8 m) on the free
       * components at each change, this process's share (J/m). */
      double       step_change_energy = 0;
      double       current_time       = 0;
      unsigned int n_steps            = 0;
      Statistics   stats;
    };
  } // namespace Solver
} // namespace pbx

#endif
