#include <pbx/contact/contact_surfaces.h>

#include <deal.II/base/exceptions.h>

#include <boost/geometry/algorithms/intersects.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/geometry/strategies/strategies.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>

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
      std::vector<SegmentValue>                    segment_scratch;
      std::vector<SlaveValue>                      slave_scratch;
      std::vector<SegmentValue>                    segment_hits;
      std::vector<SlaveValue>                      slave_hits;
    };

    namespace
    {
      constexpr unsigned char failed_flag   = 1;
      constexpr unsigned char released_flag = 2;
      /** Handed over since the last call: the friction state starts from
       * the current tangential separation. */
      constexpr unsigned char new_flag = 4;

      /** Tolerance on the segment parameter xi of a node-to-segment
       * contact. */
      constexpr double xi_tolerance = 1e-3;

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
    }

    ContactSurfaces::~ContactSurfaces() = default;


    unsigned int
    ContactSurfaces::add_segment(const std::array<unsigned int, 4> &dofs,
                                 const std::array<double, 4>       &X,
                                 const unsigned char                phase)
    {
      segments.push_back({dofs, X, phase});
      return segments.size() - 1;
    }

    void
    ContactSurfaces::add_slave(const unsigned int segment,
                               const unsigned int node,
                               const unsigned int pair,
                               const double       weight)
    {
      const Segment &m = segments[segment];
      Slave          s;
      s.dofs    = {{m.dofs[2 * node], m.dofs[2 * node + 1]}};
      s.X       = {{m.X[2 * node], m.X[2 * node + 1]}};
      s.weight  = weight;
      s.segment = segment;
      s.pair    = pair;
      s.phase   = m.phase;
      slaves.push_back(s);
      candidates.emplace_back();
    }

    void
    ContactSurfaces::register_face(const unsigned int k)
    {
      AssertIndexRange(k, mesh.n_faces);
      const unsigned int r  = pair_weight.size();
      face_index[k]         = r;
      const unsigned int *d = &mesh.face_dofs[8 * k];
      pair_dofs.insert(pair_dofs.end(), d, d + 8);
      pair_tangent.push_back(mesh.face_tangent[2 * k]);
      pair_tangent.push_back(mesh.face_tangent[2 * k + 1]);
      const double w = mesh.face_weight[k];
      pair_weight.push_back(w);
      const unsigned char type = mesh.face_type[k];
      pair_type.push_back(type);

      const int cm = mesh.face_cells[2 * k], cp = mesh.face_cells[2 * k + 1];
      const unsigned char phase_minus =
        cm >= 0 ? (static_cast<unsigned int>(cm) >= mesh.first_grain_cell) :
                  (type == Cohesive::grain);
      unsigned char phase_plus;
      if (cp >= 0)
        phase_plus = static_cast<unsigned int>(cp) >= mesh.first_grain_cell;
      else if (type == Cohesive::interface)
        phase_plus = 1 - phase_minus;
      else
        phase_plus = phase_minus;
      pair_phase.push_back(phase_minus);
      pair_phase.push_back(phase_plus);
      pair_flags.push_back(0);
      pair_flags.push_back(0);
      pair_states.emplace_back();
      pair_states.emplace_back();

      // Minus side from b to a, plus side from a to b: the right normal of
      // each is the outward normal of its cell.
      const double *X = &mesh.face_vertices[4 * k];
      pair_segment_base.push_back(segments.size());
      const unsigned int minus = add_segment({{d[4], d[5], d[0], d[1]}},
                                             {{X[2], X[3], X[0], X[1]}},
                                             phase_minus);
      const unsigned int plus  = add_segment({{d[2], d[3], d[6], d[7]}},
                                            {{X[0], X[1], X[2], X[3]}},
                                            phase_plus);
      // Slaves a-, b-, a+, b+.
      pair_slave_base.push_back(slaves.size());
      add_slave(minus, 1, 2 * r, w);
      add_slave(minus, 0, 2 * r + 1, w);
      add_slave(plus, 0, 2 * r, w);
      add_slave(plus, 1, 2 * r + 1, w);
    }

    void
    ContactSurfaces::add_free_sides()
    {
      free_sides_added = true;
      if (mesh.periodic)
        return;
      const double L   = mesh.side_length;
      const double tol = 1e-6 * mesh.element_size;
      for (unsigned int c = 0; c < mesh.n_cells; ++c)
        {
          const double       *X     = &mesh.cell_vertices[6 * c];
          const unsigned int *d     = &mesh.cell_dofs[6 * c];
          const unsigned char phase = c >= mesh.first_grain_cell;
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
              const double w = 0.5 * std::hypot(X[2 * j] - X[2 * i],
                                                X[2 * j + 1] - X[2 * i + 1]);
              add_slave(m, 0, invalid, w);
              add_slave(m, 1, invalid, w);
            }
        }
    }

    void
    ContactSurfaces::track(const unsigned int dof, const double *u)
    {
      if (tracked_index.find(dof) != tracked_index.end())
        return;
      tracked_index[dof] = tracked_dofs.size();
      tracked_dofs.push_back(dof);
      tracked_reference.push_back(u[dof]);
      tracked_reference.push_back(u[dof + 1]);
    }

    double
    ContactSurfaces::max_motion(const double *u) const
    {
      double max2 = 0;
      for (unsigned int i = 0; i < tracked_dofs.size(); ++i)
        {
          const unsigned int d  = tracked_dofs[i];
          const double       dx = u[d] - tracked_reference[2 * i];
          const double       dy = u[d + 1] - tracked_reference[2 * i + 1];
          max2                  = std::max(max2, dx * dx + dy * dy);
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
              candidates[s].push_back({hit.second, -image});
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
              candidates[hit.second].push_back({k, image});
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
        {
          tracked_reference[2 * i]     = u[tracked_dofs[i]];
          tracked_reference[2 * i + 1] = u[tracked_dofs[i] + 1];
        }
      auto &seg = trees->segment_scratch;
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
      auto &sl        = trees->slave_scratch;
      sl.clear();
      sl.reserve(slaves.size());
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          const Slave &v = slaves[s];
          sl.emplace_back(Point(v.X[0] + u[v.dofs[0]], v.X[1] + u[v.dofs[1]]),
                          s);
        }
      trees->slaves = decltype(trees->slaves)(sl.begin(), sl.end());
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          candidates[s].clear();
          find_candidates_of_slave(s, u, 0.);
        }
    }

    void
    ContactSurfaces::register_pending(const double *u)
    {
      if (pending.empty())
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
          pair_flags[2 * it->second + entry % 2] |= failed_flag | new_flag;
        }
      pending.clear();
      if (segments.size() == first_segment)
        return;

      if (!trees)
        {
          for (unsigned int k = first_segment; k < segments.size(); ++k)
            for (unsigned int i = 0; i < 4; i += 2)
              track(segments[k].dofs[i], u);
          rebuild_search(u);
          return;
        }

      // Incremental: the trees hold positions up to delta old, so widen the
      // queries by 2 delta (see the class documentation).
      const double delta = max_motion(u);
      for (unsigned int k = first_segment; k < segments.size(); ++k)
        {
          const Segment &m = segments[k];
          trees->segments.insert(
            std::make_pair(segment_box(m.X[0] + u[m.dofs[0]],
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
          trees->slaves.insert(
            std::make_pair(Point(v.X[0] + u[v.dofs[0]], v.X[1] + u[v.dofs[1]]),
                           s));
        }
      for (unsigned int k = first_segment; k < segments.size(); ++k)
        for (unsigned int i = 0; i < 4; i += 2)
          track(segments[k].dofs[i], u);
    }

    void
    ContactSurfaces::book(const unsigned int type, const double work)
    {
      friction.add(type, work);
    }

    void
    ContactSurfaces::pair_forces(const double *u,
                                 double       *f,
                                 const bool    with_energy)
    {
      const double release = laws.release_slip;
      for (unsigned int r = 0; r < pair_weight.size(); ++r)
        {
          unsigned char *flags = &pair_flags[2 * r];
          if (flags[0] == 0 && flags[1] == 0)
            continue;
          const unsigned int *d = &pair_dofs[8 * r];
          double              tx =
            pair_tangent[2 * r] + 0.5 * (u[d[4]] + u[d[6]] - u[d[0]] - u[d[2]]);
          double ty = pair_tangent[2 * r + 1] +
                      0.5 * (u[d[5]] + u[d[7]] - u[d[1]] - u[d[3]]);
          const double inv_length = 1. / std::sqrt(tx * tx + ty * ty);
          tx *= inv_length;
          ty *= inv_length;
          const double       nx = -ty, ny = tx;
          const double       w    = pair_weight[r];
          const unsigned int type = pair_type[r];
          const FrictionLaw &law  = laws.law(type);
          for (unsigned int pair = 0; pair < 2; ++pair)
            {
              if (!(flags[pair] & failed_flag))
                continue;
              const unsigned int *e     = d + 4 * pair;
              const double        jx    = u[e[2]] - u[e[0]];
              const double        jy    = u[e[3]] - u[e[1]];
              const double        dn    = jx * nx + jy * ny;
              const double        dt    = jx * tx + jy * ty;
              FrictionState      &state = pair_states[2 * r + pair];
              if (flags[pair] & new_flag)
                {
                  // The tangential separation reached while the face failed
                  // is not frictional slip.
                  flags[pair] &= ~new_flag;
                  state.tangential_separation = dt;
                  state.tangential_traction   = 0;
                }
              Slave             &minus  = slaves[pair_slave_base[r] + pair];
              Slave             &plus   = slaves[pair_slave_base[r] + 2 + pair];
              const double       length = 2 * w;
              const unsigned int minus_segment = pair_segment_base[r];
              const unsigned int plus_segment  = minus_segment + 1;
              if (std::abs(dt) > release * length)
                {
                  if (!(flags[pair] & released_flag))
                    {
                      // Each node continues against the partner side from
                      // the material point it touched at the last
                      // evaluation, placed so that its slip in this call is
                      // the increment of the pair's tangential separation.
                      flags[pair] |= released_flag;
                      const double increment = dt - state.tangential_separation;
                      for (Slave *s : {&minus, &plus})
                        {
                          const unsigned int master =
                            s == &minus ? plus_segment : minus_segment;
                          const Segment &m  = segments[master];
                          const double   x1 = m.X[0] + u[m.dofs[0]];
                          const double   y1 = m.X[1] + u[m.dofs[1]];
                          const double   ex = m.X[2] + u[m.dofs[2]] - x1;
                          const double   ey = m.X[3] + u[m.dofs[3]] - y1;
                          const double   l2 = ex * ex + ey * ey;
                          const double   rx = s->X[0] + u[s->dofs[0]] - x1;
                          const double   ry = s->X[1] + u[s->dofs[1]] - y1;
                          const double   xi = (rx * ex + ry * ey) / l2;
                          // The penetration it starts with is the pair's,
                          // whatever the geometric gap (offset: see
                          // slave_forces()).
                          const double gap =
                            (rx * ey - ry * ex) / std::sqrt(l2);
                          s->offset      = std::min(0., gap - std::min(0., dn));
                          s->penetration = gap - s->offset;
                          s->shift       = 0;
                          s->master      = master;
                          s->tau         = state.tangential_traction;
                          s->xi          = xi + increment / std::sqrt(l2);
                        }
                    }
                  continue;
                }
              if (flags[pair] & released_flag)
                {
                  // Back to the pair: its tangential traction is the mean of
                  // the two nodes' (zero for a node out of contact), the
                  // stick energy lost by averaging is released, and the
                  // increment of this call is the slip of the nodes since
                  // their last contact points.
                  flags[pair] &= ~released_flag;
                  double       tau = 0, energy = 0, slip = 0;
                  unsigned int n = 0;
                  for (const Slave *s : {&minus, &plus})
                    if (s->master != invalid)
                      {
                        tau += 0.5 * s->tau;
                        energy += 0.5 * w * law.tangential_energy(s->tau);
                        const Segment &o = segments[s->master];
                        const double   cx =
                          (1 - s->xi) * (o.X[0] + u[o.dofs[0]]) +
                          s->xi * (o.X[2] + u[o.dofs[2]]) + s->shift;
                        const double cy =
                          (1 - s->xi) * (o.X[1] + u[o.dofs[1]]) +
                          s->xi * (o.X[3] + u[o.dofs[3]]);
                        const double along =
                          (s->X[0] + u[s->dofs[0]] - cx) * tx +
                          (s->X[1] + u[s->dofs[1]] - cy) * ty;
                        slip += s == &minus ? along : -along;
                        ++n;
                      }
                  const double released =
                    energy - w * law.tangential_energy(tau);
                  if (released > 0.)
                    {
                      book(type, released);
                      double h_minus, h_plus;
                      partition.split(released,
                                      pair_phase[2 * r],
                                      pair_phase[2 * r + 1],
                                      h_minus,
                                      h_plus);
                      add_heat(e[0], h_minus);
                      add_heat(e[2], h_plus);
                    }
                  state.tangential_traction   = tau;
                  state.tangential_separation = n > 0 ? dt + slip / n : dt;
                  minus.master = plus.master = invalid;
                  minus.tau = plus.tau = 0;
                }
              double       tn, tt;
              const double work = w * law.traction(dn, dt, state, tn, tt);
              if (tn != 0.)
                {
                  ++n_closed_pairs;
                  max_penetration = std::max(max_penetration, -dn);
                  const double fx = w * (tn * nx + tt * tx);
                  const double fy = w * (tn * ny + tt * ty);
                  f[e[0]] += fx;
                  f[e[1]] += fy;
                  f[e[2]] -= fx;
                  f[e[3]] -= fy;
                  if (with_energy)
                    stored +=
                      w * law.stored_energy(dn, state.tangential_traction);
                }
              if (work > 0.)
                {
                  book(type, work);
                  double h_minus, h_plus;
                  partition.split(work,
                                  pair_phase[2 * r],
                                  pair_phase[2 * r + 1],
                                  h_minus,
                                  h_plus);
                  add_heat(e[0], h_minus);
                  add_heat(e[2], h_plus);
                }
            }
        }
    }

    void
    ContactSurfaces::slave_forces(const double *u,
                                  double       *f,
                                  const bool    with_energy)
    {
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          Slave &v = slaves[s];
          if (v.pair != invalid && !(pair_flags[v.pair] & released_flag))
            continue;
          ++n_active_slaves;
          const double xs = v.X[0] + u[v.dofs[0]], ys = v.X[1] + u[v.dofs[1]];
          // Outward normal of the slave's own surface (unnormalized).
          const Segment &own = segments[v.segment];
          const double   onx =
            (own.X[3] + u[own.dofs[3]]) - (own.X[1] + u[own.dofs[1]]);
          const double ony =
            -((own.X[2] + u[own.dofs[2]]) - (own.X[0] + u[own.dofs[0]]));

          // The closest facing segment (distance to its closest point); the
          // slave penetrates when it lies behind that segment, within its
          // ends. Judging penetration against the closest surface point,
          // not against every segment the slave is behind, keeps a node
          // near a corner or a crack junction from "finding" a segment
          // several micrometres behind it whose line it has crossed far
          // from the material.
          unsigned int best = invalid;
          double best_gap = 0, best_xi = 0, best_shift = 0, bx1 = 0, by1 = 0,
                 bex = 0, bey = 0,
                 best_distance = std::numeric_limits<double>::max();
          for (const Candidate &c : candidates[s])
            {
              const Segment &m  = segments[c.segment];
              const double   x1 = m.X[0] + u[m.dofs[0]] + c.shift;
              const double   y1 = m.X[1] + u[m.dofs[1]];
              const double   ex = m.X[2] + u[m.dofs[2]] + c.shift - x1;
              const double   ey = m.X[3] + u[m.dofs[3]] - y1;
              // Outward normal of the segment: right normal of e.
              if (onx * ey - ony * ex >= 0.)
                continue; // not facing the slave's surface
              const double l2 = ex * ex + ey * ey;
              const double rx = xs - x1, ry = ys - y1;
              const double xi = (rx * ex + ry * ey) / l2;
              const double xc = std::min(1., std::max(0., xi));
              const double dx = rx - xc * ex, dy = ry - xc * ey;
              const double gap = (rx * ey - ry * ex) / std::sqrt(l2);
              // distance, and among equally close segments (a shared end)
              // the one the slave projects into
              const double distance =
                dx * dx + dy * dy +
                (xi < -xi_tolerance || xi > 1 + xi_tolerance ? 1e-12 * l2 : 0.);
              if (distance < best_distance)
                {
                  best_distance = distance;
                  best          = c.segment;
                  best_gap      = gap;
                  best_xi       = xi;
                  best_shift    = c.shift;
                  bx1           = x1;
                  by1           = y1;
                  bex           = ex;
                  bey           = ey;
                }
            }
          if (best != invalid &&
              (best_xi < -xi_tolerance || best_xi > 1 + xi_tolerance ||
               best_gap >= 0. || best_gap < -margin))
            best = invalid;

          const double W = 0.5 * v.weight;
          if (best == invalid)
            {
              if (v.master != invalid)
                {
                  const unsigned int type =
                    Cohesive::interface_type(v.phase, segments[v.master].phase);
                  double       tn, tt;
                  const double work =
                    W *
                    laws.law(type).traction_increment(0., 0., v.tau, tn, tt);
                  if (work > 0.)
                    {
                      book(type, work);
                      add_heat(v.dofs[0], work);
                    }
                  v.master = invalid;
                }
              v.tau         = 0;
              v.offset      = 0;
              v.penetration = 0;
              continue;
            }

          const double l  = std::sqrt(bex * bex + bey * bey);
          const double tx = bex / l, ty = bey / l;
          // Tangential slip of the slave relative to the material point it
          // touched in the last step, both in the current configuration.
          double slip = 0;
          if (v.master != invalid)
            {
              const Segment &o  = segments[v.master];
              const double   cx = (1 - v.xi) * (o.X[0] + u[o.dofs[0]]) +
                                v.xi * (o.X[2] + u[o.dofs[2]]) + v.shift;
              const double cy = (1 - v.xi) * (o.X[1] + u[o.dofs[1]]) +
                                v.xi * (o.X[3] + u[o.dofs[3]]);
              slip = (bx1 + best_xi * bex - cx) * tx +
                     (by1 + best_xi * bey - cy) * ty;
            }
          // A slave that enters contact already behind the segment (its
          // node pair slid with the faces only approximately in contact, or
          // it comes from a far side), or that passes a kink of the master
          // surface onto a segment it is deeper behind, would be pushed out
          // with penalty energy made from nothing. The resisted penetration
          // g - offset therefore starts where it was (zero on first
          // contact, the last one on a change of segment); the offset
          // shrinks as the slave comes out, so the stored energy
          // 0.5 k (g - offset)^2 never jumps.
          if (v.master == invalid)
            v.offset = best_gap;
          else if (best != v.master)
            v.offset = std::min(0., best_gap - v.penetration);
          v.offset                = std::min(0., std::max(v.offset, best_gap));
          const double g          = best_gap - v.offset;
          v.penetration           = g;
          const double       xi   = std::min(1., std::max(0., best_xi));
          const Segment     &m    = segments[best];
          const unsigned int type = Cohesive::interface_type(v.phase, m.phase);
          const FrictionLaw &law  = laws.law(type);
          double             tn, tt;
          const double       work =
            W * law.traction_increment(g, -slip, v.tau, tn, tt);
          v.master = best;
          v.xi     = best_xi;
          v.shift  = best_shift;
          ++n_closed_slaves;
          max_penetration = std::max(max_penetration, -best_gap);

          // n = -n_out = (-t_y, t_x): from the slave towards the segment's
          // material, the minus-to-plus direction of the pair convention.
          const double nx = -ty, ny = tx;
          const double fx = W * (tn * nx + tt * tx);
          const double fy = W * (tn * ny + tt * ty);
          f[v.dofs[0]] += fx;
          f[v.dofs[1]] += fy;
          f[m.dofs[0]] -= (1 - xi) * fx;
          f[m.dofs[1]] -= (1 - xi) * fy;
          f[m.dofs[2]] -= xi * fx;
          f[m.dofs[3]] -= xi * fy;
          if (with_energy)
            stored += W * law.stored_energy(g, v.tau);
          if (work > 0.)
            {
              book(type, work);
              double h_slave, h_master;
              partition.split(work, v.phase, m.phase, h_slave, h_master);
              add_heat(v.dofs[0], h_slave);
              add_heat(m.dofs[0], (1 - xi) * h_master);
              add_heat(m.dofs[2], xi * h_master);
            }
        }
    }

    void
    ContactSurfaces::add_forces(const double *u,
                                double       *f,
                                const bool    with_energy)
    {
      friction       = FrictionLedger();
      stored         = 0;
      n_closed_pairs = n_active_slaves = n_closed_slaves = 0;
      max_penetration                                    = 0;
      if (heat_wanted)
        node_heat.clear();
      if (!active())
        return;
      register_pending(u);
      if (max_motion(u) > 0.5 * margin)
        rebuild_search(u);
      pair_forces(u, f, with_energy);
      slave_forces(u, f, with_energy);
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

    const FrictionState &
    ContactSurfaces::pair_state(const unsigned int face,
                                const unsigned int pair) const
    {
      const auto it = face_index.find(face);
      AssertThrow(it != face_index.end(),
                  dealii::ExcMessage("Contact: face not registered."));
      return pair_states[2 * it->second + pair];
    }

    bool
    ContactSurfaces::pair_released(const unsigned int face,
                                   const unsigned int pair) const
    {
      const auto it = face_index.find(face);
      return it != face_index.end() &&
             (pair_flags[2 * it->second + pair] & released_flag);
    }
  } // namespace Contact
} // namespace pbx
