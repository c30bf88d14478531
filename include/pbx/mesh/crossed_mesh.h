#ifndef pbx_mesh_crossed_mesh_h
#define pbx_mesh_crossed_mesh_h

#include <pbx/microstructure/microstructure.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/grid/tria.h>

#include <functional>

namespace pbx
{
  namespace Mesh
  {
    /** Boundary ids of the square's sides. */
    enum BoundaryId : unsigned int
    {
      left   = 0,
      right  = 1,
      bottom = 2,
      top    = 3
    };

    /** The square and its element size (subsection "Geometry"). */
    struct Geometry
    {
      double       side_length  = 3e-3;
      double       element_size = 30e-6;
      unsigned int n_squares    = 100;
      /** Processes per set-up group, 0: the processes of a node
       * (distribute()). */
      unsigned int group_size = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * The crossed-triangle mesh of [0, L]^2: n x n squares, each split into
     * four triangles by its diagonals (one centre vertex per square), all
     * counter-clockwise. Boundary ids as in BoundaryId.
     */
    void
    make_crossed_square(dealii::Triangulation<2> &tria,
                        const double              side_length,
                        const unsigned int        n_squares);

    /** Material id of every cell from the phase at its centroid. */
    void
    assign_phases(dealii::Triangulation<2>             &tria,
                  const Microstructure::Microstructure &microstructure);

    /** Make the left and right sides periodic (x). */
    void
    make_periodic_in_x(dealii::Triangulation<2> &tria);

    /**
     * Build the fully distributed triangulation @p tria. The processes form
     * groups of @p group_size consecutive ranks (0: the processes that share
     * the node of rank 0, MPI_COMM_TYPE_SHARED); the first of each group
     * alone builds the serial mesh with @p make_serial, partitions it over
     * all processes (METIS, the same partition in every group) and sends each
     * process of its group the description of its part and ghost layer
     * (TriangulationDescription). No other process ever holds the whole
     * mesh. Periodicity in x is added to the distributed mesh if
     * @p periodic (the serial mesh must have it too).
     */
    void
    distribute(
      const std::function<void(dealii::Triangulation<2> &)> &make_serial,
      dealii::parallel::fullydistributed::Triangulation<2>  &tria,
      const bool                                             periodic,
      const unsigned int                                     group_size);

    /** The group size distribute() uses for @p group_size on @p comm. */
    unsigned int
    set_up_group_size(const MPI_Comm comm, const unsigned int group_size);
  } // namespace Mesh
} // namespace pbx

#endif
