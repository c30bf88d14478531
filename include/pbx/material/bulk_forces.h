#ifndef pbx_material_bulk_forces_h
#define pbx_material_bulk_forces_h

#include <pbx/base/checkpoint.h>
#include <pbx/base/lanes.h>
#include <pbx/material/bulk_law.h>
#include <pbx/mesh/flat_mesh.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace pbx
{
  namespace Heat
  {
    class TemperatureField;
  }

  namespace Material
  {
    /**
     * The bulk cells of the time loop: per linear triangle of a FlatMesh the
     * deformation gradient F (at this and the last evaluation), the first
     * Piola-Kirchhoff stress P, the stored energy and dissipation of its
     * phase's law, the law's history and the cell temperature; and the three
     * stages of a force evaluation: F from the displacement, the stress of
     * each phase's law on its contiguous batch of cells, and the internal
     * force f_a -= A P grad_X N_a.
     */
    class BulkForces
    {
    public:
      static constexpr unsigned int invalid = ~0u;

      /** What the deformation stage found on this process. */
      struct Deformation
      {
        /** The first cell with det F <= 0 (or not finite), or invalid. */
        unsigned int inverted_cell = invalid;
        /** The largest per-cell eigenvalue bound (1/s^2) and its cell. */
        double       omega2     = 0;
        unsigned int worst_cell = invalid;
      };

      /**
       * F = I, no stress, the laws' initial history, every cell at
       * @p initial_temperature (K). @p laws are the laws of the binder
       * (phase 0) and the grains (phase 1); they must outlive this object.
       */
      void
      initialize(const Mesh::FlatMesh                 &mesh,
                 const std::array<const BulkLaw *, 2> &laws,
                 const double                          initial_temperature);

      /**
       * F = I + sum_a u_a (x) grad_X N_a of every cell at the displacement
       * @p u (local numbering), the last one kept as F_old.
       * @p omega2(c0, n, F, g) is the eigenvalue bound (1/s^2), for the step
       * control, of the n <= n_lanes cells from c0 in SIMD lanes: F the four
       * components and g the six reference shape function gradients of each
       * lane's cell, the lanes past the last cell repeating it.
       */
      template <typename CellEigenvalues>
      Deformation
      update_deformation(const Mesh::FlatMesh  &mesh,
                         const double          *u,
                         const CellEigenvalues &omega2)
      {
        std::swap(F, F_old);
        Deformation result;
        // The displacements of a block of cells one by one from their rows
        // (gathers cost more than scalar loads), then F and the bound in
        // lanes, each lane by the operations of one cell, the gradients
        // read in lanes (cell_gradient_lanes); the block's first inverted
        // cell and largest bound in the order of the cells. The copies of a
        // whole block come first, so that the lanes' loads do not wait on
        // the stores just made.
        constexpr unsigned int block = 8 * n_lanes;
        alignas(64) double     ud[6][block];
        alignas(64) double     Fb[4][block], J[block], w2[block];
        for (unsigned int first = 0; first < mesh.n_cells; first += block)
          {
            const unsigned int n_block = std::min(block, mesh.n_cells - first);
            // rounded up to whole lanes, the last cell repeated
            const unsigned int n_rounded =
              (n_block + n_lanes - 1) / n_lanes * n_lanes;
            for (unsigned int i = 0; i < n_rounded; ++i)
              {
                const unsigned int c = first + std::min(i, n_block - 1);
                // (x0 x1 x2 y0 y1 y2) to (x0 y0 x1 y1 x2 y2)
                const double *row = u + mesh.cell_row[c];
                for (unsigned int a = 0; a < 3; ++a)
                  {
                    ud[2 * a][i]     = row[a];
                    ud[2 * a + 1][i] = row[3 + a];
                  }
              }
            const double *gradients = &mesh.cell_gradient_lanes[6 * first];
            for (unsigned int i0 = 0; i0 < n_rounded; i0 += n_lanes)
              {
                Lanes ua[6], g[6];
                for (unsigned int k = 0; k < 6; ++k)
                  {
                    ua[k] = load_lanes(ud[k] + i0);
                    g[k]  = load_lanes(gradients + 6 * i0 + n_lanes * k);
                  }
                const Lanes Fl[4] = {1. + ua[0] * g[0] + ua[2] * g[2] +
                                       ua[4] * g[4],
                                     ua[0] * g[1] + ua[2] * g[3] + ua[4] * g[5],
                                     ua[1] * g[0] + ua[3] * g[2] + ua[5] * g[4],
                                     1. + ua[1] * g[1] + ua[3] * g[3] +
                                       ua[5] * g[5]};
                for (unsigned int k = 0; k < 4; ++k)
                  store_lanes(Fb[k] + i0, Fl[k]);
                store_lanes(J + i0, Fl[0] * Fl[3] - Fl[1] * Fl[2]);
                store_lanes(
                  w2 + i0,
                  omega2(first + i0, std::min(n_lanes, n_block - i0), Fl, g));
              }
            for (unsigned int i = 0; i < n_block; ++i)
              {
                const unsigned int c = first + i;
                for (unsigned int k = 0; k < 4; ++k)
                  F[4 * c + k] = Fb[k][i];
                if (!(J[i] > 0) && result.inverted_cell == invalid)
                  result.inverted_cell = c;
                if (w2[i] > result.omega2)
                  {
                    result.omega2     = w2[i];
                    result.worst_cell = c;
                  }
              }
          }
        return result;
      }

      /**
       * The stress of every cell by its phase's law over @p step (s), at the
       * current F. Returns the viscous dissipation of the step on this
       * process (J/m); it is added per cell to the cumulative dissipation
       * and, with @p heat, to the cells' heat.
       */
      double
      update_stresses(const Mesh::FlatMesh   &mesh,
                      const double            step,
                      Heat::TemperatureField *heat);

      /** f_a = -A P grad_X N_a for every cell: written, not added, into the
       * cells' rows of @p f, which hold every owned dof once (the faces add
       * theirs after). */
      void
      set_internal_forces(const Mesh::FlatMesh &mesh, double *f) const;

      /** The integrals of the nominal stress components P_xx and P_yy over
       * this process's cells, sum_c A_c P (N): divided by the area, the
       * area averages; and the change of the cells' summed area,
       * sum_c A_c (det F - 1) (m^2 per m). */
      std::array<double, 3>
      integrated_stress_and_area_change(const Mesh::FlatMesh &mesh) const;

      /** Stored energy of this process's cells (J/m). */
      double
      strain_energy(const Mesh::FlatMesh &mesh) const;

      /** F of cell @p c, row major (F_xx, F_xy, F_yx, F_yy). */
      const double *
      deformation_gradient(const unsigned int c) const
      {
        return &F[4 * c];
      }

      /** P of cell @p c (Pa), row major. */
      const double *
      stress(const unsigned int c) const
      {
        return &P[4 * c];
      }

      /** The in-plane Cauchy stress sigma = P F^T / J of cell @p c (Pa):
       * sigma_xx, sigma_yy, sigma_xy. */
      std::array<double, 3>
      cauchy_stress(const unsigned int c) const
      {
        const double *Fc = &F[4 * c], *Pc = &P[4 * c];
        const double  J = Fc[0] * Fc[3] - Fc[1] * Fc[2];
        return {{(Pc[0] * Fc[0] + Pc[1] * Fc[1]) / J,
                 (Pc[2] * Fc[2] + Pc[3] * Fc[3]) / J,
                 (Pc[0] * Fc[2] + Pc[1] * Fc[3]) / J}};
      }

      /** Number of history values held for this process's cells, the
       * cells that round a law's history blocks up included (0 with elastic
       * laws only). */
      std::size_t
      n_history_values() const
      {
        return history.size();
      }

      /** Viscous dissipation per unit volume of every cell so far (J/m^3). */
      const std::vector<double> &
      cumulative_dissipation() const
      {
        return dissipated;
      }

      /** The law of @p phase (0 binder, 1 grains). */
      const BulkLaw &
      law(const unsigned int phase) const
      {
        AssertIndexRange(phase, 2);
        return *laws[phase];
      }

      /** Cell temperatures (K): read by the laws, written by the heat
       * module. */
      std::vector<double> &
      temperatures()
      {
        return temperature;
      }

      const std::vector<double> &
      temperatures() const
      {
        return temperature;
      }

      /** Write the state that the steps change (checkpoints). */
      void
      save(Checkpoint::Writer &writer) const;

      /** Read it back into a BulkForces set up for the same scene. */
      void
      load(Checkpoint::Reader &reader);

    private:
      /** The arrays the steps change, for save() and load() (const with a
       * const @p self). */
      template <typename Self>
      static auto
      state_arrays(Self &self)
      {
        return std::array<decltype(&self.F), 8>{{&self.F,
                                                 &self.F_old,
                                                 &self.P,
                                                 &self.temperature,
                                                 &self.history,
                                                 &self.stored_energy,
                                                 &self.dissipation,
                                                 &self.dissipated}};
      }

      std::array<const BulkLaw *, 2> laws = {{nullptr, nullptr}};
      std::vector<double>            F, F_old, P; // 4 per cell
      std::vector<double>            temperature;
      std::vector<double>            history; // per phase, contiguous
      std::array<std::size_t, 2>     history_begin = {{0, 0}};
      std::vector<double>            stored_energy, dissipation; // per cell
      std::vector<double>            dissipated;                 // per cell
    };
  } // namespace Material
} // namespace pbx

#endif
