#ifndef pbx_tests_contact_tools_h
#define pbx_tests_contact_tools_h

// A periodic strip of failed horizontal faces for the contact unit tests,
// and the central difference scheme of the solver on free nodes (no bulk)
// with the contact corrector between predictor and force evaluation.

#include <pbx/contact/contact_surfaces.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <cmath>
#include <vector>

namespace contact_tests
{
  using namespace pbx::Contact;

  /**
   * Coulomb coefficient @p mu on every interface type, with the sweeps of
   * the corrector run to round-off (at most 50), for the comparisons with
   * exact answers; with @p converged false, the default stopping rule.
   */
  inline ContactLaws
  laws_with(const double mu, const bool converged = true)
  {
    return ContactLaws(std::array<double, 3>{{mu, mu, mu}},
                       true,
                       0.25,
                       0.5,
                       converged ? 50 : ContactLaws::default_sweeps,
                       converged ? 1e-12 : ContactLaws::default_tolerance);
  }

  /** Faces in the layout of MeshView. */
  struct FaceArrays
  {
    std::vector<unsigned int>  face_dofs;
    std::vector<double>        face_tangent, face_weight, face_vertices;
    std::vector<unsigned char> face_type;
    std::vector<int>           face_cells;

    /** Point the faces of @p view at these. */
    void
    point(MeshView &view) const
    {
      view.n_faces       = face_weight.size();
      view.face_dofs     = face_dofs.data();
      view.face_tangent  = face_tangent.data();
      view.face_weight   = face_weight.data();
      view.face_type     = face_type.data();
      view.face_vertices = face_vertices.data();
      view.face_cells    = face_cells.data();
    }
  };

  /**
   * n horizontal faces of length h along y = 0 of a periodic strip of
   * length n h; face k owns the dofs 8k .. 8k+7 in the FlatMesh order
   * (a-, a+, b-, b+). The minus side is below. With @p angle (rad) the
   * strip is turned by that angle about the origin (the minus side on the
   * right of the tangent), and with @p periodic false it has ends.
   */
  struct Strip : FaceArrays
  {
    MeshView view;

    Strip(const unsigned int  n,
          const double        h,
          const unsigned char type,
          const double        angle    = 0,
          const bool          periodic = true)
    {
      const double c = std::cos(angle), s = std::sin(angle);
      for (unsigned int k = 0; k < n; ++k)
        {
          for (unsigned int i = 0; i < 8; ++i)
            face_dofs.push_back(8 * k + i);
          face_tangent.insert(face_tangent.end(), {h * c, h * s});
          face_weight.push_back(0.5 * h);
          face_vertices.insert(
            face_vertices.end(),
            {k * h * c, k * h * s, (k + 1) * h * c, (k + 1) * h * s});
          face_type.push_back(type);
          face_cells.insert(face_cells.end(), {int(k), -1});
        }
      point(view);
      view.first_grain_cell = type == pbx::Cohesive::matrix ? n : 0;
      view.side_length      = n * h;
      view.element_size     = h;
      view.periodic         = periodic;
    }
  };

  /** Set every plus-side node's (x, y) entries of @p u to (sx, sy). */
  template <typename VectorType>
  inline void
  move_upper(VectorType        &u,
             const unsigned int n,
             const double       sx,
             const double       sy)
  {
    for (unsigned int k = 0; k < n; ++k)
      for (const unsigned int node : {2u, 6u})
        {
          u[8 * k + node]     = sx;
          u[8 * k + node + 1] = sy;
        }
  }

  /** Total force on the plus-side nodes. */
  template <typename VectorType>
  inline void
  upper_force(const VectorType &f, const unsigned int n, double &fx, double &fy)
  {
    fx = fy = 0;
    for (unsigned int k = 0; k < n; ++k)
      for (const unsigned int node : {2u, 6u})
        {
          fx += f[8 * k + node];
          fy += f[8 * k + node + 1];
        }
  }

  /** The StepState of a step of length @p dt on these vectors. */
  template <typename VectorType>
  inline StepState
  step_state(VectorType  &u,
             VectorType  &v,
             VectorType  &f,
             VectorType  &inverse_mass,
             const double dt)
  {
    StepState state;
    state.time_step    = dt;
    state.displacement = &u;
    state.velocity     = &v;
    state.force        = &f;
    state.inverse_mass = &inverse_mass;
    return state;
  }

