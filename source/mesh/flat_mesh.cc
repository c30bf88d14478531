#include <pbx/cohesive/bilinear_law.h>
#include <pbx/mesh/crossed_mesh.h>
#include <pbx/mesh/flat_mesh.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>

#include <algorithm>
#include <cmath>

namespace pbx
{
  namespace Mesh
  {
    namespace
    {
      using CellIterator = dealii::DoFHandler<2>::active_cell_iterator;

      /** Local (x, y) vector indices of the three nodes of a cell. */
      std::array<unsigned int, 6>
      node_dofs(const CellIterator                           &cell,
                const dealii::Utilities::MPI::Partitioner    &partitioner,
                std::vector<dealii::types::global_dof_index> &scratch)
      {
        const auto &fe = cell->get_fe();
        cell->get_dof_indices(scratch);
        std::array<unsigned int, 6> result;
        for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
          {
            const auto ci = fe.system_to_component_index(i);
            result[2 * ci.second + ci.first] =
              partitioner.global_to_local(scratch[i]);
          }
        return result;
      }

      /** Cell-local vertex of @p cell at @p p, allowing a shift by +-L in x. */
      unsigned int
      matching_vertex(const CellIterator     &cell,
                      const dealii::Point<2> &p,
                      const double            side_length,
                      const double            tolerance)
      {
        for (const unsigned int v : cell->vertex_indices())
          {
            const dealii::Point<2> q  = cell->vertex(v);
            const double           dx = std::abs(q[0] - p[0]);
            if (std::abs(q[1] - p[1]) < tolerance &&
                (dx < tolerance || std::abs(dx - side_length) < tolerance))
              return v;
          }
        AssertThrow(false,
                    dealii::ExcMessage("Internal error: the two sides of a "
                                       "face have no matching node."));
        return 0;
      }
    } // namespace


    void
    FlatMesh::build(const dealii::DoFHandler<2> &dof_handler,
                    const double                 side_length,
                    const bool                   sliding_bottom,
                    const bool                   stuck_top)
    {
      dealii::IndexSet relevant;
      dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
      partitioner = std::make_shared<dealii::Utilities::MPI::Partitioner>(
        dof_handler.locally_owned_dofs(),
        relevant,
        dof_handler.get_communicator());

      std::vector<dealii::types::global_dof_index> scratch(
        dof_handler.get_fe().n_dofs_per_cell());

      // Cells, binder (material id 0) first, then grain.
      std::vector<CellIterator> owned;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          owned.push_back(cell);
      std::stable_sort(owned.begin(),
                       owned.end(),
                       [](const CellIterator &a, const CellIterator &b) {
                         return a->material_id() < b->material_id();
                       });
      n_cells = owned.size();
      std::map<dealii::CellId, unsigned int> flat_index;
      std::vector<double>                    gradients;
      phase_begin = {{0, 0, n_cells}};
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          const auto &cell       = owned[c];
          flat_index[cell->id()] = c;
          if (cell->material_id() == 0)
            ++phase_begin[1];
          const auto dofs = node_dofs(cell, *partitioner, scratch);
          cell_dofs.insert(cell_dofs.end(), dofs.begin(), dofs.end());

          // Gradients of the linear shape functions of the reference
          // triangle: grad N_a = perp(X_c - X_b) / (2 A) for (a, b, c) cyclic.
          const dealii::Point<2> X[3] = {cell->vertex(0),
                                         cell->vertex(1),
                                         cell->vertex(2)};
          const double two_area = (X[1][0] - X[0][0]) * (X[2][1] - X[0][1]) -
                                  (X[2][0] - X[0][0]) * (X[1][1] - X[0][1]);
          AssertThrow(two_area > 0,
                      dealii::ExcMessage("Internal error: a triangle is not "
                                         "counter-clockwise."));
          double longest = 0;
          for (unsigned int a = 0; a < 3; ++a)
            {
              const dealii::Point<2> &Xb = X[(a + 1) % 3], &Xc = X[(a + 2) % 3];
              gradients.push_back((Xb[1] - Xc[1]) / two_area);
              gradients.push_back((Xc[0] - Xb[0]) / two_area);
              cell_vertices.push_back(X[a][0]);
              cell_vertices.push_back(X[a][1]);
              longest = std::max(longest, Xb.distance(Xc));
            }
          cell_area.push_back(0.5 * two_area);
          cell_altitude.push_back(two_area / longest);
          cell_active_index.push_back(cell->active_cell_index());
        }

