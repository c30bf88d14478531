#include <pbx/cohesive/cohesive_forces.h>
#include <pbx/cohesive/face_frame.h>

#include <algorithm>

namespace pbx
{
  namespace Cohesive
  {
    std::array<double, n_interface_types>
    CohesiveForces::initialize(const Mesh::FlatMesh &mesh,
                               const CohesiveLaws   &laws)
    {
      lambda_max.assign(2 * mesh.n_faces, 0);
      previous_dn.assign(2 * mesh.n_faces, 0);
      excess_traction.assign(2 * mesh.n_faces, 0);
      turned_over.assign(mesh.n_faces, 0);
      released.assign(2 * mesh.n_faces, held);
      failures.clear();
      // A pre-cracked specimen: faces failed at t = 0.
      std::array<double, n_interface_types> initial{};
      for (unsigned int k = 0; k < mesh.n_faces; ++k)
        {
          const double *X = &mesh.face_vertices[4 * k];
          if (!laws.initially_failed(0.5 * (X[0] + X[2]), 0.5 * (X[1] + X[3])))
            continue;
          lambda_max[2 * k] = lambda_max[2 * k + 1] = 1.;
          initial[mesh.face_type[k]] +=
            2 * mesh.face_weight[k] *
            laws.law(mesh.face_type[k]).dissipated_energy(1.);
          for (unsigned int pair = 0; pair < 2; ++pair)
            failures.emplace_back(k, pair);
        }
      return initial;
    }

    void
    CohesiveForces::watch_damage(const Mesh::FlatMesh &mesh,
                                 const CohesiveLaws   &laws,
                                 const double          separation)
    {
      for (unsigned int t = 0; t < n_interface_types; ++t)
        {
          const auto &p = laws.law(t).parameters();
          watch_lambda[t] =
            separation / std::max(p.critical_normal_separation,
                                  p.critical_tangential_separation);
        }
      watched.clear();
      damaged.clear();
      for (unsigned int k = 0; k < mesh.n_faces; ++k)
        if (!(std::max(lambda_max[2 * k], lambda_max[2 * k + 1]) >
              watch_lambda[mesh.face_type[k]]))
          watched.push_back(k);
    }

    void
    CohesiveForces::find_damaged(const Mesh::FlatMesh &mesh)
    {
      damaged.clear();
      // lambda_max never falls: a face reported stays reported, and what is
      // left is the faces in order.
      std::size_t n = 0;
      for (const unsigned int k : watched)
        {
          if (std::max(lambda_max[2 * k], lambda_max[2 * k + 1]) >
              watch_lambda[mesh.face_type[k]])
            damaged.push_back(k);
          else
            watched[n++] = k;
        }
      watched.resize(n);
    }

    namespace
    {
      /** Faces evaluated side by side before their forces are added. While
       * a block's displacements are copied, the entries of u and f of the
       * next block's nodes are asked of the cache (doc/benchmark.md). */
      constexpr unsigned int block_size = 64;

      /**
       * The forces of a block of faces as if each had both pairs on the
       * elastic branch of the law or softening (in blocks with a damaged
       * pair; in the others on the elastic branch only), computed in SIMD
       * lanes by the operations of FaceFrame and BilinearLaw::traction(),
       * with the states they leave, and which faces really do and are
       * neither short nor turned over: add_forces() adds those from here
       * (unless a damaged pair crosses Delta_n = 0 or has an excess traction
       * left) and evaluates the others one by one: pairs that fail, cross
       * or turn over, and short faces.
       */
      struct FaceBlock
      {
        alignas(64) double fx[2][block_size];
        alignas(64) double fy[2][block_size];
        alignas(64) double gx[block_size];
        alignas(64) double gy[block_size];
        alignas(64) double dn[2][block_size];
        alignas(64) double recoverable[2][block_size];
        /** The states the pairs leave (blocks with a damaged pair only: a
         * pair may soften there). */
        alignas(64) double new_state[2][block_size];
        /** 1 for a face whose pairs are on the elastic branch or soften
         * (and may be added from here), 0 for the others. */
        alignas(64) unsigned char settled[block_size];
        /** 1 for a face with a damaged pair that has not failed. */
        alignas(64) unsigned char damaged[block_size];
        /** 1 for a failed pair held in compression, not being released:
         * T_n = K0 min(Delta_n, 0), T_t = 0. */
        alignas(64) unsigned char held_failed[2][block_size];
        /** Whether any face of the block has a damaged pair. */
        bool any_damaged = false;
        /** The faces' displacements, tangents and states, copied to
         * contiguous arrays first: the SIMD loop then has no gathers,
         * which cost more than the scalar loads. */
        alignas(64) double ud[8][block_size];
        alignas(64) double reference[2][block_size];
        alignas(64) double state[2][block_size];
        /** Delta_n of the last evaluation, and 1 where no excess traction
         * is left: a pair that crosses Delta_n = 0 or has an excess to work
         * off is the general path's. Copied here so that they stream, not
         * read face by face (a cache miss each where few faces need them). */
        alignas(64) double previous[2][block_size];
        alignas(64) unsigned char no_excess[2][block_size];

