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

    namespace
    {
      /** Faces ahead whose nodes the face loop asks the cache for: the
       * nodes of a face's plus side lie far from those of its minus side
       * in the vectors, and their loads stalled the loop. */
      constexpr unsigned int prefetch_distance = 8;
    } // namespace

    template <bool with_energy>
    CohesiveForces::StepEnergies
    CohesiveForces::add_forces(const Mesh::FlatMesh &mesh,
                               const CohesiveLaws   &laws,
                               const double         *u,
                               double               *f)
    {
      failures.clear();
      stiffest = {invalid_face, 0.};
      StepEnergies       e;
      const unsigned int n_faces = mesh.n_faces;
      for (unsigned int k = 0; k < n_faces; ++k)
        {
          if (k + prefetch_distance < n_faces)
            {
              const unsigned int *ahead =
                &mesh.face_dofs[8 * (k + prefetch_distance)];
              for (unsigned int i = 0; i < 8; i += 2)
                {
                  __builtin_prefetch(u + ahead[i]);
                  __builtin_prefetch(f + ahead[i], 1);
                }
            }
          double *state = &lambda_max[2 * k];
          if (turned_over[k] ||
              (BilinearLaw::failed(state[0]) && BilinearLaw::failed(state[1])))
            continue; // failed: contact's business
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
              const double old_state = state[pair];
              law.traction(dn, dt, state[pair], tn, tt);
              const double law_tn = tn;
              double      &dn_old = previous_dn[2 * k + pair];
              double      &excess = excess_traction[2 * k + pair];
              // The excess of the last evaluation does its second half of
              // work over this step.
              if (excess != 0)
                {
                  e.crossing_loss += 0.5 * w * excess * (dn - dn_old);
                  excess = 0;
                }
              if (old_state > law.parameters().eta0 &&
                  !BilinearLaw::failed(state[pair]) && (dn_old < 0) != (dn < 0))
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
                  e.released += w * law.compression_energy(dn);
                  failures.emplace_back(k, pair);
                }
              if (short_face)
                {
                  traction = std::max(traction, std::abs(tn) + std::abs(tt));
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
      turned_over[k] = 1;
      for (unsigned int pair = 0; pair < 2; ++pair)
        {
          double      &state = lambda_max[2 * k + pair];
          double       dn, dt, tn, tt;
          double      &excess    = excess_traction[2 * k + pair];
          const double old_state = state;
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
            continue;
          // The energy the pair holds at u, as the ledger counts it; the
          // state advances as in any evaluation, so that what the pair has
          // dissipated up to u is in its fracture energy.
          law.traction(dn, dt, state, tn, tt);
          e.released += BilinearLaw::failed(state) ?
                          w * law.compression_energy(dn) :
                          0.5 * w * (tn * dn + tt * dt);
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
      writer.put(failures);
      writer.put(stiffest);
    }

    void
    CohesiveForces::load(Checkpoint::Reader &reader)
    {
      reader.get_same_size(lambda_max);
      reader.get_same_size(previous_dn);
      reader.get_same_size(excess_traction);
      reader.get_same_size(turned_over);
      reader.get(failures);
      reader.get(stiffest);
    }
  } // namespace Cohesive
} // namespace pbx