      // Faces: every interior and periodic face, computed by the side with
      // the smaller CellId (a partition-independent rule), when that side is
      // owned here.
      const double tolerance =
        1e-6 *
        std::sqrt(cell_area.empty() ? side_length * side_length : cell_area[0]);
      // A face from its minus cell: node pair a then b, (minus, plus) each.
      struct FaceArrays
      {
        std::vector<unsigned int>  *dofs;
        std::vector<double>        *tangent, *weight, *vertices;
        std::vector<unsigned char> *type;
        std::vector<std::uint64_t> *key;
      };
      const FaceArrays own         = {&face_dofs,
                                      &face_tangent,
                                      &face_weight,
                                      &face_vertices,
                                      &face_type,
                                      &face_key};
      const FaceArrays ghost       = {&ghost_face_dofs,
                                      &ghost_face_tangent,
                                      &ghost_face_weight,
                                      &ghost_face_vertices,
                                      &ghost_face_type,
                                      &ghost_face_key};
      const auto       append_face = [&](const CellIterator &cell,
                                   const unsigned int  f,
                                   const CellIterator &neighbor,
                                   const FaceArrays   &out) {
        const auto       mdofs = node_dofs(cell, *partitioner, scratch);
        const auto       ndofs = node_dofs(neighbor, *partitioner, scratch);
        dealii::Point<2> Xa    = cell->face(f)->vertex(0),
                         Xb    = cell->face(f)->vertex(1);
        // Orient so that perp(X_b - X_a) points out of the minus cell.
        const dealii::Tensor<1, 2> outward =
          cell->face(f)->center() - cell->center();
        if (-(Xb[1] - Xa[1]) * outward[0] + (Xb[0] - Xa[0]) * outward[1] < 0)
          std::swap(Xa, Xb);
        for (const dealii::Point<2> &X : {Xa, Xb})
          {
            const unsigned int vm =
              matching_vertex(cell, X, side_length, tolerance);
            const unsigned int vp =
              matching_vertex(neighbor, X, side_length, tolerance);
            out.dofs->insert(out.dofs->end(),
                             {mdofs[2 * vm],
                              mdofs[2 * vm + 1],
                              ndofs[2 * vp],
                              ndofs[2 * vp + 1]});
            out.vertices->insert(out.vertices->end(), {X[0], X[1]});
          }
        out.tangent->insert(out.tangent->end(), {Xb[0] - Xa[0], Xb[1] - Xa[1]});
        out.weight->push_back(0.5 * Xa.distance(Xb));
        out.type->push_back(Cohesive::interface_type(cell->material_id(),
                                                     neighbor->material_id()));
        out.key->push_back(3 * std::uint64_t(cell->global_active_cell_index()) +
                           f);
      };
      const auto neighbor_of = [](const CellIterator &cell,
                                  const unsigned int  f,
                                  CellIterator       &neighbor,
                                  bool               &is_periodic) {
        is_periodic = false;
        if (!cell->at_boundary(f))
          neighbor = cell->neighbor(f);
        else if (cell->has_periodic_neighbor(f))
          {
            neighbor    = cell->periodic_neighbor(f);
            is_periodic = true;
          }
        else
          return false;
        return true;
      };
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          const auto &cell = owned[c];
          for (const unsigned int f : cell->face_indices())
            {
              CellIterator neighbor;
              bool         is_periodic = false;
              if (!neighbor_of(cell, f, neighbor, is_periodic))
                {
                  // Loaded boundaries.
                  const auto id = cell->face(f)->boundary_id();
                  if (id != Mesh::bottom && id != Mesh::top)
                    continue;
                  for (const unsigned int v : {0u, 1u})
                    {
                      const unsigned int cv =
                        matching_vertex(cell,
                                        cell->face(f)->vertex(v),
                                        side_length,
                                        tolerance);
                      const unsigned int *d = &cell_dofs[6 * c + 2 * cv];
                      if (id == Mesh::bottom)
                        {
                          // x only where the bottom is fixed, or at x = 0
                          // to remove the rigid motion of a sliding bottom
                          const dealii::Point<2> X = cell->vertex(cv);
                          if (!sliding_bottom || X[0] < tolerance)
                            fixed_dofs.push_back(d[0]);
                          fixed_dofs.push_back(d[1]);
                          bottom_dofs.push_back(d[1]);
                        }
                      else
                        {
                          if (stuck_top)
                            fixed_dofs.push_back(d[0]);
                          top_dofs.push_back(d[1]);
                        }
                    }
                  continue;
                }
              if (!(cell->id() < neighbor->id()))
                continue;
              append_face(cell, f, neighbor, own);
              face_cells.push_back(c);
              const auto it = flat_index.find(neighbor->id());
              face_cells.push_back(neighbor->is_locally_owned() &&
                                       it != flat_index.end() ?
                                     static_cast<int>(it->second) :
                                     -1);
              n_periodic_faces += is_periodic;
              ++n_faces;
            }
        }