        /**
         * @p hold: whether failed pairs are held in compression; then a
         * failed pair whose entry of @p released is 0 (CohesiveForces::held)
         * is held still. @p f is only prefetched.
         */
        void
        evaluate(const Mesh::FlatMesh            &mesh,
                 const BilinearLaw::ElasticRange *ranges,
                 const double                    *lambda_max,
                 const unsigned char             *turned_over,
                 const bool                       hold,
                 const unsigned char             *released,
                 const double                    *previous_dn,
                 const double                    *excess_traction,
                 const double                    *u,
                 const double                    *f,
                 const unsigned int               first,
                 const unsigned int               n)
        {
          const unsigned int *dofs     = &mesh.face_dofs[8 * first];
          const double       *tangents = &mesh.face_tangent[2 * first];
          const double        eta0 =
            std::min({ranges[0].eta0, ranges[1].eta0, ranges[2].eta0});
          any_damaged     = false;
          bool any_failed = false;
          // the next block's faces (their nodes' x entries; y lies three
          // entries on, mostly in the same cache line)
          const unsigned int n_next =
            first + n < mesh.n_faces ? std::min(n, mesh.n_faces - (first + n)) :
                                       0;
          for (unsigned int i = 0; i < n; ++i)
            {
              const unsigned int *d = dofs + 8 * i;
              if (i < n_next)
                for (unsigned int j = 0; j < 8; j += 2)
                  {
                    __builtin_prefetch(u + d[8 * n + j], 0);
                    __builtin_prefetch(f + d[8 * n + j], 1);
                  }
              for (unsigned int j = 0; j < 8; ++j)
                ud[j][i] = u[d[j]];
              const std::size_t k = 2 * std::size_t(first + i);
              damaged[i]          = 0;
              for (unsigned int p = 0; p < 2; ++p)
                {
                  reference[p][i] = tangents[2 * i + p];
                  state[p][i]     = lambda_max[k + p];
                  damaged[i] |= state[p][i] > eta0 && state[p][i] < 1.;
                  any_failed |= state[p][i] >= 1.;
                }
              any_damaged |= damaged[i];
            }
          // a pair damaged, or failed and held
          const bool beyond = any_damaged || (hold && any_failed);
          if (beyond)
            for (unsigned int i = 0; i < n; ++i)
              for (unsigned int p = 0; p < 2; ++p)
                {
                  const std::size_t k = 2 * std::size_t(first + i) + p;
                  held_failed[p][i] =
                    hold && state[p][i] >= 1. && released[k] == 0;
                  previous[p][i]  = previous_dn[k];
                  no_excess[p][i] = excess_traction[k] == 0;
                }
          // Blocks with a damaged pair in lanes where pairs may soften;
          // the others in lanes of the elastic branch that need no
          // division, and those with every pair undamaged without the
          // checks of crossings.
          if (any_damaged)
            evaluate_lanes<false, true>(mesh, ranges, turned_over, first, n);
          else if (beyond)
            evaluate_lanes<true, true>(mesh, ranges, turned_over, first, n);
          else
            evaluate_lanes<true, false>(mesh, ranges, turned_over, first, n);
        }

