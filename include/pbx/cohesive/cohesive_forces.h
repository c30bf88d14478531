#ifndef pbx_cohesive_cohesive_forces_h
#define pbx_cohesive_cohesive_forces_h

#include <pbx/base/checkpoint.h>
#include <pbx/cohesive/bilinear_law.h>
#include <pbx/mesh/flat_mesh.h>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace pbx
{
  namespace Cohesive
  {
    struct FaceFrame;

    /**
     * The cohesive faces of the time loop: the state lambda_max of the two
     * node pairs of every face of a FlatMesh, and the face kernel that adds
     * their forces.
     *
     * Each face has two node pairs, with the Lobatto weight w = |face|/2,
     * in the current frame of the face (FaceFrame, shared with the contact
     * module): the tangent t follows the mid-surface, n = (-t_y, t_x) points
     * from the minus to the plus side, and the separation is
     * Delta = u+ - u- (the two nodes coincide in the reference configuration,
     * periodic pairs included). The forces are the gradient of the face's
     * energy, the turn of the frame (the moment) included.
     *
     * A damaged pair is stiffer in compression (the penalty K0) than in
     * tension (the secant K_s = K0 eta0/eta): where the central-difference
     * step carries it across Delta_n = 0, the trapezoidal work of the law's
     * force differs from the change of its energy by
     * w (K0 - K_s) |Delta_n^n Delta_n^{n+1}| / 2, lost on closing and
     * created on opening. So that no energy is created, a damaged pair keeps
     * the compression branch for the one evaluation in which it opens
     * (T_n = K0 Delta_n; the excess over the law is remembered): every
     * crossing then loses energy or none. The differences are booked
     * (StepEnergies::crossing_loss) and the ledger closes (doc/theory.md,
     * "Damaged faces crossing Delta_n = 0").
     *
     * A failed pair has no traction in tension or shear. With
     * hold_failed_pairs() (contact on) it keeps the compression branch,
     * T_n = K0 min(Delta_n, 0), with its crossings of Delta_n = 0 treated
     * as a damaged pair's (K_s = 0), until contact releases it to
     * node-to-segment contact (release_pair()): closed cracks then carry
     * compression as the intact faces do, and a penetration that the
     * contact corrector leaves is pushed back by a conservative force
     * rather than held for good (doc/contact.md, "Chains of held pairs").
     * At the release the compression energy it holds goes (released).
     * Without contact a failed pair carries nothing, and a face whose two
     * pairs have failed is skipped. So is a
     * face whose two sides have turned by more than a right angle against
     * each other (FaceFrame::sides_turned_over(): a crack opened past its
     * tip about the one pair still holding): it fails as a whole, its
     * mid-surface frame being no longer one the law can be resolved in (as
     * the sides fold back over each other it shrinks to nothing and the
     * moment, which grows as 1/|tau|, blows the step up; doc/stability.md).
     * The energy its pairs held goes with the failure (released). The pairs
     * that fail in a step are listed (new_failures()), so that whoever holds
     * failed faces apart can take them over.
     */
    class CohesiveForces
    {
    public:
      /** What a force evaluation adds to the ledger (J/m). */
      struct StepEnergies
      {
        /** Compression energy of the pairs that failed in this evaluation
         * (without hold_failed_pairs()) or that contact released since the
         * last one (with it), and the energy held by the pairs of faces
         * that turned over: it goes with the failure or the release
         * (contact holds a pair without storing energy). */
        double released = 0;
        /** Elastic energy stored in the faces, if asked for. */
        double recoverable = 0;
        /** Lost by damaged pairs crossing Delta_n = 0 (add_forces()): the
         * trapezoidal work of their forces over the step minus the change
         * of their energy, with the sign of a loss. Positive over every
         * crossing; a single step's share may have either sign. */
        double crossing_loss = 0;
      };

      /**
       * All faces of @p mesh intact, then those the laws fail at t = 0
       * (CohesiveLaws::initially_failed()); these are in new_failures().
       * Returns the fracture energy of the faces failed at t = 0 per
       * interface type (J/m): it is not part of a run's ledger.
       */
      std::array<double, n_interface_types>
      initialize(const Mesh::FlatMesh &mesh, const CohesiveLaws &laws);

      /**
       * Add the forces of the intact faces at the displacement @p u (local
       * numbering, ghosts included) to @p f, and advance the face states.
       * With @p with_energy, also the recoverable energy.
       *
       * The faces go in blocks: the forces of a block's faces are first
       * computed side by side (SIMD) as if both pairs of each were on the
       * elastic branch of the law or failed and held in compression
       * (without a crossing of Delta_n = 0 or an excess traction left), and
       * are added from there for the faces whose pairs are; every other
       * face is evaluated on its own, with softening, failure, crossings,
       * releases and turn-over. Both give the same
       * numbers to the bit; @p one_by_one evaluates every face on its own
       * (for tests).
       */
      template <bool with_energy, bool one_by_one = false>
      StepEnergies
      add_forces(const Mesh::FlatMesh &mesh,
                 const CohesiveLaws   &laws,
                 const double         *u,
                 double               *f);

      /**
       * Report the faces whose pairs may have separated by more than
       * @p separation (m) in new_damaged(), once each, from the next
       * add_forces() on: lambda_max max(Delta_nc, Delta_tc) > separation for
       * one of the pairs (that is at least the largest |Delta| the pair has
       * reached, less its compression under K0). Contact holds their nodes
       * across vertices before they fail (doc/contact.md, "Overlaps made
       * before failure"). Call after initialize(); a checkpoint keeps what
       * is watched.
       */
      void
      watch_damage(const Mesh::FlatMesh &mesh,
                   const CohesiveLaws   &laws,
                   const double          separation);

      /** The faces that watch_damage() found in the last add_forces(), in
       * the order of the faces. */
      const std::vector<unsigned int> &
      new_damaged() const
      {
        return damaged;
      }

      /**
       * Failed pairs keep the compression branch T_n = K0 min(Delta_n, 0)
       * until release_pair() (the class documentation): the normal response
       * of a closed crack when contact is on. Call before the first
       * add_forces().
       */
      void
      hold_failed_pairs()
      {
        hold_failed = true;
      }

      /**
       * Contact released failed pair @p pair of face @p k to node-to-segment
       * contact, for good: from the next add_forces() on it carries nothing,
       * and that evaluation books the compression energy it held
       * (StepEnergies::released, release_energy()).
       */
      void
      release_pair(const unsigned int k, const unsigned int pair)
      {
        unsigned char &r = released[2 * k + pair];
        if (r == held)
          r = releasing;
      }

      /** The stiffest face moment of the last add_forces(): the face and
       * the ratio of its moment's stiffness to the penalty's, about
       * |T| / (K0 |tau|) (1 + |Delta| / |tau|) ({invalid_face, 0} if no
       * face is shorter than half its length). The moment of a face grows as
       * 1/|tau| (FaceFrame): where the cells on the two sides have turned
       * against each other until |tau| is small against the separations, it
       * is stiffer than the penalty K0 w of the stable-step estimate, and
       * the step can blow up (summary.txt: largest_face_moment_ratio;
       * doc/stability.md). */
      std::pair<unsigned int, double>
      stiffest_moment() const
      {
        return stiffest;
      }

      static constexpr unsigned int invalid_face = ~0u;

      /** (face, pair) of the pairs that failed in the last call of
       * initialize() or add_forces(), in the order they failed. */
      const std::vector<std::pair<unsigned int, unsigned int>> &
      new_failures() const
      {
        return failures;
      }

      /** lambda_max of the two node pairs of every face. */
      const std::vector<double> &
      states() const
      {
        return lambda_max;
      }

      /** Whether face @p k has failed: both its pairs, or the face as a
       * whole when its sides turned over. */
      bool
      face_failed(const unsigned int k) const
      {
        return turned_over[k] || (BilinearLaw::failed(lambda_max[2 * k]) &&
                                  BilinearLaw::failed(lambda_max[2 * k + 1]));
      }

      /** Damage of face @p k, the larger of its two pairs' (0 to 1). */
      double
      damage(const Mesh::FlatMesh &mesh,
             const CohesiveLaws   &laws,
             const unsigned int    k) const
      {
        if (turned_over[k])
          return 1.;
        const BilinearLaw &law = laws.law(mesh.face_type[k]);
        return std::max(law.damage(lambda_max[2 * k]),
                        law.damage(lambda_max[2 * k + 1]));
      }

      /** Fracture energy dissipated by this process's faces so far, per
       * interface type (J/m), the faces failed at t = 0 included. */
      std::array<double, n_interface_types>
      fracture_energy(const Mesh::FlatMesh &mesh,
                      const CohesiveLaws   &laws) const;

      /** Failed faces of this process per interface type. */
      std::array<unsigned int, n_interface_types>
      count_failed(const Mesh::FlatMesh &mesh) const;

      /** Faces of this process that failed as a whole when their sides
       * turned over. */
      unsigned int
      count_turned_over() const;

      /** Write the state that the steps change (checkpoints). */
      void
      save(Checkpoint::Writer &writer) const;

      /** Read it back into a CohesiveForces set up for the same scene. */
      void
      load(Checkpoint::Reader &reader);

    private:
      std::vector<double> lambda_max;
      /** Delta_n of the two pairs of every face at the last evaluation
       * (m). */
      std::vector<double> previous_dn;
      /** Normal traction applied at the last evaluation in excess of the
       * law's, by a damaged pair that had just opened (Pa); 0 otherwise. */
      std::vector<double> excess_traction;
      /** 1 for the faces that failed as a whole when their sides turned
       * over (their pairs keep the lambda_max they had). */
      std::vector<unsigned char>                         turned_over;
      std::vector<std::pair<unsigned int, unsigned int>> failures;
      std::pair<unsigned int, double> stiffest = {invalid_face, 0.};

      /** The faces watch_damage() has not reported yet, in order, and the
       * lambda_max beyond which it reports them, per interface type. */
      std::vector<unsigned int>             watched;
      std::array<double, n_interface_types> watch_lambda{};
      std::vector<unsigned int>             damaged;

      /** Move the watched faces past their watch_lambda to damaged. */
      void
      find_damaged(const Mesh::FlatMesh &mesh);

      /** Failed pairs in compression carry K0 (hold_failed_pairs()). */
      bool hold_failed = false;
      /** States of released: a failed pair still carrying compression, one
       * released whose energy is still to be booked, one done with. */
      static constexpr unsigned char held = 0, releasing = 1, let_go = 2;
      /** Per pair: held, releasing or let_go (release_pair()). */
      std::vector<unsigned char> released;

      /**
       * What a held failed pair takes with it when its force is dropped at
       * the evaluation at @p dn after one at @p dn_old (m), with weight
       * @p w (m): its compression energy at dn_old less the trapezoidal work
       * of its force over the step, K0 w min(dn_old, 0) dn / 2 (J/m), so
       * that the ledger closes (the same as the crossing of Delta_n = 0,
       * doc/theory.md).
       */
      static double
      release_energy(const BilinearLaw &law,
                     const double       w,
                     const double       dn_old,
                     const double       dn)
      {
        return 0.5 * w * law.compression_stiffness() * std::min(dn_old, 0.) *
               dn;
      }

      /** Whether pair @p j carries the compression branch of a failed pair
       * (failed, held by hold_failed_pairs() and not let go). */
      bool
      carries_compression(const std::size_t j) const
      {
        return hold_failed && released[j] != let_go;
      }

      /** Fail face @p k, whose sides turned over, as a whole: the pairs
       * still holding advance their state at @p u one last time and hand
       * the energy they hold to @p e (released), and go to new_failures();
       * failed pairs held in compression let go, with their energy. A face
       * whose pairs had both failed is not counted as turned over.
       */
      void
      turn_over(const unsigned int  k,
                const FaceFrame    &frame,
                const BilinearLaw  &law,
                const double        w,
                const double       *u,
                const unsigned int *d,
                StepEnergies       &e);
    };
  } // namespace Cohesive
} // namespace pbx

#endif
