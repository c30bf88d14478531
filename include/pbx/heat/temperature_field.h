#ifndef pbx_heat_temperature_field_h
#define pbx_heat_temperature_field_h

#include <pbx/base/checkpoint.h>
#include <pbx/heat/thermal_properties.h>
#include <pbx/mesh/flat_mesh.h>

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/numerics/data_out.h>

#include <array>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace pbx
{
  /**
   * The temperature field (doc/heat.md; paper eqs. 17-18) and its
   * coupling to the mechanical time loop. See doc/heat.md.
   */
  namespace Heat
  {
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    /** What the temperature field does. */
    enum class Mode
    {
      /** No temperature field: the solver does not construct one. */
      off,
      /** Sources heat the vertices; no conduction. */
      adiabatic,
      /** Sources and explicit conduction. */
      conduction
    };

    /** Parameters of subsection "Heat". */
    struct Parameters
    {
      Mode mode = Mode::conduction;
      /** k per phase, binder (0) and grain (1) (W/(m K)). */
      std::array<double, 2> conductivity = {{0.14, 0.40}};
      /** Time between two thermal steps (s); 0: every call of advance. */
      double thermal_step_interval = 1e-8;
      /**
       * Largest rise (K) the heat waiting for the thermal step may make at a
       * vertex before the step is taken early; 0: no such limit.
       */
      double maximum_lag = 0.25;
      /** Fraction of the positivity limit min_i C_i / K_ii. */
      double safety_factor = 0.9;
      /** Width of the bins of temperature_histogram.csv (K). */
      double histogram_bin_width = 10;
      /** Temperatures of the hot-spot statistics (K). */
      std::vector<double> hot_spot_thresholds = {400., 500.};

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /** Hot-spot statistics at one threshold. */
    struct HotRegions
    {
      double       threshold      = 0; //!< K
      double       area           = 0; //!< area of cells above it (m^2)
      unsigned int n_regions      = 0; //!< connected through vertices
      double       largest_region = 0; //!< area of the largest region (m^2)
    };

    /** Statistics of the cell temperatures for summary.txt. */
    struct HotSpotStatistics
    {
      double                  max_temperature      = 0; //!< K (vertex maximum)
      double                  max_cell_temperature = 0; //!< K
      std::vector<HotRegions> regions;                  //!< one per threshold
    };

    /**
     * Continuous P1 temperature T on the triangles of the mechanical mesh,
     * one value per mesh vertex. Vertices on the two periodic sides x = 0
     * and x = L are identified (one value), so T is continuous at every node
     * junction, periodic and broken faces included (eq. 18).
     *
     * Lumped heat capacity and conduction matrix
     * @f[
     *   C_i = \sum_{e \ni i} \rho_e c_e A_e / 3, \qquad
     *   K_{ij} = \sum_e k_e A_e \nabla N_i \cdot \nabla N_j ,
     * @f]
     * and the semi-discrete energy balance @f$ C \dot T = -K T + \dot Q @f$.
     * The solver adds heat (J/m) during a mechanical step with
     * add_cell_heat() (a third to each vertex of the triangle) and
     * add_face_heat() (half to each vertex of the face; both sides share
     * them), then calls advance(dt). Heat and time accumulate until the
     * time reaches Parameters::thermal_step_interval or the waiting heat
     * would raise some vertex by more than Parameters::maximum_lag (the
     * largest lag of the temperature behind the heat); then the thermal
     * step applies them:
     * 1. sources: @f$ T_i \mathrel{+}= Q_i / C_i @f$;
     * 2. conduction (Mode::conduction): forward Euler over the accumulated
     *    time, in n equal sub-steps @f$ \tau \le s \min_i C_i / K_{ii} @f$
     *    (s = Parameters::safety_factor), written in the pairwise form
     *    @f$ C_i \Delta T_i = \tau \sum_e \sum_{j \ne i} (-K^e_{ij})
     *    (T_j - T_i) @f$, which conserves @f$ \sum_i C_i T_i @f$ to
     *    round-off.
     *
     * Frictional heat Q on a face between materials 1 and 2 is split by
     * eq. 17, @f$ Q_1 / Q_2 = \sqrt{k_1 \rho_1 c_1 / (k_2 \rho_2 c_2)} @f$
     * (split_frictional_heat()).
     *
     * Internally the field stores the rise @f$ \theta = T - T_i @f$, so that
     * small increments keep their digits.
     */
    class TemperatureField
    {
    public:
      explicit TemperatureField(const Parameters &parameters);

      ~TemperatureField();

      /**
       * Build the P1 DoFHandler on @p tria (the triangulation of the
       * mechanical DoFHandler from which @p mesh was built), the lumped
       * capacities, the conduction coefficients and the flat index arrays.
       * Phase p of FlatMesh (0 binder, 1 grain) has @p density[p] and
       * @p specific_heat[p]; the conductivities come from the parameters.
       * Periodicity in x is taken from @p tria. Collective.
       */
      void
      setup(const dealii::Triangulation<2> &tria,
            const Mesh::FlatMesh           &mesh,
            const std::array<double, 2>    &density,
            const std::array<double, 2>    &specific_heat,
            const double                    initial_temperature);

      /** Heat @p q (J/m) into flat cell @p c, a third to each vertex. */
      void
      add_cell_heat(const unsigned int c, const double q)
      {
        const unsigned int *d     = &cell_dofs_T[3 * c];
        double             *heat  = heat_increment.begin();
        const double        third = q * (1. / 3.);
        heat[d[0]] += third;
        heat[d[1]] += third;
        heat[d[2]] += third;
        added_heat_local += q;
      }

      /**
       * Heat (J/m) of flat face @p k produced on its minus and plus sides
       * (already split by eq. 17): the two sides share the face's two
       * vertices, which receive half of the sum each.
       */
      void
      add_face_heat(const unsigned int k,
                    const double       q_minus,
                    const double       q_plus)
      {
        const unsigned int *d    = &face_dofs_T[2 * k];
        double             *heat = heat_increment.begin();
        const double        half = 0.5 * (q_minus + q_plus);
        heat[d[0]] += half;
        heat[d[1]] += half;
        added_heat_local += q_minus + q_plus;
      }

      /**
       * Heat @p q (J/m) at a DG node of the mechanical mesh, given by the
       * local index of its x dof in FlatMesh's numbering (a node of an owned
       * cell or of a flat face, either side), to the node's vertex. This is
       * how contact reports frictional heat (Contact::NodeHeat).
       */
      void
      add_node_heat(const unsigned int mechanical_x_dof, const double q)
      {
        add_node_heat(mechanical_x_dof, q, added_heat_local);
      }

      /**
       * add_node_heat() for each entry of @p heats, a vector of anything
       * with the members dof and heat (Contact::NodeHeat). The entries
       * ahead are prefetched: the nodes of contact are scattered over the
       * mesh, and each entry waits twice on memory otherwise.
       */
      template <typename Heats>
      void
      add_node_heats(const Heats &heats)
      {
        constexpr unsigned int ahead = 32;
        const unsigned int     n     = heats.size();
        // The running total in a register, not in the member, which the
        // compiler would load and store around every entry (it may alias
        // the increments): the same additions in the same order.
        double added = added_heat_local;
        for (unsigned int k = 0; k < n; ++k)
          {
            if (k + 2 * ahead < n)
              __builtin_prefetch(&node_to_vertex[heats[k + 2 * ahead].dof]);
            if (k + ahead < n)
              {
                const unsigned int i = node_to_vertex[heats[k + ahead].dof];
                if (i != dealii::numbers::invalid_unsigned_int)
                  __builtin_prefetch(heat_increment.begin() + i, 1);
              }
            add_node_heat(heats[k].dof, heats[k].heat, added);
          }
        added_heat_local = added;
      }

      /**
       * Account for a mechanical step of length @p dt (s); once the time
       * since the last thermal step reaches the interval, take the thermal
       * step (collective: every process calls advance() with the same
       * steps). Returns whether the temperatures changed, i.e. whether a
       * thermal step was taken; afterwards the ghost values are current.
       */
      bool
      advance(const double dt);

      /**
       * Take the thermal step now over the time and heat accumulated since
       * the last one, if any (collective).
       */
      void
      thermal_step();

      /** Mean of the three vertex temperatures per flat cell (K). */
      void
      cell_temperatures(std::vector<double> &temperature) const;

      /**
       * Heat in the field, sum_i C_i (T_i - T_initial), plus the heat added
       * since the last thermal step (J/m). Collective.
       */
      double
      total_heat() const;

      /**
       * Heat passed to add_cell_heat() and add_face_heat() on all
       * processes (J/m). Collective.
       */
      double
      added_heat() const;

      /** Add the vertex field "temperature" (K) to @p data_out. */
      void
      add_to_data_out(dealii::DataOut<2> &data_out) const;

      /** Header line of temperature_histogram.csv. */
      static std::string
      histogram_header();

      /**
       * Rows "time,phase,bin_low,bin_high,volume_fraction" of the cell
       * temperatures at @p time: per phase (binder, grain), the area
       * fraction of the phase in each bin of Parameters::histogram_bin_width
       * from the lowest to the highest cell temperature. Collective; rank 0
       * writes to @p out.
       */
      void
      write_histogram(std::ostream &out, const double time) const;

      /** Hot-spot statistics at the parameter thresholds. Collective. */
      HotSpotStatistics
      hot_spot_statistics() const;

      /**
       * The statistics as "key: value" lines of summary.txt (rank 0 writes):
       * max_temperature, then per threshold T hot_area_above_T,
       * hot_regions_above_T, largest_hot_region_above_T (SI). Collective.
       */
      void
      write_summary(std::ostream &out) const;

      /** Set T = @p f at the vertices (K). Collective. */
      void
      interpolate(const dealii::Function<2> &f);

      // ---- access ----

      const Parameters &
      parameters() const
      {
        return prm;
      }

      const dealii::DoFHandler<2> &
      get_dof_handler() const
      {
        return dof_handler;
      }

      /** T - T_initial at owned and ghost dofs (local numbering). */
      const Vector &
      temperature_rise() const
      {
        return theta;
      }

      /** Lumped C_i at owned dofs (J/(m K)); 0 at identified copies. */
      const Vector &
      heat_capacity() const
      {
        return capacity;
      }

      double
      initial_temperature() const
      {
        return T_initial;
      }

      /** Temperature (K) at local index @p i. */
      double
      temperature(const unsigned int i) const
      {
        return T_initial + theta.local_element(i);
      }

      /** 3 local indices per flat cell (periodic copies resolved). */
      const std::vector<unsigned int> &
      cell_dofs() const
      {
        return cell_dofs_T;
      }

      /** 2 local indices per flat face: node a, node b. */
      const std::vector<unsigned int> &
      face_dofs() const
      {
        return face_dofs_T;
      }

      /** Position of local index @p i (owned and ghost). */
      const dealii::Point<2> &
      support_point(const unsigned int i) const
      {
        return points[i];
      }

      /** The conduction sub-step limit s min_i C_i / K_ii (s). */
      double
      stable_time_step() const
      {
        return tau_max;
      }

      /** Number of conduction sub-steps taken so far. */
      unsigned long
      n_conduction_steps() const
      {
        return n_substeps;
      }

      /** Thermal steps taken since setup(). */
      unsigned long
      n_steps() const
      {
        return n_thermal_steps;
      }

      /** Number of vertices with their own value (global). */
      dealii::types::global_dof_index
      n_vertices() const
      {
        return n_independent;
      }

      /** Write the state that the steps change (checkpoints). */
      void
      save(Checkpoint::Writer &writer) const;

      /** Read it back into a TemperatureField set up for the same scene. */
      void
      load(Checkpoint::Reader &reader);

    private:
      /** add_node_heat() with the running total of the added heat in
       * @p added. */
      void
      add_node_heat(const unsigned int mechanical_x_dof,
                    const double       q,
                    double            &added)
      {
        const unsigned int i = node_to_vertex[mechanical_x_dof];
        if (i == dealii::numbers::invalid_unsigned_int)
          unmapped_node(mechanical_x_dof);
        heat_increment.begin()[i] += q;
        added += q;
      }

      [[noreturn]] void
      unmapped_node(const unsigned int mechanical_x_dof) const;

      void
      conduct(const double time);

      void
      update_ghosts();

      Parameters             prm;
      dealii::FE_SimplexP<2> fe;
      dealii::DoFHandler<2>  dof_handler;
      MPI_Comm               comm      = MPI_COMM_SELF;
      const Mesh::FlatMesh  *mesh      = nullptr;
      std::array<double, 2>  rho_c     = {{0, 0}};
      double                 T_initial = 300;

      Vector                    theta, heat_increment, flux, capacity;
      mutable Vector            output_temperature;
      std::vector<double>       inverse_capacity; // owned
      std::vector<unsigned int> cell_dofs_T;      // 3 per flat cell
      std::vector<double>       conduction;       // 3 per flat cell
      std::vector<unsigned int> face_dofs_T;      // 2 per flat face
      /** Vertex (local index) of each mechanical x dof (local index). */
      std::vector<unsigned int> node_to_vertex;
      /** (copy, original) local index pairs of identified periodic vertices. */
      std::vector<std::pair<unsigned int, unsigned int>> periodic_copies;
      std::vector<dealii::Point<2>>                      points;
      std::vector<dealii::types::global_dof_index>       global_indices;
      dealii::types::global_dof_index                    n_independent = 0;

      double tau_max          = 0;
      double pending_time     = 0;
      double added_heat_local = 0;
      /** added_heat_local at the last thermal step. */
      double        applied_heat_local = 0;
      unsigned long n_substeps         = 0;
      unsigned long n_thermal_steps    = 0;
    };
  } // namespace Heat
} // namespace pbx

#endif
