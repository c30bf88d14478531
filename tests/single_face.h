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

  /** Displacements, velocities and forces of the eight dofs of the face,
   * for tests that step it by the central-difference scheme. */
  struct FaceMotion
  {
    double u[8] = {}, v[8] = {}, f[8] = {};
  };

  /** m v^{n-1/2} . v^{n+1/2} / 2 at step n, the kinetic energy the
   * central-difference step keeps exactly, for nodes of mass @p m (kg/m)
   * and the step @p dt (s): m |v^n|^2 / 2 - dt^2 |f^n|^2 / (8 m). */
  inline double
  shadow_kinetic(const FaceMotion &s, const double m, const double dt)
  {
    double e = 0;
    for (unsigned int i = 0; i < 8; ++i)
      e += 0.5 * m * s.v[i] * s.v[i] - dt * dt * s.f[i] * s.f[i] / (8 * m);
    return e;
  }
} // namespace pbx_tests

#endif
