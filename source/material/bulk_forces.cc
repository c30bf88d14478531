#include <pbx/base/lanes.h>
#include <pbx/heat/temperature_field.h>
#include <pbx/material/bulk_forces.h>

namespace pbx
{
  namespace Material
  {
    void
    BulkForces::initialize(const Mesh::FlatMesh                 &mesh,
                           const std::array<const BulkLaw *, 2> &phase_laws,
                           const double initial_temperature)
    {
      laws = phase_laws;
      F.assign(4 * mesh.n_cells, 0);
      for (unsigned int c = 0; c < mesh.n_cells; ++c)
        F[4 * c] = F[4 * c + 3] = 1;
      F_old = F;
      P.assign(4 * mesh.n_cells, 0);
      stored_energy.assign(mesh.n_cells, 0);
      dissipation.assign(mesh.n_cells, 0);
      dissipated.assign(mesh.n_cells, 0);
      temperature.assign(mesh.n_cells, initial_temperature);
      // History only for laws that need it, contiguous per phase.
      std::size_t n_history = 0;
      for (unsigned int p = 0; p < 2; ++p)
        {
          history_begin[p] = n_history;
          n_history += laws[p]->history_size(mesh.phase_begin[p + 1] -
                                             mesh.phase_begin[p]);
        }
      history.assign(n_history, 0);
      for (unsigned int p = 0; p < 2; ++p)
        if (laws[p]->n_history_values() > 0)
          laws[p]->initialize_history(&history[history_begin[p]],
                                      mesh.phase_begin[p + 1] -
                                        mesh.phase_begin[p]);
    }

    double
    BulkForces::update_stresses(const Mesh::FlatMesh   &mesh,
                                const double            step,
                                Heat::TemperatureField *heat)
    {
      double viscous = 0;
      for (unsigned int p = 0; p < 2; ++p)
        {
          const unsigned int begin = mesh.phase_begin[p],
                             end   = mesh.phase_begin[p + 1];
          if (begin == end)
            continue;
          CellBatch batch;
          batch.n_cells     = end - begin;
          batch.F           = &F[4 * begin];
          batch.F_old       = &F_old[4 * begin];
          batch.temperature = &temperature[begin];
          batch.history =
            history.empty() ? nullptr : history.data() + history_begin[p];
          batch.P             = &P[4 * begin];
          batch.stored_energy = &stored_energy[begin];
          batch.dissipation   = &dissipation[begin];
          laws[p]->update(step, batch);
          if (laws[p]->n_history_values() > 0)
            for (unsigned int c = begin; c < end; ++c)
              {
                viscous += mesh.cell_area[c] * dissipation[c];
                dissipated[c] += dissipation[c];
                if (heat)
                  heat->add_cell_heat(c, mesh.cell_area[c] * dissipation[c]);
              }
        }
      return viscous;
    }

    void
    BulkForces::set_internal_forces(const Mesh::FlatMesh &mesh, double *f) const
    {
      // Whole blocks of cells in SIMD lanes, each lane by the operations of
      // one cell, then written to the cells' rows (x of the three nodes, then
      // y) one cell after the other; the last cells one by one. (Written,
      // not added: 0 - x is -x, and the owned entries need no zeroing.)
      const unsigned int n_whole = mesh.n_cells / n_lanes * n_lanes;
      for (unsigned int c0 = 0; c0 < n_whole; c0 += n_lanes)
        {
          Lanes Pc[4];
          load_columns(&P[4 * c0], Pc);
          const Lanes        A = load_lanes(&mesh.cell_area[c0]);
          const double      *g = &mesh.cell_gradient_lanes[6 * c0];
          alignas(64) double forces[6][n_lanes];
          for (unsigned int a = 0; a < 3; ++a)
            {
              const Lanes gx = load_lanes(g + n_lanes * (2 * a));
              const Lanes gy = load_lanes(g + n_lanes * (2 * a + 1));
              store_lanes(forces[a], A * (Pc[0] * gx + Pc[1] * gy));
              store_lanes(forces[3 + a], A * (Pc[2] * gx + Pc[3] * gy));
            }
          for (unsigned int l = 0; l < n_lanes; ++l)
            {
              double *row = f + mesh.cell_row[c0 + l];
              for (unsigned int k = 0; k < 6; ++k)
                row[k] = -forces[k][l];
            }
        }
      for (unsigned int c = n_whole; c < mesh.n_cells; ++c)
        {
          const auto    g   = mesh.cell_gradients(c);
          const double *Pc  = &P[4 * c];
          const double  A   = mesh.cell_area[c];
          double       *row = f + mesh.cell_row[c];
          for (unsigned int a = 0; a < 3; ++a)
            {
              row[a]     = -(A * (Pc[0] * g[2 * a] + Pc[1] * g[2 * a + 1]));
              row[3 + a] = -(A * (Pc[2] * g[2 * a] + Pc[3] * g[2 * a + 1]));
            }
        }
    }

    std::array<double, 3>
    BulkForces::integrated_stress_and_area_change(
      const Mesh::FlatMesh &mesh) const
    {
      std::array<double, 3> integral = {{0, 0, 0}};
      for (unsigned int c = 0; c < mesh.n_cells; ++c)
        {
          const double *Fc = &F[4 * c];
          integral[0] += mesh.cell_area[c] * P[4 * c];
          integral[1] += mesh.cell_area[c] * P[4 * c + 3];
          // det F - 1 without the cancellation of det F near 1
          integral[2] +=
            mesh.cell_area[c] * ((Fc[0] - 1) + (Fc[3] - 1) +
                                 (Fc[0] - 1) * (Fc[3] - 1) - Fc[1] * Fc[2]);
        }
      return integral;
    }

    double
    BulkForces::strain_energy(const Mesh::FlatMesh &mesh) const
    {
      double e = 0;
      for (unsigned int c = 0; c < mesh.n_cells; ++c)
        e += mesh.cell_area[c] * stored_energy[c];
      return e;
    }

    void
    BulkForces::save(Checkpoint::Writer &writer) const
    {
      for (const auto *values : state_arrays(*this))
        writer.put(*values);
    }

    void
    BulkForces::load(Checkpoint::Reader &reader)
    {
      for (auto *values : state_arrays(*this))
        reader.get_same_size(*values);
    }
  } // namespace Material
} // namespace pbx
