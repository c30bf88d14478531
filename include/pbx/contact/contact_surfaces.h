#ifndef pbx_contact_contact_surfaces_h
#define pbx_contact_contact_surfaces_h

#include <pbx/contact/friction_law.h>
#include <pbx/contact/heat_partition.h>

#include <array>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

namespace pbx
{
  namespace Contact
  {
    /**
     * The arrays of Solver::FlatMesh the contact module reads, as plain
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
     * Contact and friction on failed cohesive faces and free surfaces
     * (DESIGN.md section 5).
     *
     * <h3>Node pairs of failed faces</h3>
     * A node pair whose cohesive state has failed (lambda_max >= 1) is
     * handed over by register_failed_pair(). It then interacts through
     * FrictionLaw with the separation of the cohesive loop: the tangent t
     * of the current mid-surface of the face, n = (-t_y, t_x),
     * Delta_n = [u].n, Delta_t = [u].t and the Lobatto weight w = |face|/2:
     * @f[ f^- = w\,(T_n n + T_t t), \qquad f^+ = -f^-. @f]
     *
     * <h3>Node-to-segment contact</h3>
     * Every side of a registered face and every traction-free side of a
     * cell (unconfined scenes) is a segment, oriented so that its outward
     * normal is the right normal of x_2 - x_1; each of its two DG nodes is a
     * slave node of weight w = |segment|/2. A slave node is active when it
     * is on a free side, or when its node pair has slid by more than
     * ContactLaws::release_slip times the face length. An active slave s
     * finds the closest segment m (both sides searched, so each pass uses
     * half the weight) with
     * @f[ \xi = \frac{(x_s - x_1)\cdot e}{|e|^2}\in[0,1],\quad
     *     g = (x_s - x_1)\cdot n_m^{out} < 0,\quad
     *     n_s^{out}\cdot n_m^{out} < 0, @f]
     * e = x_2 - x_1, and not sharing a DG node with s; it receives
     * @f[ f_s = \tfrac12 w\,(T_n n + T_t t),\quad n = -n_m^{out},\quad
     *     t = e/|e|, @f]
     * and the segment's nodes -(1 - xi) f_s and -xi f_s. The segment m is
     * the closest facing one (distance to its closest point), so that a
     * node near a corner or junction of the master surface is not judged
     * against a segment whose line it has crossed far from the material.
     * T_n acts on g - g_0: the penetration g_0 a slave is found with on
     * first contact (after a node pair's hand-over: the pair's own
     * penetration), or the jump of g when it passes a kink onto the next
     * segment, is not resisted, since pushing it out would release penalty
     * energy made from nothing; g_0 relaxes towards 0 as the slave comes
     * out (g_0 = min(0, max(g_0, g))). Without this a 500 m/s impact with
     * mu = 0 gained 9-12 % of the external work. The tangential
     * increment is the slip of s relative to the material point it touched
     * in the last step (evaluated on that segment in the current
     * configuration), so contact carries over from one segment to the next.
     *
     * <h3>Search</h3>
     * Candidate segments of every slave come from a Boost.Geometry rtree of
     * segment boxes inflated by the margin m = search_margin h (periodic
     * images at x +- L included). A new face adds its segments and slaves to
     * the trees incrementally; the whole search is rebuilt when a node of a
     * contact surface has moved by m/2 since its last entry.
     *
     * <h3>Cost</h3>
     * Nothing is allocated until the first pair fails; then the free sides
     * are added. Each call costs O(registered faces + slaves x candidates);
     * the mesh size does not enter.
     *
     * <h3>Energy and heat</h3>
     * The frictional work of each call (J/m) is booked by interface type
     * (from the phases of the two sides) and split between the two sides by
     * eq. 17 (HeatPartition); the side's share goes to its node(s).
     */
    class ContactSurfaces
    {
    public:
      static constexpr unsigned int invalid =
        std::numeric_limits<unsigned int>::max();

      ContactSurfaces(const ContactLaws   &laws,
                      const MeshView      &mesh,
                      const HeatPartition &heat_partition = HeatPartition());

      ~ContactSurfaces();

      /**
       * Hand node pair @p pair (0: a, 1: b) of face @p face over to contact
       * (call when its lambda_max reaches 1). Cheap: the face is set up at
       * the next add_forces().
       */
      void
      register_failed_pair(const unsigned int face, const unsigned int pair)
      {
        pending.push_back(2 * face + pair);
      }

      /** Whether any face has been handed over. */
      bool
      active() const
      {
        return !pending.empty() || !face_index.empty();
      }

      /**
       * Add the contact forces at displacement @p u (local vector indices)
       * to @p f, update the friction states and book the frictional work.
       * Call once per step, after the cohesive loop and before the ghost
       * exchange of the forces. With @p with_energy the stored contact
       * energy is evaluated too.
       */
      void
      add_forces(const double *u, double *f, const bool with_energy);

