#ifndef pbx_contact_flat_mesh_view_h
#define pbx_contact_flat_mesh_view_h

#include <pbx/contact/contact_surfaces.h>
#include <pbx/mesh/flat_mesh.h>

namespace pbx
{
  namespace Contact
  {
    /**
     * The MeshView of a Mesh::FlatMesh. @p element_size is the side h of
     * the crossed squares; @p periodic is true for confined scenes.
     */
    inline MeshView
    make_mesh_view(const Mesh::FlatMesh &mesh,
                   const double          side_length,
                   const double          element_size,
                   const bool            periodic)
    {
      MeshView view;
      view.n_faces             = mesh.n_faces;
      view.face_dofs           = mesh.face_dofs.data();
      view.face_tangent        = mesh.face_tangent.data();
      view.face_weight         = mesh.face_weight.data();
      view.face_type           = mesh.face_type.data();
      view.face_vertices       = mesh.face_vertices.data();
      view.face_cells          = mesh.face_cells.data();
      view.n_cells             = mesh.n_cells;
      view.cell_dofs           = mesh.cell_dofs.data();
      view.cell_vertices       = mesh.cell_vertices.data();
      view.first_grain_cell    = mesh.phase_begin[1];
      view.face_key            = mesh.face_key.data();
      view.n_ghost_faces       = mesh.n_ghost_faces;
      view.ghost_face_dofs     = mesh.ghost_face_dofs.data();
      view.ghost_face_tangent  = mesh.ghost_face_tangent.data();
      view.ghost_face_weight   = mesh.ghost_face_weight.data();
      view.ghost_face_type     = mesh.ghost_face_type.data();
      view.ghost_face_vertices = mesh.ghost_face_vertices.data();
      view.ghost_face_phases   = mesh.ghost_face_phases.data();
      view.ghost_face_key      = mesh.ghost_face_key.data();
      view.n_ghost_cells       = mesh.n_ghost_cells;
      view.ghost_cell_dofs     = mesh.ghost_cell_dofs.data();
      view.ghost_cell_vertices = mesh.ghost_cell_vertices.data();
      view.ghost_cell_phase    = mesh.ghost_cell_phase.data();
      view.side_length         = side_length;
      view.element_size        = element_size;
      view.periodic            = periodic;
      return view;
    }
  } // namespace Contact
} // namespace pbx

#endif
