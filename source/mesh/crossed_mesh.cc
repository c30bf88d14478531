#include <pbx/mesh/crossed_mesh.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>

#include <cmath>
#include <sstream>

namespace pbx
{
  namespace Mesh
  {
    void
    Geometry::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      prm.declare_entry("Side length",
                        "3e-3",
                        dealii::Patterns::Double(0),
                        "Side L of the square specimen. Units: m.");
      prm.declare_entry(
        "Element size",
        "30e-6",
        dealii::Patterns::Double(0),
        "Side h of the squares of the crossed-triangle mesh (each square is "
        "four triangles); L/h must be an integer. The paper uses 15-60e-6. "
        "Units: m.");
      prm.declare_entry(
        "Set-up group size",
        "0",
        dealii::Patterns::Integer(0),
        "With MPI, the processes build the mesh in groups of this many "
        "consecutive ranks: the first of each group alone makes the whole "
        "serial mesh, partitions it and sends each process of its group its "
        "part, so no other process holds the whole mesh (the memory of the "
        "set-up on a cluster). 0: the processes of one node (those sharing "
        "memory with rank 0); 1: every process builds it. Results do not "
        "depend on it. Units: processes.");
      prm.leave_subsection();
    }

    void
    Geometry::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      side_length  = prm.get_double("Side length");
      element_size = prm.get_double("Element size");
      group_size   = prm.get_integer("Set-up group size");
      prm.leave_subsection();
      AssertThrow(side_length > 0,
                  dealii::ExcMessage("Geometry/Side length must be > 0 (m)."));
      AssertThrow(element_size > 0,
                  dealii::ExcMessage("Geometry/Element size must be > 0 (m)."));
      const double       ratio = side_length / element_size;
      std::ostringstream s;
      s << "Geometry: Side length / Element size = " << ratio
        << " must be an integer of at least 2 (the mesh has n x n squares); "
        << "for example Element size = "
        << side_length / std::max(2., std::round(ratio));
      AssertThrow(std::abs(ratio - std::round(ratio)) < 1e-6 * ratio &&
                    std::round(ratio) >= 2,
                  dealii::ExcMessage(s.str()));
      AssertThrow(ratio <= 2000,
                  dealii::ExcMessage("Geometry: more than 2000 x 2000 squares "
                                     "(Side length / Element size = " +
                                     std::to_string(ratio) +
                                     ") is beyond what this program is for."));
      n_squares = static_cast<unsigned int>(std::round(ratio));
    }

    void
    make_crossed_square(dealii::Triangulation<2> &tria,
                        const double              side_length,
                        const unsigned int        n)
    {
      const double                     h = side_length / n;
      std::vector<dealii::Point<2>>    vertices;
      std::vector<dealii::CellData<2>> cells;
      vertices.reserve((n + 1) * (n + 1) + n * n);
      for (unsigned int j = 0; j <= n; ++j)
        for (unsigned int i = 0; i <= n; ++i)
          vertices.emplace_back(i * h, j * h);
      const unsigned int first_centre = vertices.size();
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int i = 0; i < n; ++i)
          vertices.emplace_back((i + 0.5) * h, (j + 0.5) * h);

      const auto corner = [n](const unsigned int i, const unsigned int j) {
        return j * (n + 1) + i;
      };
      cells.reserve(4 * n * n);
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int i = 0; i < n; ++i)
          {
            const unsigned int v00 = corner(i, j), v10 = corner(i + 1, j),
                               v11             = corner(i + 1, j + 1),
                               v01             = corner(i, j + 1),
                               c               = first_centre + j * n + i;
            const unsigned int triangles[4][3] = {{v00, v10, c},
                                                  {v10, v11, c},
                                                  {v11, v01, c},
                                                  {v01, v00, c}};
            for (const auto &t : triangles)
              {
                dealii::CellData<2> cell(3);
                cell.vertices = {t[0], t[1], t[2]};
                cells.push_back(cell);
              }
          }
      tria.create_triangulation(vertices, cells, dealii::SubCellData());

      const double tolerance = 1e-6 * h;
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const dealii::Point<2> c = cell->face(f)->center();
              if (std::abs(c[0]) < tolerance)
                cell->face(f)->set_boundary_id(left);
              else if (std::abs(c[0] - side_length) < tolerance)
                cell->face(f)->set_boundary_id(right);
              else if (std::abs(c[1]) < tolerance)
                cell->face(f)->set_boundary_id(bottom);
              else
                cell->face(f)->set_boundary_id(top);
            }
    }

    void
    assign_phases(dealii::Triangulation<2>             &tria,
                  const Microstructure::Microstructure &microstructure)
    {
      for (const auto &cell : tria.active_cell_iterators())
        {
          const dealii::Point<2> c = cell->center();
          cell->set_material_id(microstructure.phase_at(c[0], c[1]));
        }
    }

    void
    make_periodic_in_x(dealii::Triangulation<2> &tria)
    {
      std::vector<dealii::GridTools::PeriodicFacePair<
        dealii::Triangulation<2>::cell_iterator>>
        pairs;
      dealii::GridTools::collect_periodic_faces(tria, left, right, 0, pairs);
      tria.add_periodicity(pairs);
    }

    unsigned int
    set_up_group_size(const MPI_Comm comm, const unsigned int group_size)
    {
      const unsigned int n_ranks =
        dealii::Utilities::MPI::n_mpi_processes(comm);
      unsigned int size = group_size;
      if (size == 0)
        {
          // the processes on the node of rank 0
          MPI_Comm node;
          MPI_Comm_split_type(comm,
                              MPI_COMM_TYPE_SHARED,
                              0,
                              MPI_INFO_NULL,
                              &node);
          int node_size = 1;
          MPI_Comm_size(node, &node_size);
          MPI_Comm_free(&node);
          size = dealii::Utilities::MPI::broadcast(comm,
                                                   static_cast<unsigned int>(
                                                     node_size),
                                                   0);
        }
      return std::max(1u, std::min(size, n_ranks));
    }

    void
    distribute(
      const std::function<void(dealii::Triangulation<2> &)> &make_serial,
      dealii::parallel::fullydistributed::Triangulation<2>  &tria,
      const bool                                             periodic,
      const unsigned int                                     group_size)
    {
      const MPI_Comm comm        = tria.get_communicator();
      const auto     description = dealii::TriangulationDescription::Utilities::
        create_description_from_triangulation_in_groups<2, 2>(
          make_serial,
          [](dealii::Triangulation<2> &serial,
             const MPI_Comm           &comm,
             const unsigned int) {
            const unsigned int n_ranks =
              dealii::Utilities::MPI::n_mpi_processes(comm);
            if (n_ranks > 1)
              dealii::GridTools::partition_triangulation(n_ranks, serial);
          },
          comm,
          set_up_group_size(comm, group_size));
      tria.create_triangulation(description);
      if (periodic)
        {
          std::vector<dealii::GridTools::PeriodicFacePair<
            dealii::Triangulation<2>::cell_iterator>>
            pairs;
          dealii::GridTools::collect_periodic_faces(
            static_cast<const dealii::Triangulation<2> &>(tria),
            left,
            right,
            0,
            pairs);
          tria.add_periodicity(pairs);
        }
    }
  } // namespace Mesh
} // namespace pbx