        template <bool undamaged, bool crossings>
        void
        evaluate_lanes(const Mesh::FlatMesh            &mesh,
                       const BilinearLaw::ElasticRange *ranges,
                       const unsigned char             *turned_over,
                       const unsigned int               first,
                       const unsigned int               n)
        {
          const double                   *weights = &mesh.face_weight[first];
          const unsigned char            *types   = &mesh.face_type[first];
          const unsigned char            *turned  = turned_over + first;
          const BilinearLaw::ElasticRange r0 = ranges[0], r1 = ranges[1],
                                          r2 = ranges[2];
#pragma omp simd
          for (unsigned int i = 0; i < n; ++i)
            {
              const unsigned int t = types[i];
              // ranges[t] without a gather
              const auto of_type =
                [t](const double a, const double b, const double c) {
                  return t == 0 ? a : t == 1 ? b : c;
                };
              const BilinearLaw::ElasticRange r = {
                of_type(r0.inv_dnc, r1.inv_dnc, r2.inv_dnc),
                of_type(r0.inv_dtc, r1.inv_dtc, r2.inv_dtc),
                of_type(r0.k0, r1.k0, r2.k0),
                of_type(r0.maximum_traction,
                        r1.maximum_traction,
                        r2.maximum_traction),
                of_type(r0.dnc_over_dtc, r1.dnc_over_dtc, r2.dnc_over_dtc),
                of_type(r0.eta0, r1.eta0, r2.eta0),
                of_type(r0.undamaged_secant,
                        r1.undamaged_secant,
                        r2.undamaged_secant)};
              const double T[2] = {reference[0][i], reference[1][i]};
              const double w    = weights[i];
              const double u0 = ud[0][i], u1 = ud[1][i], u2 = ud[2][i],
                           u3 = ud[3][i], u4 = ud[4][i], u5 = ud[5][i],
                           u6 = ud[6][i], u7 = ud[7][i];
              const FaceFrame frame(T[0], T[1], u0, u1, u2, u3, u4, u5, u6, u7);
              const double    tx = frame.tx, ty = frame.ty, nx = frame.nx,
                           ny = frame.ny, inv_length = frame.inv_length;
              // (& rather than &&: no branches in the lanes)
              bool fast = (turned[i] == 0) &
                          !FaceFrame::sides_turned_over(T[0],
                                                        T[1],
                                                        u0,
                                                        u1,
                                                        u2,
                                                        u3,
                                                        u4,
                                                        u5,
                                                        u6,
                                                        u7) &
                          !(inv_length * w > 1.);
              double     moment = 0;
              const auto pair   = [&](const unsigned int p,
                                    const double       minus_x,
                                    const double       minus_y,
                                    const double       plus_x,
                                    const double       plus_y)
                __attribute__((always_inline))
              {
                // FaceFrame::separation()
                const double jx = plus_x - minus_x;
                const double jy = plus_y - minus_y;
                const double dn = jx * nx + jy * ny;
                const double dt = jx * tx + jy * ty;
                double       tn, tt;
                bool         on_branch;
                if constexpr (undamaged)
                  on_branch = BilinearLaw::undamaged_traction(r,
                                                              state[p][i],
                                                              dn,
                                                              dt,
                                                              tn,
                                                              tt);
                else
                  on_branch = BilinearLaw::branch_traction(r,
                                                           state[p][i],
                                                           dn,
                                                           dt,
                                                           tn,
                                                           tt,
                                                           new_state[p][i]);
                if (crossings)
                  {
                    // a failed pair held in compression: K0 continued
                    const bool compression = held_failed[p][i] != 0;
                    tn   = compression ? r.k0 * std::min(dn, 0.) : tn;
                    tt   = compression ? 0. : tt;
                    fast = fast & (on_branch | compression);
                    // no crossing of Delta_n = 0 by a damaged or failed
                    // pair, no excess left (an undamaged pair has none)
                    fast = fast & (no_excess[p][i] != 0) &
                           ((state[p][i] <= r.eta0) |
                            ((previous[p][i] < 0) == (dn < 0)));
                  }
                else
                  fast = fast & on_branch;
                // FaceFrame::add_pair_force()
                fx[p][i] = w * (tn * nx + tt * tx);
                fy[p][i] = w * (tn * ny + tt * ty);
                moment += w * (tt * dn - tn * dt);
                this->dn[p][i]    = dn;
                recoverable[p][i] = 0.5 * w * (tn * dn + tt * dt);
              };
              pair(0, u0, u1, u2, u3);
              pair(1, u4, u5, u6, u7);
              // FaceFrame::add_moment()
              gx[i]      = 0.5 * moment * inv_length * nx;
              gy[i]      = 0.5 * moment * inv_length * ny;
              settled[i] = fast;
            }
        }
      };
    } // namespace

