#include <pbx/base/lanes.h>
#include <pbx/cohesive/face_frame.h>
#include <pbx/contact/contact_surfaces.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <boost/geometry/algorithms/intersects.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/geometry/strategies/strategies.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <type_traits>

namespace pbx
{
  namespace Contact
  {
    namespace bg  = boost::geometry;
    namespace bgi = boost::geometry::index;
    using Point   = bg::model::point<double, 2, bg::cs::cartesian>;
    using Box     = bg::model::box<Point>;

    struct ContactSurfaces::SearchTrees
    {
      using SegmentValue = std::pair<Box, unsigned int>;
      using SlaveValue   = std::pair<Point, unsigned int>;
      bgi::rtree<SegmentValue, bgi::quadratic<16>> segments;
      bgi::rtree<SlaveValue, bgi::quadratic<16>>   slaves;
      /** The values in the trees in the order they went in: bulk-loaded
       * at the last rebuild (the first n_bulk_segments and n_bulk_slaves),
       * then inserted one by one. A checkpoint rebuilds the same trees
       * from them, so the queries return their hits in the same order. */
      std::vector<SegmentValue> segment_log;
      std::vector<SlaveValue>   slave_log;
      std::size_t               n_bulk_segments = 0, n_bulk_slaves = 0;

      void
      insert(const SegmentValue &value)
      {
        segments.insert(value);
        segment_log.push_back(value);
      }

      void
      insert(const SlaveValue &value)
      {
        slaves.insert(value);
        slave_log.push_back(value);
      }

      /** The trees of the logs. */
      void
      build_from_logs()
      {
        segments = decltype(segments)(segment_log.begin(),
                                      segment_log.begin() + n_bulk_segments);
        for (std::size_t i = n_bulk_segments; i < segment_log.size(); ++i)
          segments.insert(segment_log[i]);
        slaves = decltype(slaves)(slave_log.begin(),
                                  slave_log.begin() + n_bulk_slaves);
        for (std::size_t i = n_bulk_slaves; i < slave_log.size(); ++i)
          slaves.insert(slave_log[i]);
      }
      std::vector<SegmentValue> segment_hits;
      std::vector<SlaveValue>   slave_hits;
    };

    namespace
    {
      constexpr unsigned char failed_flag   = 1;
      constexpr unsigned char released_flag = 2;
      /** A face of the ghost layer: its pairs are another process's. */
      constexpr unsigned char ghost_flag = 4;


      /** Tolerance on the segment parameter xi of a node-to-segment
       * contact. */
      constexpr double xi_tolerance = 1e-3;

      /** Slaves ahead whose candidate list and position the node-to-segment
       * loop asks the cache for. */
      constexpr unsigned int slave_prefetch_distance = 4;

      /** Box of the current segment, shifted by @p dx and inflated by @p r. */
      Box
      segment_box(const double x1,
                  const double y1,
                  const double x2,
                  const double y2,
                  const double dx,
                  const double r)
      {
        return Box(Point(std::min(x1, x2) + dx - r, std::min(y1, y2) - r),
                   Point(std::max(x1, x2) + dx + r, std::max(y1, y2) + r));
      }

      /**
       * Twice the signed areas of the triangles that (xs, ys) makes with
       * the sides 1-2, 2-3 and 3-1 of the counter-clockwise triangle
       * (x1, y1), (x2, y2), (x3, y3): all three positive for a point inside.
       * For doubles and for Lanes (the same operations in both).
       */
      template <typename T>
      inline void
      side_areas(const T &x1,
                 const T &y1,
                 const T &x2,
                 const T &y2,
                 const T &x3,
                 const T &y3,
                 const T &xs,
                 const T &ys,
                 T       &c1,
                 T       &c2,
                 T       &c3)
      {
        c1 = (x2 - x1) * (ys - y1) - (y2 - y1) * (xs - x1);
        c2 = (x3 - x2) * (ys - y2) - (y3 - y2) * (xs - x2);
        c3 = (x1 - x3) * (ys - y3) - (y1 - y3) * (xs - x3);
      }
    } // namespace


    ContactSurfaces::ContactSurfaces(const ContactLaws   &laws,
                                     const MeshView      &mesh,
                                     const HeatPartition &heat_partition)
      : laws(laws)
      , mesh(mesh)
      , partition(heat_partition)
      , margin(laws.search_margin * mesh.element_size)
    {
      AssertThrow(mesh.element_size > 0 && mesh.side_length > 0,
                  dealii::ExcMessage("Contact: the mesh view needs the "
                                     "element size and the side length."));
      for (unsigned int g = 0; g < mesh.n_ghost_faces; ++g)
        ghost_of_key[mesh.ghost_face_key[g]] = g;
    }

    ContactSurfaces::~ContactSurfaces() = default;


    void
    ContactSurfaces::find_cells_of_dofs()
    {
      cell_of_dof.clear();
      for (unsigned int c = 0; c < mesh.n_cells + mesh.n_ghost_cells; ++c)
        {
          const unsigned int *d =
            c < mesh.n_cells ? &mesh.cell_dofs[6 * c] :
                               &mesh.ghost_cell_dofs[6 * (c - mesh.n_cells)];
          for (unsigned int i = 0; i < 6; ++i)
            {
              if (d[i] >= cell_of_dof.size())
                cell_of_dof.resize(d[i] + 1, invalid);
              cell_of_dof[d[i]] = c;
            }
        }
    }

    unsigned int
    ContactSurfaces::add_segment(const std::array<unsigned int, 4> &dofs,
                                 const std::array<double, 4>       &X,
                                 const unsigned char                phase)
    {
      for (const unsigned int dof : dofs)
        slot_of(dof);
      if (cell_of_dof.empty())
        find_cells_of_dofs();
      // The third node of the segment's cell (none for a mesh view without
      // cells).
      const unsigned int c =
        dofs[0] < cell_of_dof.size() ? cell_of_dof[dofs[0]] : invalid;
      if (c == invalid)
        {
          segments.push_back({dofs, X, phase, {{invalid, invalid}}, {{0, 0}}});
          return segments.size() - 1;
        }
      const bool          ghost = c >= mesh.n_cells;
      const unsigned int *d     = ghost ?
                                    &mesh.ghost_cell_dofs[6 * (c - mesh.n_cells)] :
                                    &mesh.cell_dofs[6 * c];
      const double       *V     = ghost ?
                                    &mesh.ghost_cell_vertices[6 * (c - mesh.n_cells)] :
                                    &mesh.cell_vertices[6 * c];
      unsigned int        apex  = 0;
      while (apex < 3 && (d[2 * apex] == dofs[0] || d[2 * apex] == dofs[2]))
        ++apex;
      AssertThrow(apex < 3, dealii::ExcInternalError());
      // the apex in the segment's image (a periodic face's plus side is in
      // its minus side's)
      double apex_x = V[2 * apex];
      if (mesh.periodic)
        {
          const double L = mesh.side_length;
          if (apex_x - X[0] > L / 2)
            apex_x -= L;
          else if (apex_x - X[0] < -L / 2)
            apex_x += L;
        }
      segments.push_back({dofs,
                          X,
                          phase,
                          {{d[2 * apex], d[2 * apex + 1]}},
                          {{apex_x, V[2 * apex + 1]}}});
      return segments.size() - 1;
    }

    void
    ContactSurfaces::add_slave(const unsigned int segment,
                               const unsigned int node,
                               const unsigned int pair)
    {
      const Segment &m = segments[segment];
      Slave          s;
      s.dofs    = {{m.dofs[2 * node], m.dofs[2 * node + 1]}};
      s.X       = {{m.X[2 * node], m.X[2 * node + 1]}};
      s.segment = segment;
      s.pair    = pair;
      s.phase   = m.phase;
      // A node on two contact sides of its cell is one contact point: the
      // second entry is its twin and stays silent while the first is in
      // contact.
      const auto first = slave_of_dof.find(s.dofs[0]);
      if (first == slave_of_dof.end())
        slave_of_dof[s.dofs[0]] = slaves.size();
      else
        {
          s.twin                     = first->second;
          slaves[first->second].twin = slaves.size();
        }
      slaves.push_back(s);
      candidates.emplace_back();
      live_slaves_stale = true;
    }

