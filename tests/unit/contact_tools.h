#ifndef pbx_tests_contact_tools_h
#define pbx_tests_contact_tools_h

// A periodic strip of failed horizontal faces for the contact unit tests.

#include <pbx/contact/contact_surfaces.h>

#include <array>
#include <vector>

namespace contact_tests
{
  using namespace pbx::Contact;

  /**
   * n horizontal faces of length h along y = 0 of a periodic strip of
   * length n h; face k owns the dofs 8k .. 8k+7 in the FlatMesh order
   * (a-, a+, b-, b+). The minus side is below.
   */
  struct Strip
  {
    std::vector<unsigned int>  face_dofs;
    std::vector<double>        face_tangent, face_weight, face_vertices;
    std::vector<unsigned char> face_type;
    std::vector<int>           face_cells;
    MeshView                   view;

    Strip(const unsigned int n, const double h, const unsigned char type)
    {
      for (unsigned int k = 0; k < n; ++k)
        {
          for (unsigned int i = 0; i < 8; ++i)
            face_dofs.push_back(8 * k + i);
          face_tangent.insert(face_tangent.end(), {h, 0.});
          face_weight.push_back(0.5 * h);
          face_vertices.insert(face_vertices.end(),
                               {k * h, 0., (k + 1) * h, 0.});
          face_type.push_back(type);
          face_cells.insert(face_cells.end(), {int(k), -1});
        }
      view.n_faces          = n;
      view.face_dofs        = face_dofs.data();
      view.face_tangent     = face_tangent.data();
      view.face_weight      = face_weight.data();
      view.face_type        = face_type.data();
      view.face_vertices    = face_vertices.data();
      view.face_cells       = face_cells.data();
      view.first_grain_cell = type == pbx::Cohesive::matrix ? n : 0;
      view.side_length      = n * h;
      view.element_size     = h;
      view.periodic         = true;
    }
  };

  /** Displace every plus-side node by (sx, sy). */
  inline void
  move_upper(std::vector<double> &u,
             const unsigned int   n,
             const double         sx,
             const double         sy)
  {
    for (unsigned int k = 0; k < n; ++k)
      for (const unsigned int node : {2u, 6u})
        {
          u[8 * k + node]     = sx;
          u[8 * k + node + 1] = sy;
        }
  }

  /** Total force on the plus-side nodes. */
  inline void
  upper_force(const std::vector<double> &f,
              const unsigned int         n,
              double                    &fx,
              double                    &fy)
  {
    fx = fy = 0;
    for (unsigned int k = 0; k < n; ++k)
      for (const unsigned int node : {2u, 6u})
        {
          fx += f[8 * k + node];
          fy += f[8 * k + node + 1];
        }
  }

  inline std::array<FrictionParameters, 3>
  parameters(const double mu, const double kn, const double kt)
  {
    FrictionParameters p;
    p.friction_coefficient = mu;
    p.normal_penalty       = kn;
    p.tangential_penalty   = kt;
    return {{p, p, p}};
  }
} // namespace contact_tests

#endif