    template <bool with_energy, bool one_by_one>
    CohesiveForces::StepEnergies
    CohesiveForces::add_forces(const Mesh::FlatMesh &mesh,
                               const CohesiveLaws   &laws,
                               const double         *u,
                               double               *f)
    {
      failures.clear();
      stiffest = {invalid_face, 0.};
      StepEnergies              e;
      const unsigned int        n_faces = mesh.n_faces;
      BilinearLaw::ElasticRange ranges[n_interface_types];
      for (unsigned int t = 0; t < n_interface_types; ++t)
        ranges[t] = laws.law(t).elastic_range();
      static_assert(held == 0, "FaceBlock::evaluate() reads held as 0");
      FaceBlock block;
      for (unsigned int first = 0; first < n_faces; first += block_size)
        {
          const unsigned int n_block = std::min(block_size, n_faces - first);
          if (one_by_one)
            std::fill(block.settled, block.settled + n_block, 0);
          else
            block.evaluate(mesh,
                           ranges,
                           lambda_max.data(),
                           turned_over.data(),
                           hold_failed,
                           released.data(),
                           previous_dn.data(),
                           excess_traction.data(),
                           u,
                           f,
                           first,
                           n_block);
          for (unsigned int k = first; k < first + n_block; ++k)
            {
              const unsigned int i = k - first;
              // (A damaged or held failed pair with an excess traction left
              // to work off, or that crosses Delta_n = 0, is the general
              // path's: FaceBlock.)
              const bool settled = block.settled[i];
              if (settled)
                {
                  // What the loop below does for such a face (no excess, no
                  // crossing, no failure, no short face: pairs elastic or
                  // softening), with its numbers.
                  // Each entry of f is loaded and stored once: the pair
                  // force, then half the moment, added in the order of
                  // FaceFrame::add_pair_force() and add_moment().
                  const unsigned int *d  = &mesh.face_dofs[8 * k];
                  previous_dn[2 * k]     = block.dn[0][i];
                  previous_dn[2 * k + 1] = block.dn[1][i];
                  if (block.any_damaged)
                    {
                      // (a pair may have softened)
                      lambda_max[2 * k]     = block.new_state[0][i];
                      lambda_max[2 * k + 1] = block.new_state[1][i];
                    }
                  if (with_energy)
                    {
                      e.recoverable += block.recoverable[0][i];
                      e.recoverable += block.recoverable[1][i];
                    }
                  const double fx0 = block.fx[0][i], fy0 = block.fy[0][i];
                  const double fx1 = block.fx[1][i], fy1 = block.fy[1][i];
                  const double gx = block.gx[i], gy = block.gy[i];
                  f[d[0]] = (f[d[0]] + fx0) + gx; // a-
                  f[d[1]] = (f[d[1]] + fy0) + gy;
                  f[d[2]] = (f[d[2]] - fx0) + gx; // a+
                  f[d[3]] = (f[d[3]] - fy0) + gy;
                  f[d[4]] = (f[d[4]] + fx1) - gx; // b-
                  f[d[5]] = (f[d[5]] + fy1) - gy;
                  f[d[6]] = (f[d[6]] - fx1) - gx; // b+
                  f[d[7]] = (f[d[7]] - fy1) - gy;
                  continue;
                }
              double *state = &lambda_max[2 * k];
              if (turned_over[k] || (BilinearLaw::failed(state[0]) &&
                                     BilinearLaw::failed(state[1]) &&
                                     !carries_compression(2 * k) &&
                                     !carries_compression(2 * k + 1)))
                continue; // failed and let go: contact's business
              const unsigned int *d                 = &mesh.face_dofs[8 * k];
              const double       *reference_tangent = &mesh.face_tangent[2 * k];
              const FaceFrame     frame(u, d, reference_tangent);
              const BilinearLaw  &law = laws.law(mesh.face_type[k]);
              const double        w   = mesh.face_weight[k];
              if (FaceFrame::sides_turned_over(u, d, reference_tangent))
                {
                  turn_over(k, frame, law, w, u, d, e);
                  continue;
                }
              // A face shorter than half its length is watched for collapse.
              const bool short_face = frame.inv_length * w > 1.;
              double     traction = 0, separation = 0;
              double     moment = 0;
              for (unsigned int pair = 0; pair < 2; ++pair)
                {
                  double dn, dt, tn, tt;
                  frame.separation(u, d, pair, dn, dt);
                  const std::size_t j         = 2 * std::size_t(k) + pair;
                  const double      old_state = state[pair];
                  law.traction(dn, dt, state[pair], tn, tt);
                  // A failed pair held in compression: K0 continued.
                  const bool compression_branch =
                    BilinearLaw::failed(state[pair]) && carries_compression(j);
                  if (compression_branch)
                    tn = law.compression_stiffness() * std::min(dn, 0.);
                  const double law_tn = tn;
                  double      &dn_old = previous_dn[j];
                  double      &excess = excess_traction[j];
                  // The excess of the last evaluation does its second half of
                  // work over this step.
                  if (excess != 0)
                    {
                      e.crossing_loss += 0.5 * w * excess * (dn - dn_old);
                      excess = 0;
                    }
                  if (compression_branch && released[j] == releasing)
                    {
                      // Released to node-to-segment contact since the last
                      // evaluation: the energy it holds goes with it.
                      e.released += release_energy(law, w, dn_old, dn);
                      released[j] = let_go;
                      dn_old      = dn;
                      continue;
                    }
                  if (old_state > law.parameters().eta0 &&
                      (!BilinearLaw::failed(state[pair]) ||
                       compression_branch) &&
                      (dn_old < 0) != (dn < 0))
                    {
                      // Crossing Delta_n = 0 with the law's tractions would
                      // lose w (K0 - K_s) |dn_old dn| / 2 on closing and create
                      // as much on opening, with K_s of the state on the
                      // tension side.
                      const double jump = law.compression_stiffness() -
                                          law.tension_secant_stiffness(
                                            dn < 0 ? old_state : state[pair]);
                      const double kink = 0.5 * w * jump * dn_old * dn;
                      if (dn < 0)
                        e.crossing_loss -= kink;
                      else
                        {
                          // Opening: the compression branch once more, whose
                          // excess over the law works over this step and the
                          // next.
                          tn     = law.compression_stiffness() * dn;
                          excess = tn - law_tn;
                          e.crossing_loss +=
                            kink + 0.5 * w * excess * (dn - dn_old);
                        }
                    }
                  dn_old = dn;
                  if (!BilinearLaw::failed(old_state) &&
                      BilinearLaw::failed(state[pair]))
                    {
                      // Held, the compression energy stays in the face.
                      if (!compression_branch)
                        e.released += w * law.compression_energy(dn);
                      failures.emplace_back(k, pair);
                    }
                  if (short_face)
                    {
                      traction =
                        std::max(traction, std::abs(tn) + std::abs(tt));
                      separation =
                        std::max(separation, std::abs(dn) + std::abs(dt));
                    }
                  moment += frame.add_pair_force(f, d, pair, w, tn, tt, dn, dt);
                  if (with_energy)
                    e.recoverable += 0.5 * w * (law_tn * dn + tt * dt);
                }
              frame.add_moment(f, d, moment);
              // The moment's stiffness against the penalty's.
              if (short_face)
                {
                  const double ratio = traction * frame.inv_length *
                                       (1 + separation * frame.inv_length) /
                                       law.compression_stiffness();
                  if (ratio > stiffest.second)
                    stiffest = {k, ratio};
                }
            }
        }
      if (!watched.empty())
        find_damaged(mesh);
      return e;
    }

