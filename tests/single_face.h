#ifndef pbx_tests_single_face_h
#define pbx_tests_single_face_h

// One cohesive face of the given type from (0, 0) to (h, 0), its eight dofs
// numbered 0-7 (a-, a+, b-, b+; x then y), for tests of the face kernel.

#include <pbx/cohesive/bilinear_law.h>
#include <pbx/mesh/flat_mesh.h>

namespace pbx_tests
{
  inline pbx::Mesh::FlatMesh
  single_face_mesh(const double h, const pbx::Cohesive::InterfaceType type)
  {
    pbx::Mesh::FlatMesh mesh;
    mesh.n_faces       = 1;
    mesh.face_dofs     = {0, 1, 2, 3, 4, 5, 6, 7};
    mesh.face_tangent  = {h, 0};
    mesh.face_weight   = {0.5 * h};
    mesh.face_type     = {type};
    mesh.face_vertices = {0, 0, h, 0};
    return mesh;
  }
} // namespace pbx_tests

#endif
