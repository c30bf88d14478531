#include <pbx/solver/support_planes.h>

#include <algorithm>
#include <cmath>

namespace pbx
{
  namespace Solver
  {
    void
    SupportPlanes::initialize(const Mesh::FlatMesh &flat_mesh,
                              const double          side_length,
                              const double          element_size)
    {
      mesh = &flat_mesh;
      L    = side_length;
      band = element_size;
      impulses.fill({0., 0.});
      anvil_impulses.fill(0.);
      std::vector<bool> prescribed(flat_mesh.inverse_mass.size(), false);
      for (const auto *dofs : {&flat_mesh.fixed_dofs, &flat_mesh.top_dofs})
        for (const unsigned int i : *dofs)
          prescribed[i] = true;
      nodes.clear();
      near.clear();
      clearance   = 0;
      checked_top = 0;
      for (unsigned int c = 0; c < flat_mesh.n_cells; ++c)
        for (unsigned int a = 0; a < 3; ++a)
          {
            const unsigned int i = flat_mesh.cell_dofs[6 * c + 2 * a + 1];
            if (i < prescribed.size() && !prescribed[i])
              nodes.emplace_back(i, flat_mesh.cell_vertices[6 * c + 2 * a + 1]);
          }
    }

    double
    SupportPlanes::hold(double       *u,
                        double       *v,
                        const double *f,
                        const double  dt,
                        const double  u_top_old,
                        const double  u_top_new,
                        const double  v_top_before,
                        double       &work,
                        double       &loss,
                        double       &anvil_impulse,
                        const double  reach)
    {
      const double top_old = L + u_top_old, top_new = L + u_top_new;
      // the plane's velocity over the two steps the booked work spans
      const double v_plane =
        0.5 * ((u_top_new - u_top_old) / dt + v_top_before);
      double     impulse_top = 0, lost = 0, done = 0;
      const auto hold_one = [&](const unsigned int i, const double Y) {
        const double y = Y + u[i], y_old = y - dt * v[i];
        double       du = 0, plane_velocity = 0;
        bool         at_top = false;
        if (top_new - y < std::min(0., top_old - y_old))
          {
            du             = (top_new - y) - std::min(0., top_old - y_old);
            plane_velocity = v_plane;
            at_top         = true;
          }
        else if (y < std::min(0., y_old))
          du = std::min(0., y_old) - y;
        else
          return;
        const double v_old = v[i] - dt * f[i] * mesh->inverse_mass[i];
        const double J     = mesh->mass.local_element(i) * du / dt;
        v[i] += du / dt;
        u[i] += du;
        // work of J on the node, J (v^{n+1/2,+} + v^{n-1/2,+})/2
        lost += J * plane_velocity - 0.5 * J * (v[i] + v_old);
        if (at_top)
          {
            impulse_top += J;
            done += J * plane_velocity;
          }
        else
          anvil_impulse += J;
      };
      // A node outside `near` was at least `clearance` from both planes at
      // the last check of all nodes, and has moved since by at most the
      // reach of each call, and the top plane by its own motion: while that
      // leaves room, none of them can have reached a plane, and only the
      // nodes near one are checked. Otherwise all of them are, and the
      // near ones are listed again.
      clearance -= reach + std::abs(u_top_new - checked_top);
      checked_top = u_top_new;
      if (clearance > 0)
        for (const unsigned int k : near)
          hold_one(nodes[k].first, nodes[k].second);
      else
        {
          near.clear();
          for (unsigned int k = 0; k < nodes.size(); ++k)
            {
              const auto &[i, Y] = nodes[k];
              hold_one(i, Y);
              const double y = Y + u[i];
              if (y < band || top_new - y < band)
                near.push_back(k);
            }
          clearance = band;
          ++n_full_checks;
        }
      loss += lost;
      work += done;
      return impulse_top;
    }

    std::array<double, 3>
    SupportPlanes::window_sums() const
    {
      std::array<double, 3> sums = {{0, 0, 0}}; // impactor, anvil, time
      for (unsigned int k = 0; k < window; ++k)
        {
          sums[0] += impulses[k].first;
          sums[1] += anvil_impulses[k];
          sums[2] += impulses[k].second;
        }
      return sums;
    }

    void
    SupportPlanes::add_mean_force(double &force) const
    {
      const auto sums = window_sums();
      if (sums[2] > 0)
        force += sums[0] / sums[2];
    }

    double
    SupportPlanes::anvil_mean_force() const
    {
      const auto sums = window_sums();
      return sums[2] > 0 ? sums[1] / sums[2] : 0.;
    }

    void
    SupportPlanes::save(Checkpoint::Writer &writer) const
    {
      writer.put(near);
      writer.put(clearance);
      writer.put(checked_top);
      writer.put(impulses);
      writer.put(anvil_impulses);
    }

    void
    SupportPlanes::load(Checkpoint::Reader &reader)
    {
      reader.get(near);
      reader.get(clearance);
      reader.get(checked_top);
      reader.get(impulses);
      reader.get(anvil_impulses);
    }
  } // namespace Solver
} // namespace pbx