    void
    CohesiveForces::turn_over(const unsigned int  k,
                              const FaceFrame    &frame,
                              const BilinearLaw  &law,
                              const double        w,
                              const double       *u,
                              const unsigned int *d,
                              StepEnergies       &e)
    {
      // (A face whose two pairs had failed, held in compression, only
      // lets them go: it failed before.)
      turned_over[k] = !(BilinearLaw::failed(lambda_max[2 * k]) &&
                         BilinearLaw::failed(lambda_max[2 * k + 1]));
      for (unsigned int pair = 0; pair < 2; ++pair)
        {
          double      &state = lambda_max[2 * k + pair];
          double       dn, dt, tn, tt;
          double      &excess    = excess_traction[2 * k + pair];
          const double old_state = state;
          const double dn_old    = previous_dn[2 * k + pair];
          frame.separation(u, d, pair, dn, dt);
          // The excess of the last evaluation still does its second half of
          // work.
          if (excess != 0)
            {
              e.crossing_loss +=
                0.5 * w * excess * (dn - previous_dn[2 * k + pair]);
              excess = 0;
            }
          previous_dn[2 * k + pair] = dn;
          if (BilinearLaw::failed(old_state))
            {
              // A held failed pair's compression energy goes too.
              if (carries_compression(2 * k + pair))
                {
                  e.released += release_energy(law, w, dn_old, dn);
                  released[2 * k + pair] = let_go;
                }
              continue;
            }
          // The energy the pair holds at u, as the ledger counts it; the
          // state advances as in any evaluation, so that what the pair has
          // dissipated up to u is in its fracture energy.
          law.traction(dn, dt, state, tn, tt);
          e.released += BilinearLaw::failed(state) ?
                          w * law.compression_energy(dn) :
                          0.5 * w * (tn * dn + tt * dt);
          released[2 * k + pair] = let_go;
          failures.emplace_back(k, pair);
        }
    }