      /** Frictional work of the last add_forces() by type (J/m). */
      const FrictionLedger &
      step_friction() const
      {
        return friction;
      }

      /**
       * Largest penetration of the last add_forces() (m), as
       * Statistics::max_penetration, without the cost of statistics().
       */
      double
      last_max_penetration() const
      {
        return max_penetration;
      }

      /** Recoverable contact energy at the last add_forces(true) (J/m). */
      double
      stored_energy() const
      {
        return stored;
      }

      /** Collect heat per node in add_forces() (off by default). */
      void
      collect_heat(const bool on)
      {
        heat_wanted = on;
      }

      /** Frictional heat per node of the last add_forces() (J/m). */
      const std::vector<NodeHeat> &
      heat() const
      {
        return node_heat;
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
        /**
         * Largest penetration of the last call (m): -Delta_n of the closed
         * node pairs, the geometric gap of the closed slave nodes (the part
         * not resisted included).
         */
        double max_penetration = 0;
      };

      Statistics
      statistics() const;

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

      /** Friction state of node pair @p pair of a registered @p face. */
      const FrictionState &
      pair_state(const unsigned int face, const unsigned int pair) const;

      /** Whether node pair @p pair of @p face is released to node-to-segment
       * contact. */
      bool
      pair_released(const unsigned int face, const unsigned int pair) const;

    private:
      struct Segment
      {
        std::array<unsigned int, 4> dofs; //!< (ux, uy) of node 1, node 2
        std::array<double, 4>       X;    //!< reference coordinates (m)
        unsigned char               phase;
      };

      struct Candidate
      {
        unsigned int segment;
        double       shift; //!< added to the segment's x (m)
      };

      struct Slave
      {
        std::array<unsigned int, 2> dofs;
        std::array<double, 2>       X;
        double                      weight;
        unsigned int                segment; //!< its own segment
        unsigned int                pair;    //!< 2 r + pair, or invalid
        unsigned char               phase;
        // contact state
        unsigned int master = invalid;
        double       xi     = 0;
        double       shift  = 0;
        double       tau    = 0;
        /** Penetration not resisted (m, <= 0): see slave_forces(). */
        double offset = 0;
        /** Resisted penetration g - offset of the last call (m). */
        double penetration = 0;
      };

      struct SearchTrees;

      void
      register_pending(const double *u);

      void
      register_face(const unsigned int face);

      void
      add_free_sides();

      unsigned int
      add_segment(const std::array<unsigned int, 4> &dofs,
                  const std::array<double, 4>       &X,
                  const unsigned char                phase);

      void
      add_slave(const unsigned int segment,
                const unsigned int node,
                const unsigned int pair,
                const double       weight);

      void
      track(const unsigned int dof, const double *u);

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

      void
      pair_forces(const double *u, double *f, const bool with_energy);

      void
      slave_forces(const double *u, double *f, const bool with_energy);

      void
      book(const unsigned int type, const double work);

      void
      add_heat(const unsigned int dof, const double heat)
      {
        if (heat_wanted && heat != 0.)
          node_heat.push_back({dof, heat});
      }

      const ContactLaws  &laws;
      const MeshView      mesh;
      const HeatPartition partition;
      const double        margin;

      std::vector<unsigned int> pending;

      // Registered faces (node pairs), 2 entries per face where noted.
      std::unordered_map<unsigned int, unsigned int> face_index;
      std::vector<unsigned int>                      pair_dofs;    // 8
      std::vector<double>                            pair_tangent; // 2
      std::vector<double>                            pair_weight;
      std::vector<unsigned char>                     pair_type;
      std::vector<unsigned char>                     pair_phase;  // 2
      std::vector<unsigned char>                     pair_flags;  // 2
      std::vector<FrictionState>                     pair_states; // 2
      std::vector<unsigned int>                      pair_slave_base;
      std::vector<unsigned int>                      pair_segment_base;

      // Node-to-segment contact
      std::vector<Segment>                segments;
      std::vector<Slave>                  slaves;
      std::vector<std::vector<Candidate>> candidates; // per slave
      bool                                free_sides_added = false;

      // Search
      std::unique_ptr<SearchTrees> trees;
      std::vector<unsigned int>    tracked_dofs;      // x dof of each node
      std::vector<double>          tracked_reference; // 2 per node
      std::unordered_map<unsigned int, unsigned int> tracked_index;
      unsigned int                                   n_rebuilds = 0;

      // Results of the last call
      FrictionLedger        friction;
      double                stored      = 0;
      bool                  heat_wanted = false;
      std::vector<NodeHeat> node_heat;
      unsigned int n_closed_pairs = 0, n_active_slaves = 0, n_closed_slaves = 0;
      double       max_penetration = 0;
    };
  } // namespace Contact
} // namespace pbx

#endif
