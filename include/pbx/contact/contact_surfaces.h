#ifndef pbx_contact_contact_surfaces_h
#define pbx_contact_contact_surfaces_h

#include <pbx/base/checkpoint.h>
#include <pbx/contact/contact_laws.h>
#include <pbx/contact/heat_partition.h>

#include <deal.II/base/array_view.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pbx
{
  namespace Contact
  {
    /**
     * The arrays of Mesh::FlatMesh the contact module reads, as plain
     * pointers (see flat_mesh_view.h for the adapter). Positions are
     * reference coordinates plus the displacement; both sides of a periodic
     * face use the reference coordinates of its minus side.
     */
    struct MeshView
    {
      unsigned int         n_faces       = 0;
      const unsigned int  *face_dofs     = nullptr; //!< 8 per face
      const double        *face_tangent  = nullptr; //!< 2 per face (m)
      const double        *face_weight   = nullptr; //!< 1 per face (m)
      const unsigned char *face_type     = nullptr; //!< InterfaceType
      const double        *face_vertices = nullptr; //!< 4 per face (m)
      const int           *face_cells    = nullptr; //!< 2 per face

      unsigned int        n_cells       = 0;
      const unsigned int *cell_dofs     = nullptr; //!< 6 per cell
      const double       *cell_vertices = nullptr; //!< 6 per cell (m)
      /** Flat cells [0, first_grain_cell) are binder, the rest grain. */
      unsigned int first_grain_cell = 0;

      /** Key of each face, the same on every process (FlatMesh::face_key);
       * may be null on one process. */
      const std::uint64_t *face_key = nullptr;

      /**
       * Faces of the ghost layer computed by other processes, in the layout
       * above, with the phases of their two sides (0 binder, 1 grain) and
       * their keys; and the ghost cells (for their free sides).
       */
      unsigned int         n_ghost_faces       = 0;
      const unsigned int  *ghost_face_dofs     = nullptr;
      const double        *ghost_face_tangent  = nullptr;
      const double        *ghost_face_weight   = nullptr;
      const unsigned char *ghost_face_type     = nullptr;
      const double        *ghost_face_vertices = nullptr;
      const unsigned char *ghost_face_phases   = nullptr;
      const std::uint64_t *ghost_face_key      = nullptr;
      unsigned int         n_ghost_cells       = 0;
      const unsigned int  *ghost_cell_dofs     = nullptr;
      const double        *ghost_cell_vertices = nullptr;
      const unsigned char *ghost_cell_phase    = nullptr;

      double side_length  = 0; //!< L (m)
      double element_size = 0; //!< h (m): side of the crossed squares
      /** Left and right sides periodic (confined); else traction-free. */
      bool periodic = true;
    };

    /** Heat released at a DG node, keyed by the local index of its x dof. */
    struct NodeHeat
    {
      unsigned int dof;
      double       heat; //!< J/m
    };

    /**
     * What the corrector reads and corrects in one step of the central
     * difference scheme: vectors with the layout of the displacement, read
     * and written through local indices (owned, then ghost entries).
     */
    struct StepState
    {
      using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

      double time_step = 0; //!< dt (s)
      /** Predicted displacement u* = u^n + dt v^{n+1/2} (m); corrected. */
      Vector *displacement = nullptr;
      /** Half-step velocity v^{n+1/2} (m/s); corrected. */
      Vector *velocity = nullptr;
      /** Forces f^n of the first half kick (N/m), owned entries. */
      const Vector *force = nullptr;
      /** Inverse lumped mass (1/(kg/m)), 0 on prescribed components, with
       * ghost values. */
      const Vector *inverse_mass = nullptr;
    };

    /** Energy taken out of the mechanics by the corrections of a step. */
    struct StepLedger
    {
      /** Frictional heat by interface type (J/m). */
      FrictionLedger friction;
      /** Loss of the normal (inelastic) corrections (J/m). */
      double normal_loss = 0;
      /**
       * What the impulses did to the kinetic energy of the velocities they
       * corrected, |v^{n+1/2,+}|^2_M / 2 - |v^{n+1/2,-}|^2_M / 2 = sum_c
       * J_c.B_c (v^{n+1/2,+} + v^{n+1/2,-}) / 2 over this process's
       * constraints (J/m). On one process never above its round-off: the
       * sweeps start from zero and do not overshoot, and no constraint asks
       * for more than to stop the approach (doc/contact.md, Energy). Not a
       * column of the ledger: normal_loss and the friction book the
       * impulses' work on the velocities of the scheme, which differ by the
       * half kick of the forces.
       */
      double kinetic_change = 0;
      /** The sum of the magnitudes of the terms of kinetic_change (J/m), the
       * scale of its round-off. */
      double kinetic_change_scale = 0;
      /**
       * Impulses on prescribed components (owned local index, N s/m), as
       * many entries per index as sweeps reached it: the support (the
       * impactor or the fixed bottom) takes them, so they belong to its
       * reaction and to the external work.
       */
      std::vector<std::pair<unsigned int, double>> boundary_impulses;
    };

    namespace internal
    {
      /** Weights w_i of the gap gradient B_i = w_i n of a node-to-segment
       * contact: 1 at the slave, -(1 - xi) and -xi at the segment's ends. */
      template <unsigned int N>
      struct ContactWeights
      {
        double w[N];
        double
        weight(const unsigned int i) const
        {
          return w[i];
        }
      };

      /** A node pair: -1 at the minus node, +1 at the plus node; nothing to
       * store. */
      template <>
      struct ContactWeights<2>
      {
        static constexpr double
        weight(const unsigned int i)
        {
          return i == 0 ? -1. : 1.;
        }
      };
    } // namespace internal

    /**
     * Contact and Coulomb friction on failed cohesive faces and free
     * surfaces, enforced kinematically by impulses between the position
     * predictor and the force evaluation (doc/contact.md).
     *
     * <h3>Constraints</h3>
     * - A node pair of a failed face (handed over by
     *   register_failed_pair()): the gap is its normal separation
     *   g = Delta_n in the rotating frame of Cohesive::FaceFrame, with the
     *   gradient -n on the minus node and +n on the plus node (n held fixed
     *   within the step), so the corrections conserve linear momentum.
     * - A slave node against a segment (node-to-segment): both sides of a
     *   failed face are segments, oriented so that the right normal n of
     *   x_2 - x_1 points out of their cell, and so are the traction-free
     *   sides of unconfined scenes. Slaves are the nodes of free sides and
     *   the two nodes of a node pair whose separation has passed
     *   ContactLaws::release_slip times the face length, whose face's
     *   mid-surface has shrunk to half its length, or whose face's two
     *   sides have turned by more than a right angle against each other
     *   (Cohesive::FaceFrame::sides_turned_over(): the frame gives no
     *   normal to hold the pair along); all for good. A slave s inside
     *   the cell of a segment facing its own side (the triangle of the
     *   segment and the cell's third node) is judged against that segment
     *   (the least deep of several, and against each of the others too:
     *   where cracks meet a node can enter two cells at once); otherwise
     *   against the closest segment facing its own side (not containing
     *   s), with xi = (x_s - x_1).e/|e|^2 in [0, 1] and g = (x_s - x_1).n,
     *   and at most search_margin h behind it; the gap gradient is
     *   (n, -(1-xi) n, -xi n) on (s, 1, 2).
     * - A node of a held pair at a vertex where failed faces meet, against
     *   the failed sides ending at that vertex of the cells that meet its
     *   own cell there only (no node pair holds those: around the vertex
     *   each cell is held against its edge neighbours), once it is inside
     *   one of those cells deeper than ContactLaws::vertex_depth: the same
     *   node-to-segment constraint. Its candidates come from the reference
     *   positions of the registered segments and slaves (not from the
     *   search); a node within vertex_depth of the other cell's node at
     *   the vertex cannot be that deep, which skips nearly all of them at
     *   the cost of two loads.
     *
     * <h3>Corrector</h3>
     * With the gap g* at the predicted positions and g^n at the start of
     * the step (for a node pair along this step's normal, g^n = g* - dt
     * B.v, so that the turn of its face within the step is no push-out),
     * a constraint requires g^{n+1} >= g_req = min(0, g^n): the
     * approach of this step is stopped, and a penetration the step starts
     * with (a face that failed in compression, a change of segment) is
     * held, not pushed out, so that a correction never releases energy it
     * did not take. (With set_pair_penalty() a failed pair's penetration
     * is pushed back by its conservative compression penalty in the face
     * loop, not by the corrector.) With B the gap gradient and
     * M the lumped mass, the impulse J >= 0 along B, with Coulomb friction
     * |J_t| <= mu J_n along the tangent, changes the velocity by
     * M^-1 B^T J and the position by dt times that. Constraints that share
     * nodes are solved together by a few projected Jacobi sweeps in which
     * each constraint uses the diagonal D = sum_i w_i^2 k_i / m_i, with
     * w_i its weight at node i, k_i the number of constraints at node i
     * and 1/m_i the larger inverse mass of the node's components (mass
     * splitting; D bounds B M^-1 B^T from above, doc/contact.md), so a
     * sweep never overshoots; each sweep is one exchange of ghost
     * contributions, and the result does not depend on the partition. The
     * sweeps start from zero impulses, so that they approach the solution
     * from below and never push a contact apart; they stop when no
     * velocity changed by more than ContactLaws::tolerance times the
     * largest approach velocity of the step, or after ContactLaws::sweeps.
     * The
     * constraints and the sweeps work on compact copies (slots) of u and v
     * of the dofs of the contact surfaces, gathered at the start and
     * written back at the end of each correction.
     *
     * <h3>Energy</h3>
     * An impulse J at the half step of velocity Verlet does the work
     * J.(v^{n+1/2,+} + v^{n-1/2,+})/2, i.e. J.(u^{n+1} - u^{n-1})/(2 dt),
     * where v^{n-1/2,+} = v^{n+1/2,-} - dt M^-1 f^n; with this the
     * ledger closes to round-off. Its tangential part is the frictional
     * heat (by interface type, split between the sides by eq. 17), its
     * normal part the loss of the inelastic normal correction
     * (StepLedger::normal_loss).
     *
     * <h3>Search</h3>
     * Candidate segments of every slave come from a Boost.Geometry rtree of
     * segment boxes inflated by the margin m = search_margin h (periodic
     * images at x +- L included). A new face adds its segments and slaves to
     * the trees incrementally; the whole search is rebuilt when a node of a
     * contact surface has moved by m/2 since its last entry.
     *
     * <h3>Parallel</h3>
     * A node pair is computed by the process that computes its face. A
     * slave node is computed by the process that owns it, against the
     * segments of its own faces and of the failed faces of the ghost layer
     * (MeshView::ghost_face_dofs): the keys of newly failed faces are
     * exchanged at the start of correct(), so every process registers a
     * failure in the same step. Each sweep sums the impulses of all
     * processes on a node before it is corrected, so 1 and N processes
     * solve the same constraints.
     *
     * <h3>Cost</h3>
     * Nothing is allocated until the first pair fails; then the free sides
     * are added. Each call costs O(registered faces + slaves x candidates)
     * for the detection and O(sweeps x active constraints) for the
     * correction; the mesh size does not enter.
     */
    class ContactSurfaces
    {
    public:
      using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

      static constexpr unsigned int invalid =
        std::numeric_limits<unsigned int>::max();

      ContactSurfaces(const ContactLaws   &laws,
                      const MeshView      &mesh,
                      const HeatPartition &heat_partition = HeatPartition());

      ~ContactSurfaces();

      /**
       * Hand node pair @p pair (0: a, 1: b) of face @p face over to contact
       * (call when its lambda_max reaches 1). Cheap: the face is set up at
       * the next correct().
       */
      void
      register_failed_pair(const unsigned int face, const unsigned int pair)
      {
        pending.push_back(2 * face + pair);
      }

      /**
       * Set face @p face up as register_failed_pair() does, with its pairs
       * still intact (call when Cohesive::CohesiveForces::watch_damage()
       * reports it): its sides are segments and, with
       * ContactLaws::damaged_separation finite, its nodes are held across
       * vertices (doc/contact.md, "Overlaps made before failure"). A face
       * already set up is left as it is.
       */
      void
      register_damaged_face(const unsigned int face)
      {
        pending_damaged.push_back(face);
      }

      /**
       * Failed pairs carry compression as a penalty K0 min(Delta_n, 0) of
       * their interface type (@p stiffness, Pa/m) in the face loop
       * (Cohesive::CohesiveForces::hold_failed_pairs()) until they are
       * released: their Coulomb bound then includes the impulse of that
       * force over the step, |J_t| <= mu (J_n + dt w K0 max(0, -g^n)), and
       * a pair that starts the step penetrated is a constraint even when it
       * does not approach. Zero (the default): no penalty.
       */
      void
      set_pair_penalty(const std::array<double, 3> &stiffness)
      {
        pair_penalty = stiffness;
      }

      /** (face, pair) of this process's faces whose failed pairs the last
       * correct() released to node-to-segment contact. */
      const std::vector<std::pair<unsigned int, unsigned int>> &
      new_releases() const
      {
        return releases;
      }

      /** Whether any face has been handed over on this process (its own
       * or, in parallel, one of the ghost layer). */
      bool
      active() const
      {
        return !pending.empty() || !pending_damaged.empty() ||
               !face_index.empty();
      }

      /**
       * Detect the contacts at the predicted state and correct it. @p scratch
       * is a vector with the layout of the displacement; its values are
       * overwritten. Collective: every process calls it once per step as soon
       * as any process has contact.
       */
      void
      correct(const StepState &state, Vector &scratch);

      /** An upper bound of how far the last correct() moved a node of this
       * process in x or y (m). */
      double
      largest_correction() const
      {
        return largest_motion;
      }

      /** What the last correct() took out of the mechanics. */
      const StepLedger &
      step_ledger() const
      {
        return ledger;
      }

      /** Collect heat per node in correct() (off by default). */
      void
      collect_heat(const bool on)
      {
        heat_wanted = on;
      }

      /** Frictional heat per node of the last correct() (J/m), one entry
       * per heated node, in the order of the slots. */
      dealii::ArrayView<const NodeHeat>
      heat() const
      {
        return {node_heat.data(), n_heated};
      }

      /** Rebuild the search from scratch at displacement @p u. */
      void
      rebuild_search(const double *u);

      /** Statistics. */
      struct Statistics
      {
        unsigned int faces = 0, segments = 0, slaves = 0, candidates = 0,
                     closed_pairs = 0, active_slaves = 0, closed_slaves = 0,
                     rebuilds = 0;
        /** Largest penetration left after the last correction (m). */
        double max_penetration = 0;
      };

      Statistics
      statistics() const;

      /**
       * Largest penetration left after the last correct() (m), as
       * Statistics::max_penetration, without the cost of statistics().
       */
      double
      last_max_penetration() const
      {
        return max_penetration;
      }

      /** Jacobi sweeps of the last correct(). */
      unsigned int
      last_sweeps() const
      {
        return n_sweeps;
      }

      /** Master segment of slave @p s in the last call, or invalid. */
      unsigned int
      master_of(const unsigned int s) const
      {
        return slaves[s].master;
      }

      /** Slave index of node @p node (0 a-, 1 b-, 2 a+, 3 b+) of @p face. */
      unsigned int
      slave_of_face_node(const unsigned int face,
                         const unsigned int node) const;

      /** Registered segment index of side @p side (0 minus, 1 plus) of
       * @p face, or invalid. */
      unsigned int
      segment_of_face(const unsigned int face, const unsigned int side) const;

      /** Whether node pair @p pair of @p face is released to node-to-segment
       * contact. */
      bool
      pair_released(const unsigned int face, const unsigned int pair) const;

      /** Write the state that the steps change (checkpoints). */
      void
      save(Checkpoint::Writer &writer) const;

      /** Read it back into a ContactSurfaces set up for the same scene. */
      void
      load(Checkpoint::Reader &reader);

    private:
      struct Segment
      {
        std::array<unsigned int, 4> dofs; //!< (ux, uy) of node 1, node 2
        std::array<double, 4>       X;    //!< reference coordinates (m)
        unsigned char               phase;
        /** (ux, uy) and reference coordinates (m) of the third node of the
         * segment's cell: a slave inside that triangle is in it. */
        std::array<unsigned int, 2> apex_dofs;
        std::array<double, 2>       apex_X;
      };

      /** Candidate segments of one slave, as two arrays so that the
       * distances to all of them are computed in SIMD lanes. */
      struct Candidates
      {
        std::vector<unsigned int> segment;
        std::vector<double>       shift; //!< added to the segment's x (m)

        void
        push_back(const unsigned int k, const double dx)
        {
          segment.push_back(k);
          shift.push_back(dx);
        }

        void
        clear()
        {
          segment.clear();
          shift.clear();
        }

        std::size_t
        size() const
        {
          return segment.size();
        }
      };

      struct Slave
      {
        std::array<unsigned int, 2> dofs;
        std::array<double, 2>       X;
        unsigned int                segment; //!< its own segment
        unsigned int                pair;    //!< 2 r + pair, or invalid
        unsigned char               phase;
        /** Segment it was in contact with in the last call, or invalid. */
        unsigned int master = invalid;
        /** The other slave entry of the same node, or invalid. */
        unsigned int twin = invalid;
      };

      /**
       * What the sweeps read and write of one contact of the step: N nodes
       * (2 for a node pair, 3 for node-to-segment) with gap gradient
       * B_i = w_i n and tangent direction w_i t. Only what the sweeps use,
       * so that a network of closed cracks streams as few bytes as possible
       * through them (88 bytes a node pair); the rest is in Record. t is n
       * turned by a right angle, clockwise for a node pair (n = (-t_y, t_x)
       * of Cohesive::FaceFrame) and counterclockwise for node-to-segment
       * (the segment's outward normal n = (t_y, -t_x)).
       */
      template <unsigned int N>
      struct Row : internal::ContactWeights<N>
      {
        /** User-provided, so that emplace_back() zeroes nothing: every
         * member is set by collect_*_constraints() and finish_constraint(),
         * the diagonals by the first sweep (sweep_rows()). */
        Row()
        {}

        static constexpr double turn = N == 2 ? 1. : -1.;

        double
        tx() const
        {
          return turn * ny;
        }

        double
        ty() const
        {
          return -turn * nx;
        }

        /** Slots of (x, y) of each node. */
        unsigned int node[N][2];
        double       nx, ny;
        double       required; //!< smallest B.v allowed (m/s)
        double       diagonal; //!< D of the sweeps, normal and tangential
        double       inverse_diagonal; //!< 1/D, 0 without mass
        double       mu;               //!< Coulomb coefficient
        double       jn, jt;           //!< accumulated impulses (N s/m)
        /** mu times the normal impulse of the pair's compression penalty
         * over the step (N s/m): |J_t| <= mu J_n + this (set_pair_penalty();
         * 0 for node-to-segment). */
        double friction_floor;
      };

      /** What is read of a contact only before and after the sweeps. */
      struct Record
      {
        Record()
        {}

        double gap;       //!< g* (m)
        double wn_before; //!< B.v^{n+1/2,-}
        double wt_before; //!< the same along t
        double wn_old;    //!< B.v^{n-1/2,+}
        double wt_old;    //!< the same along t: sum_i w_i t.v_i^{n-1/2,+}

        unsigned char type;
        /** Phases of side 0 and side 1; node i is on side i > 0 and takes
         * |w_i| of that side's heat. */
        unsigned char phase[2];
      };

      struct SearchTrees;

      /** Call @p archive on every member the steps change (save(), load()).
       */
      template <typename Archive, typename Surfaces>
      static void
      serialize_members(const Archive &archive, Surfaces &surfaces);

      void
      register_pending(const double *u);

      void
      register_face(const unsigned int face);

      void
      add_free_sides();

      /** Fill cell_of_dof from the mesh view. */
      void
      find_cells_of_dofs();

      unsigned int
      add_segment(const std::array<unsigned int, 4> &dofs,
                  const std::array<double, 4>       &X,
                  const unsigned char                phase);

      void
      add_slave(const unsigned int segment,
                const unsigned int node,
                const unsigned int pair);

      void
      track(const unsigned int dof_x,
            const unsigned int dof_y,
            const double      *u);

      double
      max_motion(const double *u) const;

      void
      find_candidates_of_slave(const unsigned int s,
                               const double      *u,
                               const double       inflate);

      void
      find_slaves_of_segment(const unsigned int m,
                             const double      *u,
                             const double       inflate);

      /** Constraints of the failed node pairs; releases pairs. */
      void
      collect_pair_constraints(const StepState &state);

      /** Whether @p slave can be in contact as a slave: it has no node
       * pair, or its pair has been released (for good). */
      bool
      live(const Slave &slave) const;

      /** Whether the node pair of @p slave has failed and is held as a
       * pair (not released). */
      bool
      held(const Slave &slave) const;

      /** Constraints of the active slave nodes. */
      void
      collect_slave_constraints(const StepState &state);

      /**
       * Constraints of the nodes of held pairs at a vertex where failed
       * faces meet: such a node against the failed sides, ending at its
       * vertex, of the cells that meet its own cell at that vertex only,
       * once it is inside one of those cells deeper than
       * ContactLaws::vertex_depth (doc/contact.md, "Held pairs at
       * vertices"). Its edge neighbours are held by the node pairs.
       */
      void
      collect_vertex_constraints(const StepState &state);

      /** The end (0 or 1) of segment @p k at the reference position of
       * slave @p s (x modulo L where the sides are periodic) if the
       * segment's cell meets the slave's cell at that vertex only; else
       * -1. */
      int
      across_vertex(const unsigned int s, const unsigned int k) const;

      /** A key of the reference position (@p x, @p y) of a vertex, the same
       * for its periodic images. */
      std::uint64_t
      vertex_key(const double x, const double y) const;

      /** Enter the segments and the owned slaves (local dof below
       * @p n_owned) with a node pair registered since the last call in
       * vertex_segments and vertex_slaves, and add the candidates across a
       * vertex they make (across_vertex()) to vertex_rows. */
      void
      update_vertex_candidates(const std::size_t n_owned);

      /** The constraint of slave @p sl at (@p xs, @p ys) against segment
       * @p k, shifted by @p shift in x, if it is in contact and approaches
       * (collect_slave_constraints()); returns whether it is. Reads
       * segment_ends. */
      bool
      hold_slave(const Slave       &sl,
                 const unsigned int k,
                 const double       shift,
                 const double       xs,
                 const double       ys,
                 const StepState   &state);

      /** Fill in the velocities and the requirement of the constraint just
       * added (its nodes given by their slots), and count it at its slots
       * for the diagonals. */
      template <unsigned int N>
      void
      finish_constraint(Row<N>          &c,
                        Record          &record,
                        const StepState &state,
                        const double     held,
                        const double     friction_floor = 0);

      /** Copy u, v and v^{n-1/2,+} of every slot from the state, 1/m of new
       * ones, and zero the counts of the constraints at the slots. */
      void
      gather_slots(const StepState &state);

      /** Sort the slots made since the last call into ghost_slots and
       * shared_slots; @p vector gives the partition. */
      void
      classify_slots(const Vector &vector);

      /** The slot of local dof @p dof, made if it has none. */
      unsigned int
      slot_of(const unsigned int dof)
      {
        unsigned int &slot = touched_slot[dof];
        if (slot == invalid)
          {
            slot = touched.size();
            touched.push_back(dof);
          }
        return slot;
      }

      /**
       * Sum the slot impulses over the processes, apply M^-1 J to the
       * velocity and dt M^-1 J to the displacement of the owned dofs, and
       * zero the impulses; refresh the ghost velocities.
       */
      void
      apply_impulses(const StepState &state, Vector &scratch);

      /** Copy the corrected owned slots into the velocity and the
       * displacement. */
      void
      write_slots(const StepState &state) const;

      /** A copy: the surfaces outlive whatever laws they were built from. */
      const ContactLaws   laws;
      const MeshView      mesh;
      const HeatPartition partition;
      const double        margin;

      std::vector<unsigned int> pending;
      /** Faces of register_damaged_face() (local numbering, the ghost
       * layer's after n_faces) not set up yet. */
      std::vector<unsigned int> pending_damaged;
      /** Ghost face of each key (faces n_faces + g in face_index). */
      std::unordered_map<std::uint64_t, unsigned int> ghost_of_key;

      /** Receive the failures (and the damaged faces of
       * register_damaged_face()) of the ghost layer's faces that the other
       * processes registered since the last call (collective). */
      void
      exchange_failures(const MPI_Comm comm);

      // Registered faces (node pairs), 2 entries per face where noted.
      std::unordered_map<unsigned int, unsigned int> face_index;
      // local dofs of each face; the constraints read pair_slots, these only
      // order the faces (pair_order)
      std::vector<unsigned int> pair_dofs;    // 8
      std::vector<double>       pair_tangent; // 2
      /** Slots of the eight dofs of each face (pair_dofs in slots). */
      std::vector<unsigned int>  pair_slots; // 8
      std::vector<double>        pair_weight;
      std::vector<unsigned char> pair_type;
      std::vector<unsigned char> pair_phase; // 2
      std::vector<unsigned char> pair_flags; // 2
      std::vector<unsigned int>  pair_slave_base;
      std::vector<unsigned int>  pair_segment_base;
      /** The faces in the order of their first dof: the order in which the
       * pair constraints are built, so that their gathers run through
       * memory rather than jump (faces register in the order they fail). */
      std::vector<unsigned int> pair_order;
      /** The face of each registered face (MeshView numbering, ghost faces
       * from n_faces on). */
      std::vector<unsigned int> pair_face;
      /** K0 of the failed pairs' compression penalty by interface type
       * (Pa/m), 0 without one (set_pair_penalty()). */
      std::array<double, 3> pair_penalty = {{0., 0., 0.}};
      /** The releases of the last correct() (new_releases()). */
      std::vector<std::pair<unsigned int, unsigned int>> releases;

      // Node-to-segment contact
      std::vector<Segment>    segments;
      std::vector<Slave>      slaves;
      std::vector<Candidates> candidates; // per slave
      /** Current (x1, y1, x2, y2) of every segment (m), the scratch of
       * collect_slave_constraints(). */
      std::vector<double> segment_ends;
      /** Current (x, y) of every segment's apex (m), the same scratch. */
      std::vector<double> segment_apex;
      /** Owned cell c, or ghost cell n_cells + g, of every dof; built with
       * the first segment, and after a load. */
      std::vector<unsigned int> cell_of_dof;
      /** Distance of each candidate of a slave, the scratch of
       * collect_slave_constraints(). */
      std::vector<double> candidate_distance;
      /** c1 of the cell test of each candidate whose cell contains the
       * slave, else 0; the same scratch. */
      std::vector<double> candidate_inside;
      /** The candidates whose cells contain the slave, the same scratch. */
      std::vector<unsigned int>                      inside_cells;
      std::unordered_map<unsigned int, unsigned int> slave_of_dof; // x dof
      /** The slaves that can be in contact (owned, without a node pair or
       * with a released one), in their order; remade when a slave is added
       * or a pair released. */
      std::vector<unsigned int> live_slaves;
      bool                      live_slaves_stale = true;
      /** A candidate segment across a vertex of an owned slave with a node
       * pair
       * (across_vertex()): the slave, the segment and its shift into the
       * slave's image, the (x, y) dofs of the slave and of the segment's
       * node at the vertex, and the difference of their reference positions
       * (0 up to round-off). */
      struct VertexCandidate
      {
        unsigned int                slave, segment;
        double                      shift;
        std::array<unsigned int, 4> dofs;
        std::array<double, 2>       offset;
      };
      /** The candidates across a vertex, by slave and segment; found from
       * the reference positions as the segments and slaves register
       * (update_vertex_candidates()), so not in a checkpoint. */
      std::vector<VertexCandidate> vertex_rows;
      /** Pairs released since vertex_rows last dropped the rows of nodes
       * done with them (collect_vertex_constraints()). */
      std::size_t vertex_releases = 0;
      /** The segments ending at, and the slaves with a node pair at, each
       * vertex (vertex_key()), and how many segments and slaves are in
       * them. */
      std::unordered_map<std::uint64_t, std::vector<unsigned int>>
                   vertex_segments, vertex_slaves;
      unsigned int n_vertex_segments = 0, n_vertex_slaves = 0;
      bool         free_sides_added = false;

      // Search
      std::unique_ptr<SearchTrees> trees;
      std::vector<unsigned int>    tracked_dofs;      // x, y of each node
      std::vector<double>          tracked_reference; // 2 per node
      std::unordered_map<unsigned int, unsigned int> tracked_index;
      unsigned int                                   n_rebuilds = 0;

      // The step's constraints: the node pairs', then the slaves', in the
      // order of the sweeps; Row and Record of the same index go together.
      std::vector<Row<2>> pair_rows;
      std::vector<Row<3>> slave_rows;
      std::vector<Record> pair_records, slave_records;
      // Every dof, owned or ghost, of a contact surface (the segments' dofs,
      // which include the slaves'), in the order the surfaces registered;
      // the constraints and the sweeps work on copies of their values in
      // this order (slots), gathered at the start of each correction and
      // written back at its end
      std::vector<unsigned int> touched;
      std::vector<unsigned int> touched_slot; // per local dof, or invalid
      /** Slots of prescribed components (1/m = 0): their impulses are the
       * supports' reactions. */
      std::vector<unsigned int> prescribed_slots;
      /** The slots of ghost dofs, and those of owned dofs that other
       * processes hold as ghosts, in slot order: the only ones the ghost
       * exchanges of the sweeps move (classify_slots()); the first
       * classified_slots of touched are classified. Derived from touched,
       * so not in a checkpoint. */
      std::vector<unsigned int> ghost_slots, shared_slots;
      unsigned int              classified_slots = 0;
      /** Per owned dof: 1 if another process holds it as a ghost. */
      std::vector<unsigned char> exported_dof;
      std::vector<double> slot_velocity, slot_position, slot_inverse_mass;
      /** Impulses of the sweep being done; zero outside the sweeps. */
      std::vector<double> slot_impulse;
      /** Constraints at each slot (the k_i of the diagonals). */
      std::vector<double> slot_count;
      /** The largest approach velocity, required - B.v^{n+1/2,-}, of the
       * step's constraints (m/s): the scale of the sweeps' tolerance. */
      double approach = 0;
      /** The largest tangential velocity of the rows with a friction floor
       * (m/s): the scale of the tolerance when nothing approaches. */
      double sliding = 0;
      /** v^{n-1/2,+} = v^{n+1/2,-} - dt M^-1 f^n of each slot. */
      std::vector<double> slot_old_velocity;
      /**
       * One projected Jacobi sweep over @p rows against the slot velocities
       * @p v, the impulse changes added to @p impulse in the order of the
       * rows; returns the largest velocity change asked for. N is the node
       * count (2 for a node pair, 3 for node-to-segment), fixed so that the
       * loops over the nodes unroll. With @p set_diagonals (the first sweep)
       * each row's diagonal is set first, from slot_count.
       */
      template <bool set_diagonals, unsigned int N>
      double
      sweep_rows(std::vector<Row<N>> &rows, const double *v, double *impulse);

      /** Scratch of sum_shared(). */
      std::vector<std::pair<unsigned int, double>> shared_totals;

      /**
       * Sum the slot values @p values over the processes that hold their
       * dofs: the owners get the totals and, with @p to_ghosts, the ghosts
       * too. A total at an owned dof this process has no slot for goes to
       * @p untouched(local index, total). Collective; nothing on one
       * process.
       */
      template <typename Untouched>
      void
      sum_shared(std::vector<double> &values,
                 Vector              &scratch,
                 const bool           to_ghosts,
                 const Untouched     &untouched);

      // Results of the last call
      StepLedger ledger;
      bool       heat_wanted = false;
      /** The first n_heated entries are the last correct()'s; the vector
       * only grows, so that nothing is zeroed every step. */
      std::vector<NodeHeat> node_heat;
      unsigned int          n_heated = 0;
      /** Heat of the step at the x slot of each node, summed before it is
       * handed out (node_heat). */
      std::vector<double> slot_heat;
      unsigned int n_closed_pairs = 0, n_active_slaves = 0, n_closed_slaves = 0;
      double       max_penetration = 0;
      unsigned int n_sweeps        = 0;
      double       largest_motion  = 0;
    };
  } // namespace Contact
} // namespace pbx

#endif