    void
    ContactSurfaces::register_face(const unsigned int k)
    {
      // Faces n_faces + g are the ghost layer's face g.
      const bool         is_ghost = k >= mesh.n_faces;
      const unsigned int g        = k - mesh.n_faces;
      AssertIndexRange(k, mesh.n_faces + mesh.n_ghost_faces);
      const unsigned int r = pair_weight.size();
      face_index[k]        = r;
      pair_face.push_back(k);
      const unsigned int *d =
        is_ghost ? &mesh.ghost_face_dofs[8 * g] : &mesh.face_dofs[8 * k];
      const double *tangent =
        is_ghost ? &mesh.ghost_face_tangent[2 * g] : &mesh.face_tangent[2 * k];
      pair_dofs.insert(pair_dofs.end(), d, d + 8);
      pair_tangent.push_back(tangent[0]);
      pair_tangent.push_back(tangent[1]);
      const double w =
        is_ghost ? mesh.ghost_face_weight[g] : mesh.face_weight[k];
      pair_weight.push_back(w);
      const unsigned char type =
        is_ghost ? mesh.ghost_face_type[g] : mesh.face_type[k];
      pair_type.push_back(type);

      unsigned char phase_minus, phase_plus;
      if (is_ghost)
        {
          phase_minus = mesh.ghost_face_phases[2 * g];
          phase_plus  = mesh.ghost_face_phases[2 * g + 1];
        }
      else
        {
          const int cm = mesh.face_cells[2 * k],
                    cp = mesh.face_cells[2 * k + 1];
          phase_minus =
            cm >= 0 ? (static_cast<unsigned int>(cm) >= mesh.first_grain_cell) :
                      (type == Cohesive::grain);
          if (cp >= 0)
            phase_plus = static_cast<unsigned int>(cp) >= mesh.first_grain_cell;
          else if (type == Cohesive::interface)
            phase_plus = 1 - phase_minus;
          else
            phase_plus = phase_minus;
        }
      pair_phase.push_back(phase_minus);
      pair_phase.push_back(phase_plus);
      pair_flags.push_back(is_ghost ? ghost_flag : 0);
      pair_flags.push_back(is_ghost ? ghost_flag : 0);

      // Minus side from b to a, plus side from a to b: the right normal of
      // each is the outward normal of its cell.
      const double *X = is_ghost ? &mesh.ghost_face_vertices[4 * g] :
                                   &mesh.face_vertices[4 * k];
      pair_segment_base.push_back(segments.size());
      const unsigned int minus = add_segment({{d[4], d[5], d[0], d[1]}},
                                             {{X[2], X[3], X[0], X[1]}},
                                             phase_minus);
      const unsigned int plus  = add_segment({{d[2], d[3], d[6], d[7]}},
                                            {{X[0], X[1], X[2], X[3]}},
                                            phase_plus);
      for (unsigned int i = 0; i < 8; ++i)
        pair_slots.push_back(touched_slot[d[i]]);
      // Slaves a-, b-, a+, b+.
      pair_slave_base.push_back(slaves.size());
      add_slave(minus, 1, 2 * r);
      add_slave(minus, 0, 2 * r + 1);
      add_slave(plus, 0, 2 * r);
      add_slave(plus, 1, 2 * r + 1);
    }

    void
    ContactSurfaces::add_free_sides()
    {
      free_sides_added = true;
      if (mesh.periodic)
        return;
      const double L   = mesh.side_length;
      const double tol = 1e-6 * mesh.element_size;
      // Owned cells, then ghost cells (their sides are segments for the
      // nodes of this process; their own nodes are their owner's slaves).
      for (unsigned int c = 0; c < mesh.n_cells + mesh.n_ghost_cells; ++c)
        {
          const bool          is_ghost = c >= mesh.n_cells;
          const unsigned int  g        = c - mesh.n_cells;
          const double       *X = is_ghost ? &mesh.ghost_cell_vertices[6 * g] :
                                             &mesh.cell_vertices[6 * c];
          const unsigned int *d =
            is_ghost ? &mesh.ghost_cell_dofs[6 * g] : &mesh.cell_dofs[6 * c];
          const unsigned char phase =
            is_ghost ? mesh.ghost_cell_phase[g] : c >= mesh.first_grain_cell;
          for (unsigned int i = 0; i < 3; ++i)
            {
              const unsigned int j = (i + 1) % 3;
              const bool         left =
                std::abs(X[2 * i]) < tol && std::abs(X[2 * j]) < tol;
              const bool right =
                std::abs(X[2 * i] - L) < tol && std::abs(X[2 * j] - L) < tol;
              if (!left && !right)
                continue;
              // Counter-clockwise cells: the right normal of i -> j points out.
              const unsigned int m =
                add_segment({{d[2 * i], d[2 * i + 1], d[2 * j], d[2 * j + 1]}},
                            {{X[2 * i], X[2 * i + 1], X[2 * j], X[2 * j + 1]}},
                            phase);
              add_slave(m, 0, invalid);
              add_slave(m, 1, invalid);
            }
        }
    }

    void
    ContactSurfaces::track(const unsigned int dof_x,
                           const unsigned int dof_y,
                           const double      *u)
    {
      if (tracked_index.find(dof_x) != tracked_index.end())
        return;
      tracked_index[dof_x] = tracked_dofs.size() / 2;
      tracked_dofs.push_back(dof_x);
      tracked_dofs.push_back(dof_y);
      tracked_reference.push_back(u[dof_x]);
      tracked_reference.push_back(u[dof_y]);
    }

    double
    ContactSurfaces::max_motion(const double *u) const
    {
      double max2 = 0;
      for (unsigned int i = 0; i < tracked_dofs.size(); i += 2)
        {
          const double dx = u[tracked_dofs[i]] - tracked_reference[i];
          const double dy = u[tracked_dofs[i + 1]] - tracked_reference[i + 1];
          max2            = std::max(max2, dx * dx + dy * dy);
        }
      return std::sqrt(max2);
    }

    void
    ContactSurfaces::find_candidates_of_slave(const unsigned int s,
                                              const double      *u,
                                              const double       inflate)
    {
      const Slave &v = slaves[s];
      const double x = v.X[0] + u[v.dofs[0]], y = v.X[1] + u[v.dofs[1]];
      const double L = mesh.side_length;
      for (const double image : {0., L, -L})
        {
          if (image != 0. && !mesh.periodic)
            break;
          const Box query(Point(x + image - inflate, y - inflate),
                          Point(x + image + inflate, y + inflate));
          trees->segment_hits.clear();
          trees->segments.query(bgi::intersects(query),
                                std::back_inserter(trees->segment_hits));
          for (const auto &hit : trees->segment_hits)
            {
              const Segment &m = segments[hit.second];
              if (m.dofs[0] == v.dofs[0] || m.dofs[2] == v.dofs[0])
                continue;
              candidates[s].push_back(hit.second, -image);
            }
        }
    }

    void
    ContactSurfaces::find_slaves_of_segment(const unsigned int k,
                                            const double      *u,
                                            const double       inflate)
    {
      const Segment &m  = segments[k];
      const double   x1 = m.X[0] + u[m.dofs[0]], y1 = m.X[1] + u[m.dofs[1]];
      const double   x2 = m.X[2] + u[m.dofs[2]], y2 = m.X[3] + u[m.dofs[3]];
      const double   L = mesh.side_length;
      for (const double image : {0., L, -L})
        {
          if (image != 0. && !mesh.periodic)
            break;
          trees->slave_hits.clear();
          trees->slaves.query(bgi::intersects(
                                segment_box(x1, y1, x2, y2, image, inflate)),
                              std::back_inserter(trees->slave_hits));
          for (const auto &hit : trees->slave_hits)
            {
              const Slave &v = slaves[hit.second];
              if (m.dofs[0] == v.dofs[0] || m.dofs[2] == v.dofs[0])
                continue;
              candidates[hit.second].push_back(k, image);
            }
        }
    }

