// The temperature field: set-up of the P1 numbering with identified periodic
// vertices, the flat per-cell arrays, sources, explicit conduction and the
// statistics for output (doc/heat.md).

#include <pbx/heat/temperature_field.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>
#include <string>

namespace pbx
{
  namespace Heat
  {
    // ---------------------------------------------------------------------
    // Parameters
    // ---------------------------------------------------------------------

    void
    Parameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Heat");
      prm.declare_entry(
        "Mode",
        "conduction",
        dealii::Patterns::Selection("off|adiabatic|conduction"),
        "off: no temperature field (the temperature stays at the initial "
        "one); adiabatic: viscous and frictional heat raise the vertex "
        "temperatures, no conduction; conduction: and heat conducts between "
        "vertices (explicit, see Thermal step interval).");
      prm.declare_entry("Binder conductivity",
                        "0.14",
                        dealii::Patterns::Double(0),
                        "Thermal conductivity k of the binder (not in the "
                        "paper; an assumption for Estane). Units: W/(m K).");
      prm.declare_entry("Grain conductivity",
                        "0.40",
                        dealii::Patterns::Double(0),
                        "Thermal conductivity k of the grains (not in the "
                        "paper; an assumption for HMX). Units: W/(m K).");
      prm.declare_entry(
        "Thermal step interval",
        "1e-8",
        dealii::Patterns::Double(0),
        "The thermal step is taken once this much time has accumulated over "
        "the mechanical steps: the heat of those steps is added, then "
        "conduction acts over that time (sub-cycled below its stable step), "
        "and the cell temperatures that set the WLF shift of the binder are "
        "refreshed. 0: after every mechanical step. Units: s.");
      prm.declare_entry(
        "Maximum lag",
        "0.25",
        dealii::Patterns::Double(0),
        "The thermal step is taken before the interval has passed as soon "
        "as the heat waiting for it would raise some vertex by more than "
        "this, which bounds how far the temperatures (and the WLF shift) lag "
        "behind the heat produced. 0: no such limit. Units: K.");
      prm.declare_entry(
        "Safety factor",
        "0.9",
        dealii::Patterns::Double(0.01, 1),
        "Fraction of the largest conduction step that keeps the explicit "
        "update a convex combination, min_i C_i / K_ii "
        "(dimensionless).");
      prm.declare_entry("Histogram bin width",
                        "10",
                        dealii::Patterns::Double(0),
                        "Width of the temperature bins of "
                        "temperature_histogram.csv. Units: K.");
      prm.declare_entry(
        "Hot spot thresholds",
        "400, 500",
        dealii::Patterns::List(dealii::Patterns::Double(0)),
        "Temperatures at which summary.txt reports the area above, the "
        "number of connected hot regions (cells connected through shared "
        "vertices) and the area of the largest one. Units: K.");
      prm.leave_subsection();
    }