    template CohesiveForces::StepEnergies
    CohesiveForces::add_forces<true>(const Mesh::FlatMesh &,
                                     const CohesiveLaws &,
                                     const double *,
                                     double *);
    template CohesiveForces::StepEnergies
    CohesiveForces::add_forces<false>(const Mesh::FlatMesh &,
                                      const CohesiveLaws &,
                                      const double *,
                                      double *);
    template CohesiveForces::StepEnergies
    CohesiveForces::add_forces<true, true>(const Mesh::FlatMesh &,
                                           const CohesiveLaws &,
                                           const double *,
                                           double *);

    std::array<double, n_interface_types>
    CohesiveForces::fracture_energy(const Mesh::FlatMesh &mesh,
                                    const CohesiveLaws   &laws) const
    {
      std::array<double, n_interface_types> e{};
      for (unsigned int k = 0; k < mesh.n_faces; ++k)
        {
          const BilinearLaw &law = laws.law(mesh.face_type[k]);
          e[mesh.face_type[k]] +=
            mesh.face_weight[k] *
            (law.dissipated_energy(lambda_max[2 * k]) +
             law.dissipated_energy(lambda_max[2 * k + 1]));
        }
      return e;
    }

    std::array<unsigned int, n_interface_types>
    CohesiveForces::count_failed(const Mesh::FlatMesh &mesh) const
    {
      std::array<unsigned int, n_interface_types> n{};
      for (unsigned int k = 0; k < mesh.n_faces; ++k)
        if (face_failed(k))
          ++n[mesh.face_type[k]];
      return n;
    }

    unsigned int
    CohesiveForces::count_turned_over() const
    {
      return std::count(turned_over.begin(), turned_over.end(), 1);
    }

    void
    CohesiveForces::save(Checkpoint::Writer &writer) const
    {
      writer.put(lambda_max);
      writer.put(previous_dn);
      writer.put(excess_traction);
      writer.put(turned_over);
      writer.put(released);
      writer.put(failures);
      writer.put(stiffest);
      writer.put(watched);
      writer.put(watch_lambda);
      writer.put(damaged);
    }

    void
    CohesiveForces::load(Checkpoint::Reader &reader)
    {
      reader.get_same_size(lambda_max);
      reader.get_same_size(previous_dn);
      reader.get_same_size(excess_traction);
      reader.get_same_size(turned_over);
      reader.get_same_size(released);
      reader.get(failures);
      reader.get(stiffest);
      reader.get(watched);
      reader.get(watch_lambda);
      reader.get(damaged);
    }
  } // namespace Cohesive
} // namespace pbx