    void
    ContactSurfaces::rebuild_search(const double *u)
    {
      if (!trees)
        trees = std::make_unique<SearchTrees>();
      ++n_rebuilds;
      for (unsigned int i = 0; i < tracked_dofs.size(); ++i)
        tracked_reference[i] = u[tracked_dofs[i]];
      auto &seg = trees->segment_log;
      seg.clear();
      seg.reserve(segments.size());
      for (unsigned int k = 0; k < segments.size(); ++k)
        {
          const Segment &m = segments[k];
          seg.emplace_back(segment_box(m.X[0] + u[m.dofs[0]],
                                       m.X[1] + u[m.dofs[1]],
                                       m.X[2] + u[m.dofs[2]],
                                       m.X[3] + u[m.dofs[3]],
                                       0.,
                                       margin),
                           k);
        }
      trees->segments = decltype(trees->segments)(seg.begin(), seg.end());
      trees->n_bulk_segments = seg.size();
      auto &sl               = trees->slave_log;
      sl.clear();
      sl.reserve(slaves.size());
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          const Slave &v = slaves[s];
          sl.emplace_back(Point(v.X[0] + u[v.dofs[0]], v.X[1] + u[v.dofs[1]]),
                          s);
        }
      trees->slaves        = decltype(trees->slaves)(sl.begin(), sl.end());
      trees->n_bulk_slaves = sl.size();
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          candidates[s].clear();
          find_candidates_of_slave(s, u, 0.);
        }
    }

    void
    ContactSurfaces::register_pending(const double *u)
    {
      if (pending.empty() && pending_damaged.empty())
        return;
      const unsigned int first_segment = segments.size();
      const unsigned int first_slave   = slaves.size();
      if (!free_sides_added)
        add_free_sides();
      for (const unsigned int entry : pending)
        {
          const unsigned int k  = entry / 2;
          auto               it = face_index.find(k);
          if (it == face_index.end())
            {
              register_face(k);
              it = face_index.find(k);
            }
          pair_flags[2 * it->second + entry % 2] |= failed_flag;
        }
      pending.clear();
      for (const unsigned int k : pending_damaged)
        if (face_index.find(k) == face_index.end())
          register_face(k);
      pending_damaged.clear();
      if (segments.size() == first_segment)
        return;
      {
        // New faces merge into the dof order of the pair constraints.
        const unsigned int n_old = pair_order.size();
        for (unsigned int r = n_old; r < pair_weight.size(); ++r)
          pair_order.push_back(r);
        const auto by_dof = [this](const unsigned int a, const unsigned int b) {
          return pair_dofs[8 * a] < pair_dofs[8 * b];
        };
        std::sort(pair_order.begin() + n_old, pair_order.end(), by_dof);
        std::inplace_merge(pair_order.begin(),
                           pair_order.begin() + n_old,
                           pair_order.end(),
                           by_dof);
      }

      if (!trees)
        {
          for (unsigned int k = first_segment; k < segments.size(); ++k)
            for (unsigned int i = 0; i < 4; i += 2)
              track(segments[k].dofs[i], segments[k].dofs[i + 1], u);
          rebuild_search(u);
          return;
        }

      // Incremental: the trees hold positions up to delta old, so widen the
      // queries by 2 delta (see the class documentation).
      const double delta = max_motion(u);
      for (unsigned int k = first_segment; k < segments.size(); ++k)
        {
          const Segment &m = segments[k];
          trees->insert(std::make_pair(segment_box(m.X[0] + u[m.dofs[0]],
                                                   m.X[1] + u[m.dofs[1]],
                                                   m.X[2] + u[m.dofs[2]],
                                                   m.X[3] + u[m.dofs[3]],
                                                   0.,
                                                   margin),
                                       k));
          find_slaves_of_segment(k, u, margin + 2 * delta);
        }
      for (unsigned int s = first_slave; s < slaves.size(); ++s)
        {
          find_candidates_of_slave(s, u, 2 * delta);
          const Slave &v = slaves[s];
          trees->insert(
            std::make_pair(Point(v.X[0] + u[v.dofs[0]], v.X[1] + u[v.dofs[1]]),
                           s));
        }
      for (unsigned int k = first_segment; k < segments.size(); ++k)
        for (unsigned int i = 0; i < 4; i += 2)
          track(segments[k].dofs[i], segments[k].dofs[i + 1], u);
    }

    // ---------------------------------------------------------------------
    // Constraints of the step
    // ---------------------------------------------------------------------

    template <unsigned int N>
    void
    ContactSurfaces::finish_constraint(Row<N>          &c,
                                       Record          &record,
                                       const StepState &state,
                                       const double     held,
                                       const double     friction_floor)
    {
      const double *v     = slot_velocity.data();
      const double *v_old = slot_old_velocity.data();
      const double  tx = c.tx(), ty = c.ty();
      double        wn_before = 0, wt_before = 0, wn_old = 0, wt_old = 0;
      for (unsigned int i = 0; i < N; ++i)
        {
          const unsigned int kx = c.node[i][0], ky = c.node[i][1];
          const double       vx = v[kx], vy = v[ky];
          const double       ox = v_old[kx], oy = v_old[ky];
          const double       w = c.weight(i);
          wn_before += w * (c.nx * vx + c.ny * vy);
          wt_before += w * (tx * vx + ty * vy);
          wn_old += w * (c.nx * ox + c.ny * oy);
          wt_old += w * (tx * ox + ty * oy);
          // k of the diagonals: the constraints at the node
          const double one = w != 0. ? 1. : 0.;
          slot_count[kx] += one;
          slot_count[ky] += one;
        }
      record.wn_before = wn_before;
      record.wt_before = wt_before;
      record.wn_old    = wn_old;
      record.wt_old    = wt_old;
      c.jn = c.jt      = 0;
      c.friction_floor = friction_floor;
      if (friction_floor > 0)
        {
          // the tangential velocity this row can stop: the sweeps' scale
          // when no constraint approaches
          sliding = std::max(sliding, std::abs(wt_before));
        }
      // g(u* + dt dv) = g* + dt B.dv >= held
      c.required = wn_before + (held - record.gap) / state.time_step;
      approach   = std::max(approach, c.required - wn_before);
    }

    void
    ContactSurfaces::gather_slots(const StepState &state)
    {
      const double      *u    = state.displacement->begin();
      const double      *v    = state.velocity->begin();
      const double      *f    = state.force->begin();
      const double      *minv = state.inverse_mass->begin();
      const double       dt   = state.time_step;
      const unsigned int n    = touched.size();
      for (unsigned int k = slot_inverse_mass.size(); k < n; ++k)
        {
          slot_inverse_mass.push_back(minv[touched[k]]);
          if (slot_inverse_mass[k] == 0.)
            prescribed_slots.push_back(k);
        }
      classify_slots(*state.velocity);
      slot_velocity.resize(n);
      slot_position.resize(n);
      slot_old_velocity.resize(n);
      slot_count.assign(n, 0.);
      slot_impulse.resize(n, 0.); // zero: apply_impulses() leaves it so
      if (heat_wanted)
        slot_heat.resize(n, 0.);
      for (unsigned int k = 0; k < n; ++k)
        {
          const unsigned int d = touched[k];
          slot_velocity[k]     = v[d];
          slot_position[k]     = u[d];
          // v^{n-1/2,+} = v^{n+1/2,-} - dt M^-1 f^n
          slot_old_velocity[k] = v[d] - dt * f[d] * slot_inverse_mass[k];
        }
    }

    void
    ContactSurfaces::classify_slots(const Vector &vector)
    {
      const std::size_t n_owned = vector.locally_owned_size();
      if (exported_dof.size() != n_owned)
        {
          exported_dof.assign(n_owned, 0);
          for (const auto &range : vector.get_partitioner()->import_indices())
            for (unsigned int i = range.first; i < range.second; ++i)
              exported_dof[i] = 1;
        }
      for (; classified_slots < touched.size(); ++classified_slots)
        {
          const unsigned int d = touched[classified_slots];
          if (d >= n_owned)
            ghost_slots.push_back(classified_slots);
          else if (exported_dof[d] != 0)
            shared_slots.push_back(classified_slots);
        }
    }

    void
    ContactSurfaces::collect_pair_constraints(const StepState &state)
    {
      // The positions and velocities of the slots: the same values as the
      // vectors', in compact arrays.
      const double *u       = slot_position.data();
      const double *v       = slot_velocity.data();
      const double  dt      = state.time_step;
      const double  release = laws.release_slip;
      for (const unsigned int r : pair_order)
        {
          unsigned char *flags = &pair_flags[2 * r];
          if (!((flags[0] | flags[1]) & failed_flag) ||
              ((flags[0] & released_flag) && (flags[1] & released_flag)))
            continue;
          const unsigned int *d = &pair_slots[8 * r];
          // A face whose two sides have turned by more than a right angle
          // against each other (a turned-over face, or a failed one that
          // folded back later) has no normal its pairs could be held along:
          // its failed nodes continue as slaves of the partner side, for
          // good.
          if (Cohesive::FaceFrame::sides_turned_over(u,
                                                     d,
                                                     &pair_tangent[2 * r]))
            {
              for (unsigned int pair = 0; pair < 2; ++pair)
                if ((flags[pair] & failed_flag) &&
                    !(flags[pair] & released_flag))
                  {
                    flags[pair] |= released_flag;
                    live_slaves_stale = true;
                    ++vertex_releases;
                    if (!(flags[pair] & ghost_flag))
                      releases.emplace_back(pair_face[r], pair);
                  }
              continue;
            }
          // The face at the predicted positions.
          const Cohesive::FaceFrame frame(u, d, &pair_tangent[2 * r]);
          const double              length = 2 * pair_weight[r];
          const unsigned int        type   = pair_type[r];
          for (unsigned int pair = 0; pair < 2; ++pair)
            {
              if (!(flags[pair] & failed_flag) || (flags[pair] & released_flag))
                continue;
              double dn, dt_;
              frame.separation(u, d, pair, dn, dt_);
              if (dn * dn + dt_ * dt_ > release * release * length * length ||
                  frame.inv_length * length > 2.)
                {
                  // Large sliding or opening, or a face whose mid-surface
                  // has shrunk to half its length: the two nodes continue as
                  // slaves of the partner side, for good.
                  flags[pair] |= released_flag;
                  live_slaves_stale = true;
                  ++vertex_releases;
                  if (!(flags[pair] & ghost_flag))
                    releases.emplace_back(pair_face[r], pair);
                  continue;
                }
              if (flags[pair] & ghost_flag)
                continue; // the pair is its face's process's
              if (dn >= 0.)
                continue; // open: nothing to hold
              // The separation at the start of the step (u^n = u* - dt
              // v^{n+1/2}) along the same n, so that g* - g^n = dt B.v: a
              // penetration the pair starts the step with (it failed in
              // compression) is held, not pushed out.
              double wn = 0;
              for (unsigned int side = 0; side < 2; ++side)
                {
                  const unsigned int *e = d + 4 * pair + 2 * side;
                  wn += (side == 0 ? -1. : 1.) *
                        (frame.nx * v[e[0]] + frame.ny * v[e[1]]);
                }
              const double dn_old = dn - dt * wn;
              const double held   = std::min(0., dn_old);
              // The impulse of the compression penalty over the step
              // (set_pair_penalty()) bounds the friction too, whether or not
              // the pair approaches.
              const double mu = laws.friction_coefficient(type);
              const double friction_floor =
                -mu * dt * pair_weight[r] * pair_penalty[type] * held;
              if (dn >= held && !(friction_floor > 0))
                continue;
              // Gap gradient: -n on the minus node and +n on the plus node,
              // with n held fixed. (Differentiating n too would couple the
              // two pairs of the face through the turn of its mid-surface:
              // the corrector then turns the face to open one pair, which
              // the bulk undoes every step.)
              Row<2> &c      = pair_rows.emplace_back();
              Record &record = pair_records.emplace_back();
              for (unsigned int side = 0; side < 2; ++side)
                {
                  const unsigned int node = 2 * pair + side; // minus, plus
                  c.node[side][0]         = d[2 * node];
                  c.node[side][1]         = d[2 * node + 1];
                }
              c.nx            = frame.nx;
              c.ny            = frame.ny;
              c.mu            = mu;
              record.gap      = dn;
              record.type     = type;
              record.phase[0] = pair_phase[2 * r];
              record.phase[1] = pair_phase[2 * r + 1];
              finish_constraint(c, record, state, held, friction_floor);
              ++n_closed_pairs;
            }
        }
    }

    void
    ContactSurfaces::collect_slave_constraints(const StepState &state)
    {
      const double *u        = state.displacement->begin();
      const auto    position = [u](const unsigned int dof, const double X) {
        return X + u[dof];
      };
      // A slave is computed by the process that owns it.
      const std::size_t n_owned = state.displacement->locally_owned_size();
      // The current ends of every segment, once per step: a segment is a
      // candidate of many slaves, and reading its dofs and then u for each
      // of them was where the loop waited.
      const unsigned int n_segments = segments.size();
      segment_ends.resize(4 * n_segments);
      for (unsigned int k = 0; k < n_segments; ++k)
        {
          const Segment &m = segments[k];
          for (unsigned int i = 0; i < 4; ++i)
            segment_ends[4 * k + i] = position(m.dofs[i], m.X[i]);
        }
      const double *ends = segment_ends.data();
      segment_apex.resize(2 * n_segments);
      for (unsigned int k = 0; k < n_segments; ++k)
        {
          const Segment &m = segments[k];
          for (unsigned int i = 0; i < 2; ++i)
            segment_apex[2 * k + i] =
              m.apex_dofs[0] == invalid ?
                std::numeric_limits<double>::quiet_NaN() :
                position(m.apex_dofs[i], m.apex_X[i]);
        }
      const double *apex = segment_apex.data();
      // A slave can touch when its process owns it and it has no node pair
      // or its pair has been released, which is for good.
      if (live_slaves_stale)
        {
          live_slaves.clear();
          for (unsigned int s = 0; s < slaves.size(); ++s)
            if (slaves[s].dofs[0] < n_owned && live(slaves[s]))
              live_slaves.push_back(s);
          live_slaves_stale = false;
        }
      const unsigned int n_live = live_slaves.size();
      for (unsigned int i = 0; i < n_live; ++i)
        {
          // Each slave's candidates are allocations of their own, and late
          // in a run, with most pairs released, the loads of each list (29
          // entries on average, 6 cache lines) and of the slave's position
          // were where the loop waited: all of them are prefetched four
          // slaves ahead, and the slave's entry and the ends of its lists
          // four times as far ahead, so that the first prefetch finds them.
          if (i + 4 * slave_prefetch_distance < n_live)
            {
              const unsigned int far =
                live_slaves[i + 4 * slave_prefetch_distance];
              const char *list =
                reinterpret_cast<const char *>(&candidates[far]);
              const char *slave = reinterpret_cast<const char *>(&slaves[far]);
              __builtin_prefetch(list);
              __builtin_prefetch(list + sizeof(Candidates) - 1);
              __builtin_prefetch(slave);
              __builtin_prefetch(slave + sizeof(Slave) - 1);
            }
          if (i + slave_prefetch_distance < n_live)
            {
              const unsigned int ahead =
                live_slaves[i + slave_prefetch_distance];
              const Candidates  &next = candidates[ahead];
              const unsigned int n    = next.size();
              for (unsigned int j = 0; j < n; j += 8)
                __builtin_prefetch(next.shift.data() + j);
              for (unsigned int j = 0; j < n; j += 16)
                __builtin_prefetch(next.segment.data() + j);
              if (n > 0)
                {
                  __builtin_prefetch(next.shift.data() + n - 1);
                  __builtin_prefetch(next.segment.data() + n - 1);
                }
              __builtin_prefetch(u + slaves[ahead].dofs[0]);
              // (the twin's entry tells whether the slave is in contact
              // through it)
              if (slaves[ahead].twin < ahead)
                __builtin_prefetch(&slaves[slaves[ahead].twin].master);
            }
          const unsigned int s  = live_slaves[i];
          Slave             &sl = slaves[s];
          // (The slaves not in the list keep master = invalid.)
          if (sl.twin < s && slaves[sl.twin].master != invalid)
            {
              sl.master = invalid;
              continue; // in contact through its twin
            }
          ++n_active_slaves;
          const double xs = position(sl.dofs[0], sl.X[0]);
          const double ys = position(sl.dofs[1], sl.X[1]);
          // Outward normal of the slave's own side (unnormalized).
          const double *own = &ends[4 * sl.segment];
          const double  onx = own[3] - own[1];
          const double  ony = -(own[2] - own[0]);

          // The closest facing segment (distance to its closest point); the
          // slave is in contact when it lies behind that segment, within its
          // ends. Judging against the closest surface point, not against
          // every segment the slave is behind, keeps a node near a corner or
          // a crack junction from being caught by a segment whose line it
          // crossed far from the material.
          // Two passes: first, in SIMD lanes (the same operations as one at
          // a time), the distance to every candidate and whether the slave
          // is inside the candidate's cell; then, one at a time, the first
          // closest and the cells the slave is in. (As one scalar loop, a
          // third of this loop's time late in a run sat just after the
          // branches of the cell test.)
          const Candidates   &list         = candidates[s];
          const unsigned int  n_candidates = list.size();
          const unsigned int *segment      = list.segment.data();
          const double       *shift        = list.shift.data();
          // The scratch has room for whole vectors.
          const unsigned int n_padded =
            (n_candidates + n_lanes - 1) / n_lanes * n_lanes;
          if (candidate_distance.size() < n_padded)
            {
              candidate_distance.resize(n_padded);
              candidate_inside.resize(n_padded);
            }
          double *const distance = candidate_distance.data();
          // c1 of the cell test of a candidate whose cell holds the slave,
          // else 0
          double *const    inside_c1 = candidate_inside.data();
          constexpr double none      = std::numeric_limits<double>::max();
          // Eight candidates side by side in Lanes (the operations of one
          // candidate at a time, in its order), from candidate b: the ends
          // and apex of each segment one load each, moved into columns (as
          // an omp simd loop with gathers and scatters, this test was most
          // of the loop's time late in a run); the lanes past the last
          // candidate repeat it, and their results are not read.
          Lanes xs_, ys_;
          for (unsigned int l = 0; l < n_lanes; ++l)
            {
              xs_[l] = xs;
              ys_[l] = ys;
            }
          const Lanes zero = {}, one = zero + 1., none_ = zero + none;
          for (unsigned int b = 0; b < n_candidates; b += n_lanes)
            {
              const double      *end_rows[n_lanes], *apex_rows[n_lanes];
              alignas(64) double shifts[n_lanes];
              for (unsigned int l = 0; l < n_lanes; ++l)
                {
                  const unsigned int j = std::min(b + l, n_candidates - 1);
                  const std::size_t  k = std::size_t(segment[j]);
                  end_rows[l]          = ends + 4 * k;
                  apex_rows[l]         = apex + 2 * k;
                  shifts[l]            = shift[j];
                }
              Lanes e[4], a[2];
              load_row_columns(end_rows, e);
              load_pair_columns(apex_rows, a);
              const Lanes sh = load_lanes(shifts);
              const Lanes x1 = e[0] + sh, y1 = e[1];
              const Lanes x2 = e[2] + sh, y2 = e[3];
              const Lanes ex = x2 - x1, ey = y2 - y1;
              const Lanes l2 = ex * ex + ey * ey;
              const Lanes rx = xs_ - x1, ry = ys_ - y1;
              const Lanes xi = (rx * ex + ry * ey) / l2;
              // std::min(1., std::max(0., xi))
              const Lanes above = 0. < xi ? xi : zero;
              const Lanes xc    = above < 1. ? above : one;
              const Lanes dx = rx - xc * ex, dy = ry - xc * ey;
              // distance, and among equally close segments (a shared end)
              // the one the slave projects into; none for a segment not
              // facing the slave's side (nor for a degenerate one: NaN)
              const Lanes d =
                dx * dx + dy * dy +
                ((xi < -xi_tolerance) | (xi > 1 + xi_tolerance) ? 1e-12 * l2 :
                                                                  zero);
              const auto  facing = ((onx * ey - ony * ex) < 0.) & (d < none);
              const Lanes f      = facing ? d : none_;
              store_lanes(distance + b, f);
              // inside the cell (counter-clockwise x1, x2, x3)? (false for a
              // segment without a cell: its apex is NaN)
              const Lanes x3 = a[0] + sh, y3 = a[1];
              Lanes       c1, c2, c3;
              side_areas(x1, y1, x2, y2, x3, y3, xs_, ys_, c1, c2, c3);
              store_lanes(inside_c1 + b,
                          (f < none) & (c1 > 0.) & (c2 > 0.) & (c3 > 0.) ?
                            c1 :
                            zero);
            }
          // The first closest: the least distance in SIMD lanes (exact in
          // any order; no NaN among them), then its first index.
          double best_distance = none;
#pragma omp simd reduction(min : best_distance)
          for (unsigned int j = 0; j < n_candidates; ++j)
            best_distance = std::min(best_distance, distance[j]);
          unsigned int closest = invalid;
          if (best_distance < none)
            {
              closest = 0;
              while (distance[closest] != best_distance)
                ++closest;
            }
          // A slave inside the cell of a facing segment has entered that
          // cell, whichever segment is closest: the least deep of those. (In
          // a band of small failed cells the closest segment is often one
          // the slave is in front of, while it is inside another cell.)
          std::vector<unsigned int> &inside = inside_cells;
          inside.clear();
          double least_depth = none;
          for (unsigned int j = 0; j < n_candidates; ++j)
            {
              if (!(inside_c1[j] > 0.))
                continue;
              inside.push_back(j);
              const std::size_t k = 4 * std::size_t(segment[j]);
              // (the segment as in the first pass)
              const double ex = (ends[k + 2] + shift[j]) - (ends[k] + shift[j]);
              const double ey = ends[k + 3] - ends[k + 1];
              const double depth = inside_c1[j] / std::sqrt(ex * ex + ey * ey);
              if (depth < least_depth)
                {
                  least_depth = depth;
                  closest     = j;
                }
            }
          sl.master               = invalid;
          const auto hold_against = [&](const unsigned int j) {
            if (hold_slave(sl, segment[j], shift[j], xs, ys, state))
              sl.master = segment[j];
          };
          if (closest == invalid)
            continue;
          hold_against(closest);
          // A slave inside the cells of several facing segments (where
          // cracks meet) is held against each: judged against one of them
          // only, it passed into the cell of the other unseen.
          for (const unsigned int j : inside)
            if (j != closest)
              hold_against(j);
        }
      collect_vertex_constraints(state);
    }

    int
    ContactSurfaces::across_vertex(const unsigned int s,
                                   const unsigned int k) const
    {
      const Slave   &sl = slaves[s];
      const Segment &m  = segments[k];
      const double   L  = mesh.side_length;
      // Reference positions: a periodic face's sides both have its minus
      // side's, so x is compared modulo L.
      const double tolerance  = 1e-6 * mesh.element_size;
      const auto   same_point = [&](const double *a, const double *b) {
        double dx = a[0] - b[0];
        if (mesh.periodic)
          dx -= L * std::round(dx / L);
        return std::abs(dx) < tolerance && std::abs(a[1] - b[1]) < tolerance;
      };
      const int end = same_point(&m.X[0], sl.X.data()) ? 0 :
                      same_point(&m.X[2], sl.X.data()) ? 1 :
                                                         -1;
      if (end < 0)
        return -1;
      // (a mesh view without cells has none)
      if (std::max(sl.dofs[0], m.dofs[0]) >= cell_of_dof.size())
        return -1;
      const unsigned int own   = cell_of_dof[sl.dofs[0]];
      const unsigned int other = cell_of_dof[m.dofs[0]];
      if (own == invalid || other == invalid || other == own)
        return -1;
      const auto vertices = [this](const unsigned int c) {
        return c < mesh.n_cells ?
                 &mesh.cell_vertices[6 * c] :
                 &mesh.ghost_cell_vertices[6 * (c - mesh.n_cells)];
      };
      const double *A = vertices(own), *B = vertices(other);
      unsigned int  shared = 0;
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = 0; b < 3; ++b)
          shared += same_point(A + 2 * a, B + 2 * b);
      // (edge neighbours share a face, whose node pairs hold them)
      return shared < 2 ? end : -1;
    }

    std::uint64_t
    ContactSurfaces::vertex_key(const double x, const double y) const
    {
      // The vertices of the mesh lie on a grid of h/2: on a grid a
      // thousandth of h they round far from a boundary. x modulo L where
      // the sides are periodic (a periodic face's sides have its minus
      // side's reference positions).
      const double q  = 1e-3 * mesh.element_size;
      std::int64_t ix = std::llround(x / q), iy = std::llround(y / q);
      if (mesh.periodic)
        {
          const std::int64_t n = std::llround(mesh.side_length / q);
          ix                   = ((ix % n) + n) % n;
        }
      return (static_cast<std::uint64_t>(ix) << 32) ^
             static_cast<std::uint64_t>(iy & 0xffffffff);
    }

    void
    ContactSurfaces::update_vertex_candidates(const std::size_t n_owned)
    {
      const unsigned int n_segments = segments.size(), n_slaves = slaves.size();
      const unsigned int old_segments = n_vertex_segments,
                         old_slaves   = n_vertex_slaves;
      for (unsigned int k = old_segments; k < n_segments; ++k)
        for (unsigned int e = 0; e < 2; ++e)
          vertex_segments[vertex_key(segments[k].X[2 * e],
                                     segments[k].X[2 * e + 1])]
            .push_back(k);
      // (a slave is computed by the process that owns it)
      for (unsigned int s = old_slaves; s < n_slaves; ++s)
        if (slaves[s].pair != invalid && slaves[s].dofs[0] < n_owned)
          vertex_slaves[vertex_key(slaves[s].X[0], slaves[s].X[1])].push_back(
            s);
      n_vertex_segments = n_segments;
      n_vertex_slaves   = n_slaves;

      const std::size_t n_old = vertex_rows.size();
      const auto add = [this](const unsigned int s, const unsigned int k) {
        const int end = across_vertex(s, k);
        if (end < 0)
          return;
        const Slave   &sl = slaves[s];
        const Segment &m  = segments[k];
        const double   L  = mesh.side_length;
        // the segment in the slave's image
        const double shift =
          mesh.periodic ? L * std::round((sl.X[0] - m.X[2 * end]) / L) : 0.;
        VertexCandidate c;
        c.slave   = s;
        c.segment = k;
        c.shift   = shift;
        c.dofs    = {
             {sl.dofs[0], sl.dofs[1], m.dofs[2 * end], m.dofs[2 * end + 1]}};
        c.offset = {
          {sl.X[0] - (m.X[2 * end] + shift), sl.X[1] - m.X[2 * end + 1]}};
        vertex_rows.push_back(c);
      };
      // new slaves against every segment at their vertex, the others
      // against the new segments
      for (unsigned int s = old_slaves; s < n_slaves; ++s)
        if (slaves[s].pair != invalid && slaves[s].dofs[0] < n_owned)
          {
            const auto at =
              vertex_segments.find(vertex_key(slaves[s].X[0], slaves[s].X[1]));
            if (at != vertex_segments.end())
              for (const unsigned int k : at->second)
                add(s, k);
          }
      for (unsigned int k = old_segments; k < n_segments; ++k)
        for (unsigned int e = 0; e < 2; ++e)
          {
            const auto at = vertex_slaves.find(
              vertex_key(segments[k].X[2 * e], segments[k].X[2 * e + 1]));
            if (at != vertex_slaves.end())
              for (const unsigned int s : at->second)
                if (s < old_slaves)
                  add(s, k);
          }
      // In the order of the slaves and segments, whenever they registered
      // (a resumed run makes the list afresh): the new ones merge in.
      const auto by_slave = [](const VertexCandidate &a,
                               const VertexCandidate &b) {
        return a.slave < b.slave ||
               (a.slave == b.slave && a.segment < b.segment);
      };
      std::sort(vertex_rows.begin() + n_old, vertex_rows.end(), by_slave);
      std::inplace_merge(vertex_rows.begin(),
                         vertex_rows.begin() + n_old,
                         vertex_rows.end(),
                         by_slave);
    }

    bool
    ContactSurfaces::live(const Slave &slave) const
    {
      return slave.pair == invalid || (pair_flags[slave.pair] & released_flag);
    }

    bool
    ContactSurfaces::held(const Slave &slave) const
    {
      // (With the holds before failure, every pair of a face set up.)
      return slave.pair != invalid &&
             (std::isfinite(laws.damaged_separation) ||
              (pair_flags[slave.pair] & failed_flag)) &&
             !(pair_flags[slave.pair] & released_flag);
    }

    void
    ContactSurfaces::collect_vertex_constraints(const StepState &state)
    {
      const double     *u       = state.displacement->begin();
      const std::size_t n_owned = state.displacement->locally_owned_size();
      if (n_vertex_segments < segments.size() ||
          n_vertex_slaves < slaves.size())
        update_vertex_candidates(n_owned);
      const double *ends  = segment_ends.data();
      const double *apex  = segment_apex.data();
      const double  depth = laws.vertex_depth;
      // Rows of a node done with them for good: its pair released, or its
      // other entry a live slave (judged against these segments itself).
      // Late in the default run they were 40 % of the rows, and the ones
      // that passed the distance test below (a released node has slid away
      // from the vertex). They go in bulk once enough pairs have been
      // released since the last time; the others keep their order, so
      // nothing else changes.
      if (vertex_releases > std::max<std::size_t>(64, vertex_rows.size() / 256))
        {
          const auto done = [this](const VertexCandidate &c) {
            const Slave &sl = slaves[c.slave];
            return (pair_flags[sl.pair] & released_flag) ||
                   (sl.twin != invalid && live(slaves[sl.twin]));
          };
          vertex_rows.erase(std::remove_if(vertex_rows.begin(),
                                           vertex_rows.end(),
                                           done),
                            vertex_rows.end());
          vertex_releases = 0;
        }
      for (const VertexCandidate &c : vertex_rows)
        {
          // The node is no deeper inside the cell than it is far from the
          // cell's node at the vertex: within the depth of it, nothing to
          // do (nearly every candidate, every step).
          const double rx = c.offset[0] + (u[c.dofs[0]] - u[c.dofs[2]]);
          const double ry = c.offset[1] + (u[c.dofs[1]] - u[c.dofs[3]]);
          if (!(rx * rx + ry * ry > depth * depth))
            continue;
          const Slave &sl = slaves[c.slave];
          if (!held(sl))
            continue;
          // One contact point per node: none where its other entry is a
          // live slave (which is judged against these segments too), the
          // first entry where both are held.
          if (sl.twin != invalid &&
              (live(slaves[sl.twin]) ||
               (sl.twin < c.slave && held(slaves[sl.twin]))))
            continue;
          // inside the segment's cell (counter-clockwise x1, x2, x3), and
          // deeper than the depth behind the segment?
          const unsigned int k  = c.segment;
          const double       sh = c.shift;
          const double       xs = sl.X[0] + u[sl.dofs[0]];
          const double       ys = sl.X[1] + u[sl.dofs[1]];
          const double       x1 = ends[4 * k] + sh, y1 = ends[4 * k + 1];
          const double       x2 = ends[4 * k + 2] + sh, y2 = ends[4 * k + 3];
          const double       x3 = apex[2 * k] + sh, y3 = apex[2 * k + 1];
          double             c1, c2, c3;
          side_areas(x1, y1, x2, y2, x3, y3, xs, ys, c1, c2, c3);
          if (c1 > 0. && c2 > 0. && c3 > 0. &&
              c1 > depth *
                     std::sqrt((x2 - x1) * (x2 - x1) + (y2 - y1) * (y2 - y1)))
            hold_slave(sl, k, sh, xs, ys, state);
        }
    }

    bool
    ContactSurfaces::hold_slave(const Slave       &sl,
                                const unsigned int k,
                                const double       shift,
                                const double       xs,
                                const double       ys,
                                const StepState   &state)
    {
      // The parameter of the slave's projection and its gap, by the same
      // operations as the search's, and if it is in contact (behind the
      // segment, within its ends and the margin) and approaches, its
      // constraint.
      const double *v  = state.velocity->begin();
      const double  dt = state.time_step;
      const double *mb = &segment_ends[4 * k];
      const double  x1 = mb[0] + shift;
      const double  y1 = mb[1];
      const double  ex = mb[2] + shift - x1;
      const double  ey = mb[3] - y1;
      const double  l2 = ex * ex + ey * ey;
      const double  l  = std::sqrt(l2);
      const double  rx = xs - x1, ry = ys - y1;
      const double  xi_ = (rx * ex + ry * ey) / l2;
      const double  gap = (rx * ey - ry * ex) / l;
      if (xi_ < -xi_tolerance || xi_ > 1 + xi_tolerance || gap >= 0. ||
          gap < -margin)
        return false;
      // The same gap at the start of the step.
      const Segment &m   = segments[k];
      const double   xi  = std::min(1., std::max(0., xi_));
      const double   o1x = x1 - dt * v[m.dofs[0]];
      const double   o1y = y1 - dt * v[m.dofs[1]];
      const double   oex = ex - dt * (v[m.dofs[2]] - v[m.dofs[0]]);
      const double   oey = ey - dt * (v[m.dofs[3]] - v[m.dofs[1]]);
      const double   orx = xs - dt * v[sl.dofs[0]] - o1x;
      const double   ory = ys - dt * v[sl.dofs[1]] - o1y;
      const double   gap_old =
        (orx * oey - ory * oex) / std::sqrt(oex * oex + oey * oey);
      const double held = std::min(0., gap_old);
      if (gap >= held)
        return false;

      Row<3> &c      = slave_rows.emplace_back();
      Record &record = slave_records.emplace_back();
      // the outward normal of the segment: n = (t_y, -t_x)
      c.nx                          = ey / l;
      c.ny                          = -(ex / l);
      const unsigned int dofs[3][2] = {{sl.dofs[0], sl.dofs[1]},
                                       {m.dofs[0], m.dofs[1]},
                                       {m.dofs[2], m.dofs[3]}};
      c.w[0]                        = 1.;
      c.w[1]                        = -(1 - xi);
      c.w[2]                        = -xi;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int d = 0; d < 2; ++d)
          c.node[i][d] = touched_slot[dofs[i][d]];
      record.gap      = gap;
      record.type     = Cohesive::interface_type(sl.phase, m.phase);
      c.mu            = laws.friction_coefficient(record.type);
      record.phase[0] = sl.phase;
      record.phase[1] = m.phase;
      finish_constraint(c, record, state, held);
      ++n_closed_slaves;
      return true;
    }

    // ---------------------------------------------------------------------
    // The corrector
    // ---------------------------------------------------------------------

    void
    ContactSurfaces::exchange_failures(const MPI_Comm comm)
    {
      // 4 key + pair for a failed pair, 4 key + 2 for a damaged face.
      std::vector<std::uint64_t> keys;
      if (mesh.face_key != nullptr)
        {
          for (const unsigned int entry : pending)
            if (entry / 2 < mesh.n_faces)
              keys.push_back(4 * mesh.face_key[entry / 2] + entry % 2);
          for (const unsigned int k : pending_damaged)
            if (k < mesh.n_faces)
              keys.push_back(4 * mesh.face_key[k] + 2);
        }
      if (dealii::Utilities::MPI::sum(static_cast<unsigned int>(keys.size()),
                                      comm) == 0)
        return;
      const auto         all = dealii::Utilities::MPI::all_gather(comm, keys);
      const unsigned int me  = dealii::Utilities::MPI::this_mpi_process(comm);
      for (unsigned int p = 0; p < all.size(); ++p)
        if (p != me)
          for (const std::uint64_t key : all[p])
            {
              const auto it = ghost_of_key.find(key / 4);
              if (it == ghost_of_key.end())
                continue;
              const unsigned int k = mesh.n_faces + it->second;
              if (key % 4 == 2)
                pending_damaged.push_back(k);
              else
                pending.push_back(2 * k + key % 4);
            }
    }

    template <typename Untouched>
    void
    ContactSurfaces::sum_shared(std::vector<double> &values,
                                Vector              &scratch,
                                const bool           to_ghosts,
                                const Untouched     &untouched)
    {
      const auto &partitioner = *scratch.get_partitioner();
      if (partitioner.n_mpi_processes() == 1)
        return;
      for (const unsigned int k : ghost_slots)
        scratch.local_element(touched[k]) = values[k];
      scratch.compress(dealii::VectorOperation::add);
      // An owned entry may be a ghost of several processes: it is read once
      // (and zeroed), then the totals are sent back if asked.
      shared_totals.clear();
      for (const auto &range : partitioner.import_indices())
        for (unsigned int i = range.first; i < range.second; ++i)
          {
            const double x = scratch.local_element(i);
            if (x == 0.)
              continue;
            scratch.local_element(i) = 0;
            const unsigned int k     = touched_slot[i];
            if (k != invalid)
              values[k] += x;
            else
              {
                untouched(i, x);
                shared_totals.emplace_back(i, x);
              }
          }
      if (!to_ghosts)
        return;
      for (const auto &range : partitioner.import_indices())
        for (unsigned int i = range.first; i < range.second; ++i)
          if (touched_slot[i] != invalid)
            scratch.local_element(i) = values[touched_slot[i]];
      for (const auto &[i, x] : shared_totals)
        scratch.local_element(i) = x;
      scratch.update_ghost_values();
      for (const unsigned int k : ghost_slots)
        values[k] = scratch.local_element(touched[k]);
      scratch.zero_out_ghost_values();
      for (const auto &range : partitioner.import_indices())
        for (unsigned int i = range.first; i < range.second; ++i)
          scratch.local_element(i) = 0;
    }

    void
    ContactSurfaces::apply_impulses(const StepState &state, Vector &scratch)
    {
      double           *u       = state.displacement->begin();
      double           *v       = state.velocity->begin();
      const double     *minv    = state.inverse_mass->begin();
      const double      dt      = state.time_step;
      const std::size_t n_owned = scratch.locally_owned_size();
      const auto        apply   = [&](const unsigned int i,
                             const double       impulse,
                             const double       inverse_mass) {
        if (inverse_mass == 0.) // a prescribed component: the support takes it
          ledger.boundary_impulses.emplace_back(i, impulse);
        const double dv = impulse * inverse_mass;
        v[i] += dv;
        u[i] += dt * dv;
        return dv;
      };
      // Owned entries that other processes hold as ghosts may have received
      // impulses from their constraints, also where this process has none.
      sum_shared(slot_impulse,
                 scratch,
                 false,
                 [&](const unsigned int i, const double impulse) {
                   largest_motion =
                     std::max(largest_motion,
                              dt * std::abs(apply(i, impulse, minv[i])));
                 });
      // The slots first; on one process the vectors are written once at
      // the end (write_slots()), in parallel at once, for the ghost exchange.
      // A ghost slot's sum is partial: its owner applies the total, which
      // the ghost exchange below brings back.
      for (const unsigned int k : prescribed_slots)
        if (slot_impulse[k] != 0. && touched[k] < n_owned)
          ledger.boundary_impulses.emplace_back(touched[k], slot_impulse[k]);
      // In SIMD lanes (the maximum is exact in any order).
      double             largest = 0;
      const unsigned int n_slots = touched.size();
      double *const      impulse = slot_impulse.data();
      double *const      vel     = slot_velocity.data();
      double *const      pos     = slot_position.data();
      const double      *inverse = slot_inverse_mass.data();
#pragma omp simd reduction(max : largest)
      for (unsigned int k = 0; k < n_slots; ++k)
        {
          const double dv = impulse[k] * inverse[k];
          impulse[k]      = 0;
          vel[k] += dv;
          pos[k] += dt * dv;
          largest = std::max(largest, std::abs(dv));
        }
      largest_motion += dt * largest;
      // The new velocities of the owned dofs other processes see, to their
      // ghosts (the owned slots reach the vectors at the end, write_slots()).
      if (scratch.get_partitioner()->n_mpi_processes() > 1)
        {
          for (const unsigned int k : shared_slots)
            v[touched[k]] = vel[k];
          state.velocity->update_ghost_values();
          for (const unsigned int k : ghost_slots)
            vel[k] = v[touched[k]];
        }
    }

    void
    ContactSurfaces::write_slots(const StepState &state) const
    {
      double           *u       = state.displacement->begin();
      double           *v       = state.velocity->begin();
      const std::size_t n_owned = state.displacement->locally_owned_size();
      for (unsigned int k = 0; k < touched.size(); ++k)
        if (touched[k] < n_owned)
          {
            v[touched[k]] = slot_velocity[k];
            u[touched[k]] = slot_position[k];
          }
    }

    template <bool set_diagonals, unsigned int N>
    double
    ContactSurfaces::sweep_rows(std::vector<Row<N>> &rows,
                                const double        *v,
                                double              *impulse)
    {
      double change = 0;
      for (Row<N> &c : rows)
        {
          if (set_diagonals)
            {
              // D = sum_i w_i^2 k_i / m_i (the class documentation)
              double diagonal = 0;
              for (unsigned int i = 0; i < N; ++i)
                {
                  const unsigned int kx = c.node[i][0], ky = c.node[i][1];
                  diagonal += c.weight(i) * c.weight(i) *
                              std::max(slot_count[kx] * slot_inverse_mass[kx],
                                       slot_count[ky] * slot_inverse_mass[ky]);
                }
              c.diagonal         = diagonal;
              c.inverse_diagonal = diagonal > 0 ? 1. / diagonal : 0.;
            }
          const double tx = c.tx(), ty = c.ty();
          double       wn = 0, wt = 0;
          for (unsigned int i = 0; i < N; ++i)
            {
              const double vx = v[c.node[i][0]], vy = v[c.node[i][1]];
              wn += c.weight(i) * (c.nx * vx + c.ny * vy);
              wt += c.weight(i) * (tx * vx + ty * vy);
            }
          // J_n >= 0 towards B.v >= required, then Coulomb |J_t| <= mu J_n
          // against the tangential velocity.
          const double djn =
            std::max(-c.jn, (c.required - wn) * c.inverse_diagonal);
          c.jn += djn;
          const double limit = c.mu * c.jn + c.friction_floor;
          const double jt =
            std::min(limit, std::max(-limit, c.jt - wt * c.inverse_diagonal));
          const double djt = jt - c.jt;
          c.jt             = jt;
          for (unsigned int i = 0; i < N; ++i)
            {
              impulse[c.node[i][0]] += c.weight(i) * (djn * c.nx + djt * tx);
              impulse[c.node[i][1]] += c.weight(i) * (djn * c.ny + djt * ty);
            }
          change =
            std::max(change,
                     std::max(std::abs(djn), std::abs(djt)) * c.diagonal);
        }
      return change;
    }

    void
    ContactSurfaces::correct(const StepState &state, Vector &scratch)
    {
      ledger = StepLedger();
      pair_rows.clear();
      pair_records.clear();
      slave_rows.clear();
      slave_records.clear();
      touched_slot.resize(scratch.locally_owned_size() +
                            scratch.get_partitioner()->n_ghost_indices(),
                          invalid);
      n_closed_pairs = n_active_slaves = n_closed_slaves = 0;
      approach                                           = 0;
      sliding                                            = 0;
      releases.clear();
      max_penetration = 0;
      largest_motion  = 0;
      n_heated        = 0;

      const MPI_Comm comm = scratch.get_mpi_communicator();
      if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
        exchange_failures(comm);
      state.velocity->update_ghost_values();
      state.force->update_ghost_values();
      if (active())
        {
          const double *u = state.displacement->begin();
          register_pending(u);
          if (max_motion(u) > 0.5 * margin)
            rebuild_search(u);
          gather_slots(state);
          collect_pair_constraints(state);
          collect_slave_constraints(state);
        }
      state.force->zero_out_ghost_values();
      // The largest correction asked for: the scale of the sweeps'
      // tolerance, and zero if there is nothing to correct anywhere. Where
      // no constraint approaches, the tangential velocity of the pairs that
      // rub under their compression penalty (set_pair_penalty()).
      {
        const std::array<double, 2> local = {{approach, sliding}};
        std::array<double, 2>       global;
        dealii::Utilities::MPI::max(
          dealii::ArrayView<const double>(local.data(), 2),
          comm,
          dealii::ArrayView<double>(global.data(), 2));
        approach = global[0] > 0. ? global[0] : global[1];
      }
      n_sweeps = 0;
      if (approach == 0.)
        return;

      // The constraints at each dof (added up in finish_constraint()),
      // summed over the processes that see the dof, for the diagonals.
      sum_shared(slot_count,
                 scratch,
                 true,
                 [](const unsigned int, const double) {});

      // Projected Jacobi sweeps; the pair constraints come first. The first
      // sweep sets the diagonals.
      const double *v          = slot_velocity.data();
      double       *impulse    = slot_impulse.data();
      const auto    sweep_both = [&](const auto set_diagonals) {
        // the pairs, then the slaves (in two statements: the order of the
        // impulses' sums is fixed)
        constexpr bool first  = decltype(set_diagonals)::value;
        const double   change = sweep_rows<first>(pair_rows, v, impulse);
        return std::max(change, sweep_rows<first>(slave_rows, v, impulse));
      };
      for (unsigned int sweep = 0; sweep < laws.sweeps; ++sweep)
        {
          const double change = sweep == 0 ? sweep_both(std::true_type()) :
                                             sweep_both(std::false_type());
          apply_impulses(state, scratch);
          ++n_sweeps;
          if (dealii::Utilities::MPI::max(change, comm) <=
              laws.tolerance * approach)
            break;
        }
      write_slots(state);
      state.displacement->update_ghost_values();

      // Work of the impulses, J.(v^{n+1/2,+} + v^{n-1/2,+})/2: friction
      // heat from the tangential part, the normal loss from the rest.
      // The node pairs' constraints, then the slaves', as in the sweeps.
      const double dt   = state.time_step;
      const auto   work = [this, v, dt](const auto &rows, const auto &records) {
        for (unsigned int j = 0; j < rows.size(); ++j)
          {
            const auto   &c  = rows[j];
            const Record &r  = records[j];
            const double  tx = c.tx(), ty = c.ty();
            double        wn = 0, wt = 0;
            for (unsigned int i = 0; i < std::size(c.node); ++i)
              {
                const double vx = v[c.node[i][0]], vy = v[c.node[i][1]];
                wn += c.weight(i) * (c.nx * vx + c.ny * vy);
                wt += c.weight(i) * (tx * vx + ty * vy);
              }
            ledger.normal_loss -= 0.5 * c.jn * (wn + r.wn_old);
            const double normal_change     = 0.5 * c.jn * (wn + r.wn_before);
            const double tangential_change = 0.5 * c.jt * (wt + r.wt_before);
            ledger.kinetic_change += normal_change + tangential_change;
            ledger.kinetic_change_scale +=
              std::abs(normal_change) + std::abs(tangential_change);
            const double heat      = -0.5 * c.jt * (wt + r.wt_old);
            const double gap_after = r.gap + dt * (wn - r.wn_before);
            max_penetration        = std::max(max_penetration, -gap_after);

            if (heat == 0.)
              continue;
            ledger.friction.add(r.type, heat);
            if (heat_wanted)
              {
                double h[2];
                partition.split(heat, r.phase[0], r.phase[1], h[0], h[1]);
                // node i is on side i > 0
                for (unsigned int i = 0; i < std::size(c.node); ++i)
                  slot_heat[c.node[i][0]] +=
                    std::abs(c.weight(i)) * h[i > 0 ? 1 : 0];
              }
          }
      };
      work(pair_rows, pair_records);
      work(slave_rows, slave_records);
      if (heat_wanted)
        {
          // One entry per heated node (written in place: appending one by
          // one costs more than the sum)
          const unsigned int n_slots = slot_heat.size();
          if (node_heat.size() < n_slots)
            node_heat.resize(n_slots);
          for (unsigned int k = 0; k < n_slots; ++k)
            if (slot_heat[k] != 0.)
              {
                node_heat[n_heated++] = {touched[k], slot_heat[k]};
                slot_heat[k]          = 0;
              }
        }
    }

    ContactSurfaces::Statistics
    ContactSurfaces::statistics() const
    {
      Statistics s;
      s.faces    = pair_weight.size();
      s.segments = segments.size();
      s.slaves   = slaves.size();
      for (const auto &c : candidates)
        s.candidates += c.size();
      s.closed_pairs    = n_closed_pairs;
      s.max_penetration = max_penetration;
      s.active_slaves   = n_active_slaves;
      s.closed_slaves   = n_closed_slaves;
      s.rebuilds        = n_rebuilds;
      return s;
    }

    unsigned int
    ContactSurfaces::slave_of_face_node(const unsigned int face,
                                        const unsigned int node) const
    {
      const auto it = face_index.find(face);
      return it == face_index.end() ? invalid :
                                      pair_slave_base[it->second] + node;
    }

    unsigned int
    ContactSurfaces::segment_of_face(const unsigned int face,
                                     const unsigned int side) const
    {
      const auto it = face_index.find(face);
      return it == face_index.end() ? invalid :
                                      pair_segment_base[it->second] + side;
    }

    bool
    ContactSurfaces::pair_released(const unsigned int face,
                                   const unsigned int pair) const
    {
      const auto it = face_index.find(face);
      return it != face_index.end() &&
             (pair_flags[2 * it->second + pair] & released_flag);
    }

    // ---------------------------------------------------------------------
    // Checkpoints
    // ---------------------------------------------------------------------

    template <typename Archive, typename Surfaces>
    void
    ContactSurfaces::serialize_members(const Archive &archive, Surfaces &s)
    {
      // Not the step's scratch, which correct() makes afresh: the
      // constraints, the slot copies of u, v and the impulses (gather_slots()),
      // the step's ledger and heat.
      archive(s.pending);
      archive(s.pending_damaged);
      archive(s.face_index);
      archive(s.pair_dofs);
      archive(s.pair_tangent);
      archive(s.pair_slots);
      archive(s.pair_weight);
      archive(s.pair_type);
      archive(s.pair_phase);
      archive(s.pair_flags);
      archive(s.pair_slave_base);
      archive(s.pair_segment_base);
      archive(s.pair_order);
      archive(s.pair_face);
      archive(s.segments);
      archive(s.slaves);
      {
        // As (segment, shift) records, the layout of format 4.
        struct Stored
        {
          unsigned int segment;
          double       shift;
        };
        std::vector<std::vector<Stored>> stored;
        if constexpr (std::is_const_v<Surfaces>)
          for (const Candidates &list : s.candidates)
            {
              auto &records = stored.emplace_back();
              for (unsigned int j = 0; j < list.size(); ++j)
                records.push_back({list.segment[j], list.shift[j]});
            }
        archive(stored);
        if constexpr (!std::is_const_v<Surfaces>)
          {
            s.candidates.assign(stored.size(), Candidates());
            for (unsigned int i = 0; i < stored.size(); ++i)
              for (const Stored &record : stored[i])
                s.candidates[i].push_back(record.segment, record.shift);
          }
      }
      archive(s.slave_of_dof);
      archive(s.free_sides_added);
      archive(s.tracked_dofs);
      archive(s.tracked_reference);
      archive(s.tracked_index);
      archive(s.n_rebuilds);
      archive(s.touched);
      archive(s.touched_slot);
      archive(s.prescribed_slots);
      archive(s.slot_inverse_mass);
      archive(s.n_closed_pairs);
      archive(s.n_active_slaves);
      archive(s.n_closed_slaves);
      archive(s.max_penetration);
      archive(s.n_sweeps);
      archive(s.largest_motion);
    }

    namespace
    {

      /** The values of a tree log as plain numbers. */
      template <typename Value>
      std::vector<std::pair<std::array<double, 4>, unsigned int>>
      flat_log(const std::vector<Value> &log)
      {
        std::vector<std::pair<std::array<double, 4>, unsigned int>> flat;
        flat.reserve(log.size());
        for (const auto &[geometry, index] : log)
          {
            if constexpr (std::is_same<std::decay_t<decltype(geometry)>,
                                       Box>::value)
              flat.push_back({{{bg::get<bg::min_corner, 0>(geometry),
                                bg::get<bg::min_corner, 1>(geometry),
                                bg::get<bg::max_corner, 0>(geometry),
                                bg::get<bg::max_corner, 1>(geometry)}},
                              index});
            else
              flat.push_back(
                {{{bg::get<0>(geometry), bg::get<1>(geometry), 0., 0.}},
                 index});
          }
        return flat;
      }
    } // namespace

    void
    ContactSurfaces::save(Checkpoint::Writer &writer) const
    {
      serialize_members([&writer](const auto &member) { writer.put(member); },
                        *this);
      writer.put(trees != nullptr);
      if (trees)
        {
          writer.put(flat_log(trees->segment_log));
          writer.put(trees->n_bulk_segments);
          writer.put(flat_log(trees->slave_log));
          writer.put(trees->n_bulk_slaves);
        }
    }

    void
    ContactSurfaces::load(Checkpoint::Reader &reader)
    {
      serialize_members([&reader](auto &member) { reader.get(member); }, *this);
      live_slaves_stale = true;
      // (made with the first segment, and read by the search of the
      // candidates across a vertex, which a resumed run makes afresh)
      if (!segments.empty())
        find_cells_of_dofs();
      vertex_segments.clear();
      vertex_slaves.clear();
      vertex_rows.clear();
      vertex_releases   = 0;
      n_vertex_segments = n_vertex_slaves = 0;
      bool with_trees;
      reader.get(with_trees);
      trees.reset();
      if (!with_trees)
        return;
      trees = std::make_unique<SearchTrees>();
      std::vector<std::pair<std::array<double, 4>, unsigned int>> flat;
      reader.get(flat);
      for (const auto &[x, index] : flat)
        trees->segment_log.emplace_back(Box(Point(x[0], x[1]),
                                            Point(x[2], x[3])),
                                        index);
      reader.get(trees->n_bulk_segments);
      reader.get(flat);
      for (const auto &[x, index] : flat)
        trees->slave_log.emplace_back(Point(x[0], x[1]), index);
      reader.get(trees->n_bulk_slaves);
      if (trees->n_bulk_segments > trees->segment_log.size() ||
          trees->n_bulk_slaves > trees->slave_log.size())
        reader.mismatch("the search trees are damaged");
      trees->build_from_logs();
    }
  } // namespace Contact
} // namespace pbx