    void
    Parameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Heat");
      const std::string m   = prm.get("Mode");
      mode                  = (m == "off"       ? Mode::off :
                               m == "adiabatic" ? Mode::adiabatic :
                                                  Mode::conduction);
      conductivity          = {{prm.get_double("Binder conductivity"),
                                prm.get_double("Grain conductivity")}};
      thermal_step_interval = prm.get_double("Thermal step interval");
      maximum_lag           = prm.get_double("Maximum lag");
      safety_factor         = prm.get_double("Safety factor");
      histogram_bin_width   = prm.get_double("Histogram bin width");
      hot_spot_thresholds.clear();
      const std::string thresholds = prm.get("Hot spot thresholds");
      for (const std::string &s :
           dealii::Utilities::split_string_list(thresholds))
        hot_spot_thresholds.push_back(dealii::Utilities::string_to_double(s));
      prm.leave_subsection();
      std::sort(hot_spot_thresholds.begin(), hot_spot_thresholds.end());
      AssertThrow(std::adjacent_find(hot_spot_thresholds.begin(),
                                     hot_spot_thresholds.end()) ==
                    hot_spot_thresholds.end(),
                  dealii::ExcMessage(
                    "Heat/Hot spot thresholds = " + thresholds +
                    ": a temperature given twice (each gives summary.txt "
                    "lines of its own, K)."));
      AssertThrow(histogram_bin_width > 0,
                  dealii::ExcMessage(
                    "Heat: Histogram bin width must be positive (K)."));
    }

    // ---------------------------------------------------------------------
    // Set-up
    // ---------------------------------------------------------------------

    TemperatureField::TemperatureField(const Parameters &parameters)
      : prm(parameters)
      , fe(1)
    {}

    TemperatureField::~TemperatureField()
    {
      dof_handler.clear();
    }

    void
    TemperatureField::setup(const dealii::Triangulation<2> &tria,
                            const Mesh::FlatMesh           &flat_mesh,
                            const std::array<double, 2>    &density,
                            const std::array<double, 2>    &specific_heat,
                            const double                    initial_temperature)
    {
      using dealii::types::global_dof_index;
      comm      = tria.get_communicator();
      mesh      = &flat_mesh;
      T_initial = initial_temperature;
      for (unsigned int p = 0; p < 2; ++p)
        rho_c[p] = density[p] * specific_heat[p];
      dof_handler.reinit(tria);
      dof_handler.distribute_dofs(fe);

      // Positions of all locally relevant vertices (P1: one dof each).
      const dealii::IndexSet &owned = dof_handler.locally_owned_dofs();
      dealii::IndexSet        relevant;
      dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
      std::map<global_dof_index, dealii::Point<2>> position;
      double x_min = std::numeric_limits<double>::max(), x_max = -x_min;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
          for (const unsigned int v : cell->vertex_indices())
            {
              position[cell->vertex_dof_index(v, 0)] = cell->vertex(v);
              x_min = std::min(x_min, cell->vertex(v)[0]);
              x_max = std::max(x_max, cell->vertex(v)[0]);
            }
      x_min                  = dealii::Utilities::MPI::min(x_min, comm);
      x_max                  = dealii::Utilities::MPI::max(x_max, comm);
      const double tolerance = 1e-8 * (x_max - x_min);

      // Periodic in x: identify every vertex on x = x_max with the vertex at
      // the same height on x = x_min (its "original"). The originals are
      // gathered from their owners, so the rule does not depend on the
      // partition.
      const bool periodic =
        dealii::Utilities::MPI::max(static_cast<int>(
                                      !tria.get_periodic_face_map().empty()),
                                    comm) > 0;
      std::map<global_dof_index, global_dof_index> original_of;
      if (periodic)
        {
          std::vector<double> local_left; // (y, index) pairs
          for (const auto &entry : position)
            if (owned.is_element(entry.first) &&
                std::abs(entry.second[0] - x_min) < tolerance)
              {
                local_left.push_back(entry.second[1]);
                local_left.push_back(static_cast<double>(entry.first));
              }
          std::vector<std::pair<double, global_dof_index>> left;
          for (const auto &part :
               dealii::Utilities::MPI::all_gather(comm, local_left))
            for (std::size_t i = 0; i + 1 < part.size(); i += 2)
              left.emplace_back(part[i],
                                static_cast<global_dof_index>(part[i + 1]));
          std::sort(left.begin(), left.end());
          for (const auto &entry : position)
            if (std::abs(entry.second[0] - x_max) < tolerance)
              {
                const auto it =
                  std::lower_bound(left.begin(),
                                   left.end(),
                                   std::make_pair(entry.second[1] - tolerance,
                                                  global_dof_index(0)));
                AssertThrow(it != left.end() &&
                              std::abs(it->first - entry.second[1]) < tolerance,
                            dealii::ExcMessage(
                              "Heat: a vertex on the periodic side x = L "
                              "has no partner on x = 0."));
                original_of[entry.first] = it->second;
              }
        }
      const auto resolved = [&original_of](const global_dof_index g) {
        const auto it = original_of.find(g);
        return it == original_of.end() ? g : it->second;
      };

      // Vectors: owned dofs, ghosts = relevant dofs and the originals of the
      // relevant periodic copies.
      dealii::IndexSet ghosts = relevant;
      for (const auto &entry : original_of)
        ghosts.add_index(entry.second);
      ghosts.compress();
      const auto partitioner =
        std::make_shared<dealii::Utilities::MPI::Partitioner>(owned,
                                                              ghosts,
                                                              comm);
      theta.reinit(partitioner);
      heat_increment.reinit(partitioner);
      flux.reinit(partitioner);
      capacity.reinit(partitioner);

      const unsigned int n_local =
        partitioner->locally_owned_size() + partitioner->n_ghost_indices();
      points.assign(n_local, dealii::Point<2>());
      global_indices.resize(n_local);
      for (unsigned int i = 0; i < n_local; ++i)
        {
          global_indices[i] = partitioner->local_to_global(i);
          const auto it     = position.find(global_indices[i]);
          if (it != position.end())
            points[i] = it->second;
        }
      periodic_copies.clear();
      unsigned int n_owned_copies = 0;
      for (const auto &entry : original_of)
        {
          const unsigned int copy = partitioner->global_to_local(entry.first),
                             orig = partitioner->global_to_local(entry.second);
          periodic_copies.emplace_back(copy, orig);
          // an original outside the relevant set: its position is known from
          // the copy's
          points[orig] = dealii::Point<2>(x_min, points[copy][1]);
          n_owned_copies += owned.is_element(entry.first);
        }
      n_independent =
        dof_handler.n_dofs() -
        dealii::Utilities::MPI::sum<global_dof_index>(n_owned_copies, comm);

      // Flat cells: the three vertex dofs in the order of FlatMesh's nodes.
      std::vector<dealii::DoFHandler<2>::active_cell_iterator> by_index(
        tria.n_active_cells());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
          by_index[cell->active_cell_index()] = cell;
      const unsigned int n_cells = flat_mesh.n_cells;
      cell_dofs_T.resize(3 * n_cells);
      conduction.resize(3 * n_cells);
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          const auto        &cell  = by_index[flat_mesh.cell_active_index[c]];
          const unsigned int phase = c >= flat_mesh.phase_begin[1] ? 1 : 0;
          const double       h     = std::sqrt(flat_mesh.cell_area[c]);
          for (unsigned int a = 0; a < 3; ++a)
            {
              const dealii::Point<2> X(
                flat_mesh.cell_vertices[6 * c + 2 * a],
                flat_mesh.cell_vertices[6 * c + 2 * a + 1]);
              AssertThrow(X.distance(cell->vertex(a)) < 1e-8 * h,
                          dealii::ExcMessage("Internal error: the vertex "
                                             "order of a cell differs from "
                                             "the flat mesh's."));
              cell_dofs_T[3 * c + a] = partitioner->global_to_local(
                resolved(cell->vertex_dof_index(a, 0)));
            }
          // -K_ab = -k A grad N_a . grad N_b for the pairs (0,1), (1,2),
          // (2,0).
          const auto   g  = flat_mesh.cell_gradients(c);
          const double kA = prm.conductivity[phase] * flat_mesh.cell_area[c];
          for (unsigned int a = 0; a < 3; ++a)
            {
              const unsigned int b = (a + 1) % 3;
              conduction[3 * c + a] =
                -kA * (g[2 * a] * g[2 * b] + g[2 * a + 1] * g[2 * b + 1]);
            }
        }

      // Flat faces: the dofs of node a and node b, from the minus cell.
      face_dofs_T.resize(2 * flat_mesh.n_faces);
      for (unsigned int k = 0; k < flat_mesh.n_faces; ++k)
        {
          const int c = flat_mesh.face_cells[2 * k];
          AssertThrow(c >= 0,
                      dealii::ExcMessage("Internal error: a flat face "
                                         "without its minus cell."));
          const double h = std::sqrt(flat_mesh.cell_area[c]);
          for (unsigned int pair = 0; pair < 2; ++pair)
            {
              const double *X = &flat_mesh.face_vertices[4 * k + 2 * pair];
              unsigned int  a = 3;
              for (unsigned int v = 0; v < 3; ++v)
                if (std::abs(flat_mesh.cell_vertices[6 * c + 2 * v] - X[0]) <
                      1e-8 * h &&
                    std::abs(flat_mesh.cell_vertices[6 * c + 2 * v + 1] -
                             X[1]) < 1e-8 * h)
                  a = v;
              AssertThrow(a < 3,
                          dealii::ExcMessage("Internal error: a face node "
                                             "is not a vertex of its minus "
                                             "cell."));
              face_dofs_T[2 * k + pair] = cell_dofs_T[3 * c + a];
            }
        }

      // DG nodes (x dof local index) of owned cells and flat faces to their
      // vertices.
      node_to_vertex.assign(flat_mesh.partitioner->locally_owned_size() +
                              flat_mesh.partitioner->n_ghost_indices(),
                            dealii::numbers::invalid_unsigned_int);
      for (unsigned int c = 0; c < n_cells; ++c)
        for (unsigned int a = 0; a < 3; ++a)
          node_to_vertex[flat_mesh.cell_dofs[6 * c + 2 * a]] =
            cell_dofs_T[3 * c + a];
      for (unsigned int k = 0; k < flat_mesh.n_faces; ++k)
        for (unsigned int pair = 0; pair < 2; ++pair)
          for (unsigned int side = 0; side < 2; ++side)
            node_to_vertex[flat_mesh.face_dofs[8 * k + 4 * pair + 2 * side]] =
              face_dofs_T[2 * k + pair];
      // Nodes of ghost cells (contact heat at a segment of the ghost layer),
      // where their vertex is one this process holds.
      for (unsigned int g = 0; g < flat_mesh.n_ghost_cells; ++g)
        {
          const auto &cell = by_index[flat_mesh.ghost_cell_active_index[g]];
          for (unsigned int a = 0; a < 3; ++a)
            {
              const unsigned int node =
                flat_mesh.ghost_cell_dofs[6 * g + 2 * a];
              const auto vertex = resolved(cell->vertex_dof_index(a, 0));
              if (node_to_vertex[node] ==
                    dealii::numbers::invalid_unsigned_int &&
                  partitioner->in_local_range(vertex) +
                      partitioner->is_ghost_entry(vertex) >
                    0)
                node_to_vertex[node] = partitioner->global_to_local(vertex);
            }
        }

      // Lumped capacities C_i and the conduction limit: with
      // D_i = sum_e sum_{j != i} |K^e_ij|, the update stays a convex
      // combination (for K_ij <= 0) and stable for tau <= C_i / D_i.
      capacity = 0;
      flux     = 0;
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          const unsigned int phase = c >= flat_mesh.phase_begin[1] ? 1 : 0;
          const double       third = rho_c[phase] * flat_mesh.cell_area[c] / 3.;
          const unsigned int *d    = &cell_dofs_T[3 * c];
          const double       *w    = &conduction[3 * c];
          for (unsigned int a = 0; a < 3; ++a)
            {
              capacity.local_element(d[a]) += third;
              flux.local_element(d[a]) +=
                std::abs(w[a]) + std::abs(w[(a + 2) % 3]);
            }
        }
      capacity.compress(dealii::VectorOperation::add);
      flux.compress(dealii::VectorOperation::add);
      const unsigned int n_owned = partitioner->locally_owned_size();
      inverse_capacity.assign(n_owned, 0.);
      double limit = std::numeric_limits<double>::max();
      for (unsigned int i = 0; i < n_owned; ++i)
        if (capacity.local_element(i) > 0)
          {
            inverse_capacity[i] = 1. / capacity.local_element(i);
            if (flux.local_element(i) > 0)
              limit =
                std::min(limit,
                         capacity.local_element(i) / flux.local_element(i));
          }
      tau_max = prm.safety_factor * dealii::Utilities::MPI::min(limit, comm);
      flux    = 0;

      theta              = 0;
      heat_increment     = 0;
      pending_time       = 0;
      added_heat_local   = 0;
      applied_heat_local = 0;
      n_substeps         = 0;
      n_thermal_steps    = 0;
      update_ghosts();
    }

    // ---------------------------------------------------------------------
    // Time stepping
    // ---------------------------------------------------------------------

    void
    TemperatureField::unmapped_node(const unsigned int mechanical_x_dof) const
    {
      AssertThrow(false,
                  dealii::ExcMessage(
                    "Heat: the mechanical dof " +
                    std::to_string(mechanical_x_dof) +
                    " is not an x dof of a node of an owned cell or of a "
                    "flat face; its heat has no vertex."));
      std::abort();
    }

    void
    TemperatureField::update_ghosts()
    {
      theta.update_ghost_values();
      double *t = theta.begin();
      for (const auto &copy : periodic_copies)
        t[copy.first] = t[copy.second];
    }

    bool
    TemperatureField::advance(const double dt)
    {
      pending_time += dt;
      bool due = pending_time >= prm.thermal_step_interval * (1 - 1e-12);
      if (!due && prm.maximum_lag > 0)
        {
          // The rise the waiting heat would make at each vertex, summed
          // over the processes first, so that the decision does not depend
          // on the partition.
          heat_increment.compress(dealii::VectorOperation::add);
          const double     *q    = heat_increment.begin();
          double            rise = 0;
          const std::size_t n    = inverse_capacity.size();
          for (std::size_t i = 0; i < n; ++i)
            rise = std::max(rise, q[i] * inverse_capacity[i]);
          due = dealii::Utilities::MPI::max(rise, comm) > prm.maximum_lag;
        }
      if (!due)
        return false;
      thermal_step();
      return true;
    }

    void
    TemperatureField::thermal_step()
    {
      heat_increment.compress(dealii::VectorOperation::add);
      double           *t = theta.begin(), *q = heat_increment.begin();
      const std::size_t n = inverse_capacity.size();
      for (std::size_t i = 0; i < n; ++i)
        {
          t[i] += q[i] * inverse_capacity[i];
          q[i] = 0;
        }
      applied_heat_local = added_heat_local;
      if (prm.mode == Mode::conduction && pending_time > 0)
        conduct(pending_time);
      pending_time = 0;
      ++n_thermal_steps;
      update_ghosts();
    }

    void
    TemperatureField::conduct(const double time)
    {
      const double n_steps =
        std::max(1., std::ceil(time / tau_max * (1 - 1e-12)));
      const double       tau     = time / n_steps;
      const unsigned int n_cells = mesh->n_cells;
      const std::size_t  n_owned = inverse_capacity.size();
      for (unsigned long s = 0; s < static_cast<unsigned long>(n_steps); ++s)
        {
          update_ghosts(); // the sources or the last sub-step changed T
          const double *T = theta.begin();
          double       *F = flux.begin();
          for (unsigned int c = 0; c < n_cells; ++c)
            {
              const unsigned int *d  = &cell_dofs_T[3 * c];
              const double       *w  = &conduction[3 * c];
              const double        t0 = T[d[0]], t1 = T[d[1]], t2 = T[d[2]];
              const double        q01 = w[0] * (t1 - t0);
              const double        q12 = w[1] * (t2 - t1);
              const double        q20 = w[2] * (t0 - t2);
              F[d[0]] += q01 - q20;
              F[d[1]] += q12 - q01;
              F[d[2]] += q20 - q12;
            }
          flux.compress(dealii::VectorOperation::add);
          double *t = theta.begin();
          for (std::size_t i = 0; i < n_owned; ++i)
            {
              t[i] += tau * F[i] * inverse_capacity[i];
              F[i] = 0;
            }
          ++n_substeps;
        }
    }

    // ---------------------------------------------------------------------
    // Results
    // ---------------------------------------------------------------------

    void
    TemperatureField::cell_temperatures(std::vector<double> &temperature) const
    {
      const unsigned int n_cells = mesh->n_cells;
      temperature.resize(n_cells);
      const double *t = theta.begin();
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          const unsigned int *d = &cell_dofs_T[3 * c];
          temperature[c] =
            T_initial + (t[d[0]] + t[d[1]] + t[d[2]]) * (1. / 3.);
        }
    }

    double
    TemperatureField::total_heat() const
    {
      double            sum = 0;
      const std::size_t n   = inverse_capacity.size();
      for (std::size_t i = 0; i < n; ++i)
        sum += capacity.local_element(i) * theta.local_element(i);
      return dealii::Utilities::MPI::sum(sum + (added_heat_local -
                                                applied_heat_local),
                                         comm);
    }

    double
    TemperatureField::added_heat() const
    {
      return dealii::Utilities::MPI::sum(added_heat_local, comm);
    }

    void
    TemperatureField::interpolate(const dealii::Function<2> &f)
    {
      const std::size_t n = inverse_capacity.size();
      for (std::size_t i = 0; i < n; ++i)
        theta.local_element(i) = f.value(points[i]) - T_initial;
      update_ghosts();
    }

    void
    TemperatureField::add_to_data_out(dealii::DataOut<2> &data_out) const
    {
      output_temperature.reinit(theta.get_partitioner());
      const std::size_t n = inverse_capacity.size();
      for (std::size_t i = 0; i < n; ++i)
        output_temperature.local_element(i) =
          T_initial + theta.local_element(i);
      output_temperature.update_ghost_values();
      data_out.add_data_vector(
        dof_handler,
        output_temperature,
        "temperature",
        {dealii::DataComponentInterpretation::component_is_scalar});
    }

    std::string
    TemperatureField::histogram_header()
    {
      return "time,phase,bin_low,bin_high,volume_fraction";
    }

    void
    TemperatureField::write_histogram(std::ostream &out,
                                      const double  time) const
    {
      std::vector<double> T;
      cell_temperatures(T);
      double T_min = std::numeric_limits<double>::max(), T_max = -T_min;
      for (const double x : T)
        {
          T_min = std::min(T_min, x);
          T_max = std::max(T_max, x);
        }
      T_min = dealii::Utilities::MPI::min(T_min, comm);
      T_max = dealii::Utilities::MPI::max(T_max, comm);
      if (T_min > T_max)
        return; // no cells at all
      double       width  = prm.histogram_bin_width;
      const double low    = std::floor(T_min / width) * width;
      unsigned int n_bins = 1;
      if (T_max > low)
        {
          const double ratio = (T_max - low) / width;
          if (ratio > 10000)
            width = (T_max - low) / 10000;
          n_bins = std::max(1u,
                            static_cast<unsigned int>(
                              std::ceil((T_max - low) / width * (1 - 1e-14))));
          if (low + n_bins * width <= T_max)
            ++n_bins;
        }
      // areas per phase and bin, then the phase totals
      std::vector<double> area(2 * n_bins + 2, 0.);
      for (unsigned int c = 0; c < mesh->n_cells; ++c)
        {
          const unsigned int phase = c >= mesh->phase_begin[1] ? 1 : 0;
          const unsigned int bin =
            std::min<unsigned int>(n_bins - 1,
                                   static_cast<unsigned int>(
                                     std::max(0., (T[c] - low) / width)));
          area[phase * n_bins + bin] += mesh->cell_area[c];
          area[2 * n_bins + phase] += mesh->cell_area[c];
        }
      dealii::Utilities::MPI::sum(area, comm, area);
      if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      const char *names[2] = {"binder", "grain"};
      for (unsigned int p = 0; p < 2; ++p)
        if (area[2 * n_bins + p] > 0)
          for (unsigned int b = 0; b < n_bins; ++b)
            out << time << ',' << names[p] << ',' << low + b * width << ','
                << low + (b + 1) * width << ','
                << area[p * n_bins + b] / area[2 * n_bins + p] << '\n';
    }

    HotSpotStatistics
    TemperatureField::hot_spot_statistics() const
    {
      HotSpotStatistics   result;
      std::vector<double> T;
      cell_temperatures(T);
      double max_vertex = -std::numeric_limits<double>::max(),
             max_cell   = max_vertex;
      for (std::size_t i = 0; i < inverse_capacity.size(); ++i)
        if (inverse_capacity[i] > 0)
          max_vertex = std::max(max_vertex, theta.local_element(i));
      for (const double x : T)
        max_cell = std::max(max_cell, x);
      result.max_temperature =
        T_initial + dealii::Utilities::MPI::max(max_vertex, comm);
      result.max_cell_temperature = dealii::Utilities::MPI::max(max_cell, comm);

      const auto &thresholds = prm.hot_spot_thresholds;
      for (const double threshold : thresholds)
        result.regions.push_back(HotRegions{threshold, 0., 0, 0.});
      if (thresholds.empty())
        return result;

      // Hot cells (above the lowest threshold) with their area and the
      // global indices of their vertices, gathered on rank 0.
      std::vector<double> hot;
      for (unsigned int c = 0; c < mesh->n_cells; ++c)
        if (T[c] > thresholds.front())
          {
            hot.push_back(T[c]);
            hot.push_back(mesh->cell_area[c]);
            for (unsigned int a = 0; a < 3; ++a)
              hot.push_back(
                static_cast<double>(global_indices[cell_dofs_T[3 * c + a]]));
          }
      const auto gathered = dealii::Utilities::MPI::gather(comm, hot, 0);
      std::vector<double> packed(3 * thresholds.size(), 0.);
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::vector<double> all;
          for (const auto &part : gathered)
            all.insert(all.end(), part.begin(), part.end());
          const std::size_t n_hot = all.size() / 5;
          for (unsigned int r = 0; r < thresholds.size(); ++r)
            {
              // union-find over the cells above this threshold, joined
              // through their vertices
              std::vector<std::size_t>      parent;
              std::vector<double>           cell_area;
              std::map<double, std::size_t> cell_at_vertex;
              const auto                    find = [&parent](std::size_t i) {
                while (parent[i] != i)
                  i = parent[i] = parent[parent[i]];
                return i;
              };
              for (std::size_t h = 0; h < n_hot; ++h)
                if (all[5 * h] > thresholds[r])
                  {
                    const std::size_t self = parent.size();
                    parent.push_back(self);
                    cell_area.push_back(all[5 * h + 1]);
                    for (unsigned int a = 0; a < 3; ++a)
                      {
                        const auto it =
                          cell_at_vertex.emplace(all[5 * h + 2 + a], self);
                        if (!it.second)
                          {
                            const std::size_t i = find(it.first->second),
                                              j = find(self);
                            if (i != j)
                              parent[std::max(i, j)] = std::min(i, j);
                          }
                      }
                  }
              std::map<std::size_t, double> region_area;
              double                        total = 0;
              for (std::size_t i = 0; i < parent.size(); ++i)
                {
                  region_area[find(i)] += cell_area[i];
                  total += cell_area[i];
                }
              double largest = 0;
              for (const auto &region : region_area)
                largest = std::max(largest, region.second);
              packed[3 * r]     = total;
              packed[3 * r + 1] = region_area.size();
              packed[3 * r + 2] = largest;
            }
        }
      MPI_Bcast(packed.data(), packed.size(), MPI_DOUBLE, 0, comm);
      for (unsigned int r = 0; r < thresholds.size(); ++r)
        {
          result.regions[r].area = packed[3 * r];
          result.regions[r].n_regions =
            static_cast<unsigned int>(packed[3 * r + 1]);
          result.regions[r].largest_region = packed[3 * r + 2];
        }
      return result;
    }

    void
    TemperatureField::write_summary(std::ostream &out) const
    {
      const HotSpotStatistics s = hot_spot_statistics();
      if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      out << "max_temperature: " << s.max_temperature << "\n"
          << "max_cell_temperature: " << s.max_cell_temperature << "\n"
          << "thermal_steps: " << n_thermal_steps << "\n";
      for (const HotRegions &r : s.regions)
        {
          const std::string t = dealii::Utilities::to_string(r.threshold) + "K";
          out << "hot_area_above_" << t << ": " << r.area << "\n"
              << "hot_regions_above_" << t << ": " << r.n_regions << "\n"
              << "largest_hot_region_above_" << t << ": " << r.largest_region
              << "\n";
        }
    }

    void
    TemperatureField::save(Checkpoint::Writer &writer) const
    {
      writer.put_local_elements(theta);
      writer.put_local_elements(heat_increment);
      writer.put_local_elements(flux);
      writer.put(tau_max);
      writer.put(pending_time);
      writer.put(added_heat_local);
      writer.put(applied_heat_local);
      writer.put(n_substeps);
      writer.put(n_thermal_steps);
    }

    void
    TemperatureField::load(Checkpoint::Reader &reader)
    {
      reader.get_local_elements(theta);
      reader.get_local_elements(heat_increment);
      reader.get_local_elements(flux);
      reader.get(tau_max);
      reader.get(pending_time);
      reader.get(added_heat_local);
      reader.get(applied_heat_local);
      reader.get(n_substeps);
      reader.get(n_thermal_steps);
    }
  } // namespace Heat
} // namespace pbx
