#ifndef pbx_solver_support_planes_h
#define pbx_solver_support_planes_h

#include <pbx/base/checkpoint.h>
#include <pbx/mesh/flat_mesh.h>

#include <array>
#include <utility>
#include <vector>

namespace pbx
{
  namespace Solver
  {
    /**
     * The impactor face y = L + u_top(t) and the anvil y = 0 as rigid,
     * frictionless planes. A free node that a step carried through one of
     * them is stopped there by an impulse on its y component (the hold rule
     * of contact: g^{n+1} >= min(0, g^n)). The impactor's share is part of
     * its reaction and work: its impulses over the last steps give a mean
     * force, part of the top reaction; the anvil's, of the bottom
     * reaction.
     */
    class SupportPlanes
    {
    public:
      /** The free y components of the owned nodes of @p mesh (not fixed,
       * not on the top), of a specimen of side @p side_length (m);
       * @p element_size is the band within which nodes are checked again
       * after a short correction (m). */
      void
      initialize(const Mesh::FlatMesh &mesh,
                 const double          side_length,
                 const double          element_size);

      /**
       * Hold the free nodes at the planes after a motion, of the nodes by at
       * most @p reach (m) and of the top to @p u_top_new (m): after the
       * predictor of a step of length @p dt in which the top moves from
       * @p u_top_old to @p u_top_new, and again after each correction of
       * the step (the same top displacements, the correction's reach).
       * Only the nodes that can have reached a plane are checked: those
       * near one at the last check of all of them, until the reaches and
       * the motion of the top since add up to the width of that band.
       * Returns the impactor's impulse on the specimen (N s/m), adds the
       * anvil's to @p anvil_impulse (N s/m, up positive), the impactor's
       * work on the nodes it holds to @p work and to @p loss what the nodes
       * lose beyond it (J/m).
       *
       * The work of an impulse J is booked as J times the mean of the
       * node's velocities after the corrections of this step and of the
       * last, (v^{n+1/2,+} + v^{n-1/2,+})/2 (contact.md, "Energy"), and the
       * plane's as J times the mean of its velocities over the two steps,
       * of this step and @p v_top_before (m/s, over the last one): a node
       * that rides on the plane loses nothing, also while the plane
       * accelerates.
       */
      double
      hold(double       *u,
           double       *v,
           const double *f,
           const double  dt,
           const double  u_top_old,
           const double  u_top_new,
           const double  v_top_before,
           double       &work,
           double       &loss,
           double       &anvil_impulse,
           const double  reach);

      /** How many times hold() checked all nodes. */
      unsigned int
      full_checks() const
      {
        return n_full_checks;
      }

      /** Record the impulses of the impactor @p impulse and of the anvil
       * @p anvil_impulse (N s/m) of step @p step of length @p dt (s),
       * besides m a - f of the nodes they hold. */
      void
      record(const unsigned int step,
             const double       impulse,
             const double       anvil_impulse,
             const double       dt)
      {
        impulses[step % window]       = {impulse, dt};
        anvil_impulses[step % window] = anvil_impulse;
      }

      /** Add to @p force the mean force of the recorded impulses of the
       * impactor over the last steps (N/m): a single step's impulse over dt
       * is not a force. */
      void
      add_mean_force(double &force) const;

      /** The same for the anvil (N/m, up positive). */
      double
      anvil_mean_force() const;

      /** Write the state that the steps change (checkpoints). */
      void
      save(Checkpoint::Writer &writer) const;

      /** Read it back into a SupportPlanes set up for the same scene. */
      void
      load(Checkpoint::Reader &reader);

    private:
      /** The sums over the window of the impactor's and the anvil's
       * impulses and of the steps' lengths. */
      std::array<double, 3>
      window_sums() const;

      const Mesh::FlatMesh *mesh = nullptr;
      double                L    = 0;
      double                band = 0;
      /** (local y dof, reference y) of the free y components. */
      std::vector<std::pair<unsigned int, double>> nodes;
      /** Entries of nodes within the band of a plane at the last check of
       * all nodes. */
      std::vector<unsigned int> near;
      /** How far from both planes the other nodes are at least (m); not
       * positive: unknown, the next call checks all nodes. */
      double clearance = 0;
      /** The top displacement of the last call (m). */
      double       checked_top   = 0;
      unsigned int n_full_checks = 0;

      static constexpr unsigned int                 window = 64;
      std::array<std::pair<double, double>, window> impulses;
      std::array<double, window>                    anvil_impulses;
    };
  } // namespace Solver
} // namespace pbx

#endif
