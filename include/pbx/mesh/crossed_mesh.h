#ifndef pbx_mesh_crossed_mesh_h
#define pbx_mesh_crossed_mesh_h

#include <pbx/microstructure/microstructure.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/grid/tria.h>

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
     * Partition the serial mesh (METIS) and build the fully distributed
     * triangulation of this process from it; periodicity is carried over.
     */
    void
    distribute(dealii::Triangulation<2>                             &serial,
               dealii::parallel::fullydistributed::Triangulation<2> &tria,
               const bool                                            periodic);
  } // namespace Mesh
} // namespace pbx

#endif