  /**
   * One call of ContactSurfaces::correct() on @p n free dofs of mass @p m
   * and a step @p dt; the caller sets the predicted displacements u and
   * the velocities v.
   */
  struct OneCorrection
  {
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    Vector u, v, f, inverse_mass, scratch;

    OneCorrection(const unsigned int n, const double m, const double dt)
      : u(n)
      , v(n)
      , f(n)
      , inverse_mass(n)
      , scratch(n)
      , dt(dt)
    {
      for (unsigned int i = 0; i < n; ++i)
        inverse_mass[i] = 1. / m;
    }

    void
    correct(ContactSurfaces &contact)
    {
      StepState state = step_state(u, v, f, inverse_mass, dt);
      contact.correct(state, scratch);
    }

  private:
    const double dt;
  };

  /**
   * Velocity Verlet on lumped masses loaded by constant external forces,
   * with ContactSurfaces::correct() after the predictor, as in the solver.
   * A dof with mass 0 is fixed. Keeps the ledger: external work (exact for
   * constant loads), frictional heat, normal loss and the impulses the fixed
   * dofs take.
   */
  struct Dynamics
  {
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    ContactSurfaces    &contact;
    const double        dt;
    Vector              u, v, f, inverse_mass, scratch;
    std::vector<double> mass, load;
    double              external = 0, friction = 0, normal_loss = 0;
    /** Sum of the impulses on fixed dofs in the last step (x, y). */
    double support_x = 0, support_y = 0;

    Dynamics(ContactSurfaces           &contact,
             const std::vector<double> &mass,
             const double               dt)
      : contact(contact)
      , dt(dt)
      , u(mass.size())
      , v(mass.size())
      , f(mass.size())
      , inverse_mass(mass.size())
      , scratch(mass.size())
      , mass(mass)
      , load(mass.size(), 0.)
    {
      for (unsigned int i = 0; i < mass.size(); ++i)
        inverse_mass[i] = mass[i] > 0 ? 1. / mass[i] : 0.;
    }

    double
    kinetic() const
    {
      double e = 0;
      for (unsigned int i = 0; i < mass.size(); ++i)
        e += 0.5 * mass[i] * v[i] * v[i];
      return e;
    }

    void
    step()
    {
      for (unsigned int i = 0; i < mass.size(); ++i)
        f[i] = load[i];
      for (unsigned int i = 0; i < mass.size(); ++i)
        {
          v[i] += 0.5 * dt * inverse_mass[i] * f[i];
          if (mass[i] > 0)
            {
              external += load[i] * dt * v[i];
              u[i] += dt * v[i];
            }
        }
      const StepState           state = step_state(u, v, f, inverse_mass, dt);
      const std::vector<double> before(u.begin(), u.end());
      contact.correct(state, scratch);
      // the corrections move the loaded nodes too
      for (unsigned int i = 0; i < mass.size(); ++i)
        if (mass[i] > 0)
          external += load[i] * (u[i] - before[i]);
      const StepLedger &ledger = contact.step_ledger();
      friction += ledger.friction.total();
      normal_loss += ledger.normal_loss;
      support_x = support_y = 0;
      for (const auto &[dof, impulse] : ledger.boundary_impulses)
        (dof % 2 == 0 ? support_x : support_y) += impulse;
      for (unsigned int i = 0; i < mass.size(); ++i)
        v[i] += 0.5 * dt * inverse_mass[i] * f[i];
    }
  };

  /** Masses of a strip: m on the plus-side nodes, the minus side fixed. */
  inline std::vector<double>
  upper_block_masses(const unsigned int n, const double m)
  {
    std::vector<double> mass(8 * n, 0.);
    for (unsigned int k = 0; k < n; ++k)
      for (const unsigned int node : {2u, 6u})
        mass[8 * k + node] = mass[8 * k + node + 1] = m;
    return mass;
  }

  /** Load (qx, qy) on every plus-side node. */
  inline void
  load_upper(std::vector<double> &load,
             const unsigned int   n,
             const double         qx,
             const double         qy)
  {
    move_upper(load, n, qx, qy);
  }

} // namespace contact_tests

#endif