      // The ghost layer: its cells, and the faces of it that another process
      // computes (the minus side, the one with the smaller CellId, is not
      // owned here), between two cells this process can see.
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          if (!cell->is_ghost())
            continue;
          const auto dofs = node_dofs(cell, *partitioner, scratch);
          ghost_cell_dofs.insert(ghost_cell_dofs.end(),
                                 dofs.begin(),
                                 dofs.end());
          for (const unsigned int v : {0u, 1u, 2u})
            ghost_cell_vertices.insert(ghost_cell_vertices.end(),
                                       {cell->vertex(v)[0],
                                        cell->vertex(v)[1]});
          ghost_cell_phase.push_back(cell->material_id() == 0 ? 0 : 1);
          ghost_cell_active_index.push_back(cell->active_cell_index());
          ++n_ghost_cells;
          for (const unsigned int f : cell->face_indices())
            {
              CellIterator neighbor;
              bool         is_periodic;
              if (!neighbor_of(cell, f, neighbor, is_periodic) ||
                  neighbor->is_artificial() || !(cell->id() < neighbor->id()))
                continue;
              append_face(cell, f, neighbor, ghost);
              ghost_face_phases.push_back(cell->material_id() == 0 ? 0 : 1);
              ghost_face_phases.push_back(neighbor->material_id() == 0 ? 0 : 1);
              ++n_ghost_faces;
            }
        }

      set_cell_gradients(gradients);
      set_up_rows();

      std::sort(fixed_dofs.begin(), fixed_dofs.end());
      fixed_dofs.erase(std::unique(fixed_dofs.begin(), fixed_dofs.end()),
                       fixed_dofs.end());
      std::sort(bottom_dofs.begin(), bottom_dofs.end());
      bottom_dofs.erase(std::unique(bottom_dofs.begin(), bottom_dofs.end()),
                        bottom_dofs.end());
      std::sort(top_dofs.begin(), top_dofs.end());
      top_dofs.erase(std::unique(top_dofs.begin(), top_dofs.end()),
                     top_dofs.end());
    }

    void
    FlatMesh::set_up_rows()
    {
      const auto is_row = [](const unsigned int *d) {
        for (unsigned int a = 0; a < 3; ++a)
          for (unsigned int i = 0; i < 2; ++i)
            if (d[2 * a + i] != d[0] + 3 * i + a)
              return false;
        return true;
      };
      for (const auto *dofs : {&cell_dofs, &ghost_cell_dofs})
        for (std::size_t c = 0; c < dofs->size() / 6; ++c)
          AssertThrow(is_row(&(*dofs)[6 * c]),
                      dealii::ExcMessage(
                        "Internal error: the dofs of a cell are not "
                        "consecutive (x of its three nodes, then y)."));
      cell_row.resize(n_cells);
      for (unsigned int c = 0; c < n_cells; ++c)
        cell_row[c] = cell_dofs[6 * c];
    }

    void
    FlatMesh::set_cell_gradients(const std::vector<double> &gradients)
    {
      AssertThrow(gradients.size() == 6 * std::size_t(n_cells),
                  dealii::ExcMessage("Internal error: six gradient values "
                                     "per cell expected."));
      const std::size_t n_rounded =
        (std::size_t(n_cells) + n_lanes - 1) / n_lanes * n_lanes;
      cell_gradient_lanes.resize(6 * n_rounded);
      for (std::size_t c = 0; c < n_rounded && n_cells > 0; ++c)
        {
          const std::size_t from = std::min<std::size_t>(c, n_cells - 1);
          for (unsigned int k = 0; k < 6; ++k)
            cell_gradient_lanes[gradient_index(c, k)] = gradients[6 * from + k];
        }
    }

    void
    FlatMesh::compute_masses(const std::array<double, 2> &density,
                             const bool                   free_inverse)
    {
      mass.reinit(partitioner);
      for (unsigned int p = 0; p < 2; ++p)
        for (unsigned int c = phase_begin[p]; c < phase_begin[p + 1]; ++c)
          for (unsigned int i = 0; i < 6; ++i)
            mass.local_element(cell_dofs[6 * c + i]) =
              density[p] * cell_area[c] / 3;
      mass.update_ghost_values();
      inverse_mass.resize(mass.locally_owned_size());
      for (unsigned int i = 0; i < inverse_mass.size(); ++i)
        inverse_mass[i] = 1. / mass.local_element(i);
      if (!free_inverse)
        return;
      free_inverse_mass.reinit(partitioner);
      for (unsigned int i = 0; i < inverse_mass.size(); ++i)
        free_inverse_mass.local_element(i) = inverse_mass[i];
      for (const auto *dofs : {&fixed_dofs, &top_dofs})
        for (const unsigned int i : *dofs)
          free_inverse_mass.local_element(i) = 0;
      free_inverse_mass.update_ghost_values();
    }
  } // namespace Mesh
} // namespace pbx
