#ifndef pbx_mesh_flat_mesh_h
#define pbx_mesh_flat_mesh_h

#include <pbx/base/lanes.h>

#include <deal.II/base/partitioner.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace pbx
{
  namespace Mesh
  {
    /**
     * The discontinuous-across-interfaces data structure of the time loop,
     * built once from deal.II's mesh and DoF numbering (doc/theory.md).
     * Every index into a displacement-like vector is a *local* index of a
     * LinearAlgebra::distributed::Vector (owned entries first, then
     * ghosts), so the loops read and write plain arrays.
     *
     * A DG node is one vertex of one triangle; its x and y degrees of
     * freedom are stored next to each other in the per-cell and per-face
     * arrays.
     */
    struct FlatMesh
    {
      /**
       * Build from a DoFHandler with FESystem(FE_SimplexDGP<2>(1), 2). With
       * @p sliding_bottom the bottom nodes are held in y only (and in x at
       * x = 0); otherwise in x and y. The top nodes are driven in y
       * (top_dofs) and, with @p stuck_top, held in x.
       */
      void
      build(const dealii::DoFHandler<2> &dof_handler,
            const double                 side_length,
            const bool                   sliding_bottom,
            const bool                   stuck_top = false);

      /** Partitioner of displacement-like vectors (owned + ghosts). */
      std::shared_ptr<const dealii::Utilities::MPI::Partitioner> partitioner;

      // ---- cells (locally owned), sorted by phase: binder first ----
      unsigned int n_cells = 0;
      /** Cells [phase_begin[p], phase_begin[p+1]) have phase p. */
      std::array<unsigned int, 3> phase_begin = {{0, 0, 0}};
      /** 6 per cell: (ux, uy) local indices of its three nodes. */
      std::vector<unsigned int> cell_dofs;
      /** Reference area (m^2). */
      std::vector<double> cell_area;
      /** Smallest altitude of the triangle (m). */
      std::vector<double> cell_altitude;
      /** 6 per cell: reference coordinates of its three nodes (m). */
      std::vector<double> cell_vertices;
      /** active_cell_index() of the deal.II cell, for cell data output. */
      std::vector<unsigned int> cell_active_index;
      /**
       * First local index of each cell's row. The six dofs of a cell are
       * consecutive entries of the vectors, x of its three nodes, then y
       * (FE_SimplexDGP numbers a cell's dofs in a row, component by
       * component): cell_dofs[6 c + 2 a + i] = cell_row[c] + 3 i + a, which
       * set_up_rows() checks. The loops over the cells read and write u and f
       * through it.
       */
      std::vector<unsigned int> cell_row;
      /**
       * The shape gradients (dN_a/dX, dN_a/dY) of the three nodes of each
       * cell (1/m), in blocks of n_lanes cells for the loops in SIMD lanes:
       * value k of cell c at 6 n_lanes (c / n_lanes) + n_lanes k + c %
       * n_lanes, so that the block of cells from c0 (a multiple of n_lanes)
       * has value k at 6 c0 + n_lanes k. The last block is filled up with its
       * last cell. set_cell_gradients() writes them, cell_gradients() reads
       * one cell's.
       */
      std::vector<double> cell_gradient_lanes;

      /** The six gradient values of cell @p c, (dN_a/dX, dN_a/dY) for a =
       * 0, 1, 2 (1/m). */
      std::array<double, 6>
      cell_gradients(const unsigned int c) const
      {
        std::array<double, 6> g;
        for (unsigned int k = 0; k < 6; ++k)
          g[k] = cell_gradient_lanes[gradient_index(c, k)];
        return g;
      }

      /** Where value @p k of cell @p c lies in cell_gradient_lanes. */
      static std::size_t
      gradient_index(const std::size_t c, const unsigned int k)
      {
        return 6 * (c / n_lanes * n_lanes) + n_lanes * k + c % n_lanes;
      }

      /** cell_gradient_lanes from @p gradients, six per cell (n_cells
       * cells) in the order of cell_gradients(). */
      void
      set_cell_gradients(const std::vector<double> &gradients);

      /**
       * cell_row from cell_dofs (called by build()). Throws if the dofs of a
       * cell, owned or ghost, are not a row.
       */
      void
      set_up_rows();

      // ---- cohesive faces computed by this process ----
      unsigned int n_faces = 0;
      /**
       * 8 per face: for node pair a then b, (ux, uy) of the minus side, then
       * (ux, uy) of the plus side.
       */
      std::vector<unsigned int> face_dofs;
      /**
       * 2 per face: X_b - X_a (m), ordered so that (-t_y, t_x) points from
       * the minus to the plus side.
       */
      std::vector<double> face_tangent;
      /** Lobatto weight of each node pair: half the reference length (m). */
      std::vector<double> face_weight;
      /** Interface type (Cohesive::InterfaceType). */
      std::vector<unsigned char> face_type;
      /** 4 per face: reference coordinates of node a and node b (m). */
      std::vector<double> face_vertices;
      /** Flat cell index of the minus and plus side, or -1 if not owned. */
      std::vector<int> face_cells;
      /** Number of faces that join the two periodic sides. */
      unsigned int n_periodic_faces = 0;
      /**
       * Key of each face, the same on every process: 3 x the global active
       * index of the minus cell + the face's number in it.
       */
      std::vector<std::uint64_t> face_key;

      // ---- what other processes compute, seen here (for contact) ----
      /**
       * Cohesive faces of the ghost layer that another process computes
       * (one side or both on a ghost cell), in the layout of the face
       * arrays above: the contact module needs their segments for the nodes
       * of this process that slide onto them (doc/contact.md, Parallel).
       */
      unsigned int               n_ghost_faces = 0;
      std::vector<unsigned int>  ghost_face_dofs;     //!< 8 per face
      std::vector<double>        ghost_face_tangent;  //!< 2 per face (m)
      std::vector<double>        ghost_face_weight;   //!< (m)
      std::vector<unsigned char> ghost_face_type;     //!< InterfaceType
      std::vector<double>        ghost_face_vertices; //!< 4 per face (m)
      /** 2 per face: phase (0 binder, 1 grain) of the minus and plus side. */
      std::vector<unsigned char> ghost_face_phases;
      std::vector<std::uint64_t> ghost_face_key;
      /** Ghost cells: dofs (6 per cell), reference vertices (6 per cell),
       * phase, as for the owned cells. */
      unsigned int               n_ghost_cells = 0;
      std::vector<unsigned int>  ghost_cell_dofs;
      std::vector<double>        ghost_cell_vertices;
      std::vector<unsigned char> ghost_cell_phase;
      /** active_cell_index() of each ghost cell. */
      std::vector<unsigned int> ghost_cell_active_index;

      // ---- boundary nodes ----
      /** Local indices of dofs held at zero (bottom). */
      std::vector<unsigned int> fixed_dofs;
      /** Local indices of the y dofs moved by the impactor (top). */
      std::vector<unsigned int> top_dofs;
      /** Local indices of the y dofs held by the anvil (bottom; a subset of
       * fixed_dofs). */
      std::vector<unsigned int> bottom_dofs;

      // ---- masses ----
      /**
       * Lumped masses rho A / 3 per DG node and component (row sums of the
       * consistent P1 mass matrix) from the densities of the binder and the
       * grains, @p density (kg/m^3); with @p free_inverse also
       * free_inverse_mass.
       */
      void
      compute_masses(const std::array<double, 2> &density,
                     const bool                   free_inverse);

      /** Mass per unit thickness of every dof (kg/m), owned and ghosts. */
      dealii::LinearAlgebra::distributed::Vector<double> mass;
      /** 1/m of the owned dofs. */
      std::vector<double> inverse_mass;
      /** 1/m on free components and 0 on prescribed ones (fixed_dofs and
       * top_dofs), owned and ghosts: prescribed components are infinitely
       * heavy for the contact corrector. Empty unless asked for. */
      dealii::LinearAlgebra::distributed::Vector<double> free_inverse_mass;
    };
  } // namespace Mesh
} // namespace pbx

#endif
