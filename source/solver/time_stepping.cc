#include <pbx/contact/contact_surfaces.h>
#include <pbx/heat/temperature_field.h>
#include <pbx/solver/time_stepping.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace pbx
{
  namespace Solver
  {
    void
    StepSizeControl::initialize(const Mesh::FlatMesh      &flat_mesh,
                                const StableTimeStep      &reference,
                                const std::vector<double> &cell_omega2,
                                const double               initial_step,
                                const double               safety_factor)
    {
      mesh             = &flat_mesh;
      initial          = initial_step;
      safety           = safety_factor;
      omega2_cohesive  = std::isfinite(reference.cohesive) ?
                           4. / (reference.cohesive * reference.cohesive) :
                           0.;
      omega2_reference = cell_omega2;
      inverse_gradient2.resize(flat_mesh.n_cells);
      for (unsigned int c = 0; c < flat_mesh.n_cells; ++c)
        {
          const auto g       = flat_mesh.cell_gradients(c);
          double     largest = 0;
          for (unsigned int a = 0; a < 3; ++a)
            largest =
              std::max(largest,
                       g[2 * a] * g[2 * a] + g[2 * a + 1] * g[2 * a + 1]);
          inverse_gradient2[c] = 1. / largest;
        }
    }

    double
    choose_time_step(const std::string    &requested,
                     const double          safety_factor,
                     const double          end_time,
                     const double          maximum_steps,
                     const StableTimeStep &stable_step)
    {
      double dt = 0;
      if (requested == "auto")
        {
          // The largest step below the safety factor times the stable step
          // that divides the end time into whole steps.
          dt = safety_factor * stable_step.combined;
          dt = end_time / std::ceil(end_time / dt * (1 - 1e-12));
        }
      else
        {
          dt = dealii::Utilities::string_to_double(requested);
          std::ostringstream s;
          s << "Time/Time step = " << dt
            << " s exceeds the stable step of this mesh, "
            << stable_step.combined << " s (bulk limit " << stable_step.bulk
            << " s, cohesive limit " << stable_step.cohesive
            << " s). Use a step below " << stable_step.combined
            << " s or 'auto'.";
          AssertThrow(dt <= stable_step.combined, dealii::ExcMessage(s.str()));
        }
      {
        const double       n_estimated = std::ceil(end_time / dt * (1 - 1e-12));
        std::ostringstream s;
        if (requested == "auto")
          // The step is the mesh's own: what makes it small is a material.
          s << "Time/End time = " << end_time << " s takes about "
            << n_estimated << " steps of " << dt
            << " s, more than Time/Maximum steps = " << maximum_steps
            << ". The step is the stable one of this mesh, "
            << stable_step.combined << " s (bulk limit " << stable_step.bulk
            << " s, cohesive limit " << stable_step.cohesive
            << " s), times Time/Safety factor: check the moduli and "
               "densities of the phases (bulk) or the cohesive laws' "
               "stiffness, which Maximum traction, Eta0 and the critical "
               "separations set (cohesive; doc/theory.md), or raise "
               "Time/Maximum steps to insist.";
        else
          s << "Time/Time step = " << dt << " s: Time/End time = " << end_time
            << " s takes about " << n_estimated
            << " steps, more than Time/Maximum steps = " << maximum_steps
            << ". Use a larger step or 'auto', or raise Time/Maximum steps to "
               "insist.";
        AssertThrow(maximum_steps == 0 || n_estimated <= maximum_steps,
                    dealii::ExcMessage(s.str()));
      }
      return dt;
    }

    TimeStepping::TimeStepping(const MPI_Comm comm)
      : comm(comm)
    {}

    void
    TimeStepping::initialize(const Model               &parts,
                             const StableTimeStep      &reference,
                             const std::vector<double> &cell_omega2,
                             const double               step,
                             const double               safety)
    {
      model                      = parts;
      const Mesh::FlatMesh &mesh = *model.mesh;
      current_u.reinit(mesh.partitioner);
      current_v.reinit(mesh.partitioner);
      current_f.reinit(mesh.partitioner);
      if (model.contact)
        {
          contact_scratch.reinit(mesh.partitioner);
          for (unsigned int k = 0; k < mesh.top_dofs.size(); ++k)
            top_slot[mesh.top_dofs[k]] = k;
          for (unsigned int k = 0; k < mesh.bottom_dofs.size(); ++k)
            bottom_slot[mesh.bottom_dofs[k]] = k;
        }
      supports.initialize(mesh, model.side_length, model.element_size);
      top_reaction.assign(mesh.top_dofs.size(), 0);
      top_increment.assign(mesh.top_dofs.size(), 0);
      prescribed.assign(mesh.inverse_mass.size(), 0);
      for (const auto *dofs : {&mesh.fixed_dofs, &mesh.top_dofs})
        for (const unsigned int i : *dofs)
          prescribed[i] = 1;
      dt = step;
      step_control.initialize(mesh, reference, cell_omega2, dt, safety);
      stats.smallest_step = dt;

      // Initial forces (zero at rest, but computed for consistency).
      current_u.update_ghost_values();
      compute_forces<true>(dt);
      // The reaction at the start, m a_prescribed - f, as after every step:
      // the external work of the first step is the trapezoid from it. (From
      // 0 instead, the first step lost m a^2 dt^2 / 4 per top dof while the
      // ramp accelerates the impactor, an offset the ledger carried to the
      // end.)
      const double a_top = model.loading->acceleration(current_time);
      for (unsigned int k = 0; k < mesh.top_dofs.size(); ++k)
        {
          const unsigned int i = mesh.top_dofs[k];
          top_reaction[k] =
            mesh.mass.local_element(i) * a_top - current_f.local_element(i);
        }
    }

    void
    TimeStepping::advance_to(const double time)
    {
      while (current_time < time - 1e-9 * dt)
        make_one_step(current_time + 2 * dt >= time, time);
    }

    void
    TimeStepping::update_ghost_values()
    {
      current_u.update_ghost_values();
      current_v.update_ghost_values();
    }

    double
    TimeStepping::kinetic_energy() const
    {
      // The velocities either side of step n, v_n -+ dt/2 M^-1 f_n: their
      // product is what the central-difference step keeps, so that the
      // work of the forces and of the contact and support impulses matches
      // its change exactly (theory.md). The square of v_n alone carries
      // dt^2 |f|^2 / (8 m) more wherever an impulse, not the forces, keeps
      // a node from accelerating: at every node a closed crack or a support
      // holds.
      const double *v       = current_v.begin();
      const double *inverse = model.mesh->inverse_mass.data();
      double        kinetic = 0;
      for (std::size_t i = 0; i < prescribed.size(); ++i)
        kinetic += 0.5 * v[i] * v[i] / inverse[i];
      return kinetic - last_step * last_step / 8 * free_force_norm() -
             step_change_energy;
    }

    double
    TimeStepping::free_force_norm() const
    {
      const double *f       = current_f.begin();
      const double *inverse = model.mesh->inverse_mass.data();
      double        sum     = 0;
      for (std::size_t i = 0; i < prescribed.size(); ++i)
        if (!prescribed[i])
          sum += f[i] * f[i] * inverse[i];
      return sum;
    }

    double
    TimeStepping::top_force() const
    {
      double force_y = 0;
      for (const double r : top_reaction)
        force_y += r;
      supports.add_mean_force(force_y);
      return force_y;
    }

    double
    TimeStepping::bottom_force() const
    {
      // m a = f + r with a = 0
      double force_y = 0;
      for (const unsigned int i : model.mesh->bottom_dofs)
        force_y -= current_f.local_element(i);
      return force_y + supports.anvil_mean_force();
    }

    // ---------------------------------------------------------------------
    // Forces: bulk cells, then cohesive faces
    // ---------------------------------------------------------------------

    template <bool with_energy>
    void
    TimeStepping::compute_forces(const double step)
    {
      const auto            start = std::chrono::steady_clock::now();
      const Mesh::FlatMesh &mesh  = *model.mesh;
      const double         *u     = current_u.begin();
      double               *f     = current_f.begin();
      // The cells write the owned entries (each dof is one cell's), the
      // faces add to them and to the ghost entries, zero here.
      std::fill(f + current_f.locally_owned_size(),
                f + current_f.locally_owned_size() +
                  current_f.get_partitioner()->n_ghost_indices(),
                0.);

      // Deformation gradient F = I + sum_a u_a (x) grad_X N_a per triangle,
      // and with it the largest bulk eigenvalue of the deformed cells, for
      // the step control (theory.md).
      const auto deformation = model.bulk_forces->update_deformation(
        mesh,
        u,
        [this](const unsigned int c0,
               const unsigned int n,
               const Lanes       *F,
               const Lanes *g) { return step_control.omega2(c0, n, F, g); });
      const unsigned int inverted_cell       = deformation.inverted_cell;
      const double       omega2              = deformation.omega2;
      worst_cell                             = deformation.worst_cell;
      constexpr unsigned int numbers_invalid = Material::BulkForces::invalid;

      // An inverted cell (det F <= 0, or not finite) ends the run on every
      // process, with where and when. One reduction per step, which also
      // tells every process whether any has contact to correct from the next
      // step on and gives the largest eigenvalue and the stiffest face
      // moment of the last evaluation (reported in summary.txt).
      const std::array<double, 3> local = {
        {double(int(inverted_cell != numbers_invalid) |
                (model.contact && model.contact->active() ? 2 : 0)),
         omega2,
         model.cohesive_forces->stiffest_moment().second}};
      std::array<double, 3> global;
      const auto            reduction_start = std::chrono::steady_clock::now();
      dealii::Utilities::MPI::max(dealii::ArrayView<const double>(local.data(),
                                                                  3),
                                  comm,
                                  dealii::ArrayView<double>(global.data(), 3));
      const double reduction_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                      reduction_start)
          .count();
      stats.communication_seconds += reduction_seconds;
      const int flags = static_cast<int>(global[0]);
      contact_active  = flags & 2;
      bulk_omega2     = global[1];
      stats.largest_moment_ratio =
        std::max(stats.largest_moment_ratio, global[2]);
      if (omega2 < bulk_omega2)
        worst_cell = numbers_invalid; // another process has it
      if (flags & 1)
        {
          // The run stops at the predicted state, whose forces are not
          // computed: its energies are reported with f = 0 (the kinetic
          // energy of the scheme reads f), not with the last step's.
          current_f = 0;
          report_inverted_cell(inverted_cell);
        }

      // Stress by each phase's law, on its contiguous batch of cells; then
      // f_a = -A P grad N_a.
      EnergyLedger &ledger = *model.ledger;
      ledger.viscous +=
        model.bulk_forces->update_stresses(mesh, step, model.heat);
      model.bulk_forces->set_internal_forces(mesh, f);

      const auto cells_done = std::chrono::steady_clock::now();
      stats.cell_seconds +=
        std::chrono::duration<double>(cells_done - start).count() -
        reduction_seconds;

      // Cohesive faces (Cohesive::CohesiveForces); the pairs that failed
      // are handed over to contact, and the faces damaged enough for the
      // holds across vertices are set up there.
      const auto faces =
        model.cohesive_forces->add_forces<with_energy>(mesh,
                                                       *model.cohesive,
                                                       u,
                                                       f);
      if (model.contact)
        {
          for (const auto &[k, pair] : model.cohesive_forces->new_failures())
            model.contact->register_failed_pair(k, pair);
          for (const unsigned int k : model.cohesive_forces->new_damaged())
            model.contact->register_damaged_face(k);
        }
      ledger.contact_loss += faces.released + faces.crossing_loss;
      if (with_energy)
        ledger.cohesive_recoverable = faces.recoverable;
      const auto faces_done = std::chrono::steady_clock::now();
      stats.face_seconds +=
        std::chrono::duration<double>(faces_done - cells_done).count();
      current_f.compress(dealii::VectorOperation::add);
      stats.communication_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                      faces_done)
          .count();
    }

    template void
    TimeStepping::compute_forces<true>(const double);
    template void
    TimeStepping::compute_forces<false>(const double);

    // ---------------------------------------------------------------------
    // The central-difference step
    // ---------------------------------------------------------------------

    void
    TimeStepping::make_one_step(const bool with_energy, const double stop_time)
    {
      const auto            step_start   = std::chrono::steady_clock::now();
      const Mesh::FlatMesh &mesh         = *model.mesh;
      const Loading        &loading      = *model.loading;
      EnergyLedger         &ledger       = *model.ledger;
      const std::size_t     n_owned      = mesh.inverse_mass.size();
      const double         *inverse_mass = mesh.inverse_mass.data();
      double               *u            = current_u.begin();
      double               *v            = current_v.begin();
      const double         *f            = current_f.begin();
      // The step: dt, or what is left before the stop time.
      const double remaining = stop_time - current_time;
      const double dt =
        remaining < this->dt * (1 + 1e-9) ? remaining : this->dt;
      const double t_new = current_time + dt;
      // The step's work of the contact impulses is booked with dt on both
      // sides of its force evaluations (contact.md, "Energy"): a new length
      // moves dt^2 |f|^2 / (8 m) of the scheme's kinetic energy.
      if (last_step > 0 && dt != last_step)
        step_change_energy +=
          (last_step * last_step - dt * dt) / 8 * free_force_norm();

      // v^{n+1/2} = v^n + dt/2 a^n ;  u^{n+1} = u^n + dt v^{n+1/2}
      // and the fastest component, which bounds how far a node moves (in
      // SIMD lanes: each entry's operations are those of one dof, and the
      // largest of the components does not depend on the order)
      const double half_dt = 0.5 * dt;
      double       fastest = 0;
#pragma omp simd reduction(max : fastest)
      for (std::size_t i = 0; i < n_owned; ++i)
        {
          v[i] += half_dt * f[i] * inverse_mass[i];
          u[i] += dt * v[i];
          fastest = std::max(fastest, std::abs(v[i]));
        }
      const double reach = dt * fastest;
      // Prescribed motion: bottom fixed, top at the exact ramp displacement.
      for (const unsigned int i : mesh.fixed_dofs)
        u[i] = v[i] = 0;
      const double         u_top_old = loading.displacement(current_time);
      const double         u_top     = loading.displacement(t_new);
      std::vector<double> &du_top    = top_increment;
      for (unsigned int k = 0; k < mesh.top_dofs.size(); ++k)
        {
          const unsigned int i = mesh.top_dofs[k];
          du_top[k]            = u_top - u[i] + dt * v[i];
          u[i]                 = u_top;
          v[i]                 = du_top[k] / dt; // the motion of this step
        }
      // The top's velocity over the last step (its rest velocity before
      // the first), for the work of the impactor's impulses.
      const double v_top_before =
        last_step > 0 ?
          (u_top_old - loading.displacement(current_time - last_step)) /
            last_step :
          loading.velocity(current_time);
      // The work of the impactor's impulses (the holds at its face and the
      // contact corrections at its nodes).
      double     impactor_work   = 0;
      double     anvil_impulse   = 0;
      double     support_impulse = supports.hold(u,
                                             v,
                                             f,
                                             dt,
                                             u_top_old,
                                             u_top,
                                             v_top_before,
                                             impactor_work,
                                             ledger.contact_loss,
                                             anvil_impulse,
                                             reach);
      const auto exchange_start  = std::chrono::steady_clock::now();
      current_u.update_ghost_values();
      stats.communication_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                      exchange_start)
          .count();

      // Contact: correct the predicted motion by impulses so that failed
      // faces and free surfaces do not interpenetrate (doc/contact.md).
      if (model.contact)
        {
          const auto contact_start = std::chrono::steady_clock::now();
          if (contact_active)
            correct_contact(dt,
                            u_top_old,
                            u_top,
                            v_top_before,
                            support_impulse,
                            impactor_work,
                            anvil_impulse);
          stats.contact_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                          contact_start)
              .count();
        }

      if (with_energy)
        compute_forces<true>(dt);
      else
        compute_forces<false>(dt);

#pragma omp simd
      // v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}
      for (std::size_t i = 0; i < n_owned; ++i)
        v[i] += half_dt * f[i] * inverse_mass[i];
      for (const unsigned int i : mesh.fixed_dofs)
        v[i] = 0;

      // Reaction r = m a_prescribed - f on the top; external work by the
      // trapezoidal rule over the displacement increment, its part m a du
      // replaced by the exact change of the dof's kinetic energy (the same
      // while the acceleration is constant; where the ramp ends within the
      // step, the trapezoid of m a is off by m dt^2 a^2 / 8).
      const double a_top     = loading.acceleration(t_new);
      const double v_top     = loading.velocity(t_new);
      const double a_top_old = loading.acceleration(current_time);
      const double v_top_old = loading.velocity(current_time);
      double       work      = 0;
      for (unsigned int k = 0; k < mesh.top_dofs.size(); ++k)
        {
          const unsigned int i = mesh.top_dofs[k];
          const double       m = mesh.mass.local_element(i);
          // m a = f + r
          const double reaction = m * a_top - f[i];
          work += 0.5 * du_top[k] * (top_reaction[k] + reaction) +
                  m * (0.5 * (v_top - v_top_old) * (v_top + v_top_old) -
                       0.5 * du_top[k] * (a_top_old + a_top));
          top_reaction[k] = reaction;
          v[i]            = v_top;
        }
      // The impulses of the impactor (at its nodes through contact, on
      // other nodes at its face) do impactor_work; for the top reaction
      // they are averaged over the last steps, since a single step's
      // impulse over dt is not a force.
      ledger.external_work += work + impactor_work;
      supports.record(n_steps, support_impulse, anvil_impulse, dt);

      // Thermal step with the heat of the steps since the last one
      // (operator splitting); the cell temperatures feed the WLF shift of the
      // following mechanical steps.
      if (model.heat && model.heat->advance(dt))
        model.heat->cell_temperatures(model.bulk_forces->temperatures());
      current_time = t_new;
      last_step    = dt;
      ++n_steps;
      adapt_time_step();
      stats.step_seconds += std::chrono::duration<double>(
                              std::chrono::steady_clock::now() - step_start)
                              .count();
    }

    void
    TimeStepping::correct_contact(const double dt,
                                  const double u_top_old,
                                  const double u_top_new,
                                  const double v_top_before,
                                  double      &impulse,
                                  double      &impactor_work,
                                  double      &anvil_impulse)
    {
      Contact::ContactSurfaces &contact = *model.contact;
      EnergyLedger             &ledger  = *model.ledger;
      Contact::StepState        state;
      state.time_step    = dt;
      state.displacement = &current_u;
      state.velocity     = &current_v;
      state.force        = &current_f;
      state.inverse_mass = &model.mesh->free_inverse_mass;
      contact.correct(state, contact_scratch);
      stats.contact_sweeps += contact.last_sweeps();
      // released pairs no longer carry their compression penalty
      for (const auto &[k, pair] : contact.new_releases())
        model.cohesive_forces->release_pair(k, pair);
      const auto &step = contact.step_ledger();
      // What the contact pushed on the top nodes the impactor pushes back,
      // with the work J v_top: the contact books the work of J on a top
      // node with that node's velocity over this step (it has no other).
      const double v_top = (u_top_new - u_top_old) / dt;
      for (const auto &[i, j] : step.boundary_impulses)
        if (top_slot.find(i) != top_slot.end())
          {
            impulse -= j;
            impactor_work -= j * v_top;
          }
        else if (bottom_slot.find(i) != bottom_slot.end())
          anvil_impulse -= j;
      for (unsigned int t = 0; t < 3; ++t)
        ledger.friction[t] += step.friction.work[t];
      ledger.contact_loss += step.normal_loss;
      stats.max_penetration =
        std::max(stats.max_penetration, contact.last_max_penetration());
      if (model.heat)
        model.heat->add_node_heats(contact.heat());
      // the corrections must not push nodes through the supports
      impulse += supports.hold(current_u.begin(),
                               current_v.begin(),
                               current_f.begin(),
                               dt,
                               u_top_old,
                               u_top_new,
                               v_top_before,
                               impactor_work,
                               ledger.contact_loss,
                               anvil_impulse,
                               contact.largest_correction());
      current_u.update_ghost_values();
    }

    void
    TimeStepping::adapt_time_step()
    {
      const double target = step_control.step_for(bulk_omega2);
      // Steps on the levels dt0 0.95^k, so that a law that caches per-step
      // coefficients recomputes them seldom: the largest level below the
      // target, and back up only with 5 % room to spare. Changes of the
      // bound below 0.1 % are ignored: the bound itself (element
      // eigenvalue and Gershgorin estimates) is an upper bound with more
      // slack than that, and a step that follows round-off would be shorter
      // than dt0 from the first compression on.
      const double initial = step_control.initial_step();
      double       level   = initial;
      while (level > target * (1 + 1e-3) && level > 1e-6 * initial)
        level *= 0.95;
      if (level < dt * (1 - 1e-9) || level > dt * (1 + 1e-9))
        {
          if (level > dt && level * 1.05 > target)
            return; // not enough room to grow yet
          dt                  = level;
          stats.smallest_step = std::min(stats.smallest_step, dt);
          ++stats.step_changes;
        }
      if (dt < minimum_step_fraction * initial)
        {
          const Mesh::FlatMesh &mesh = *model.mesh;
          // (time, phase, x, y, ratio) of the worst cell
          std::vector<double> mine(5, std::numeric_limits<double>::quiet_NaN());
          if (worst_cell != ~0u)
            {
              const double worst_ratio =
                step_control.ratio(worst_cell,
                                   model.bulk_forces->deformation_gradient(
                                     worst_cell));
              const double *X = &mesh.cell_vertices[6 * worst_cell];
              mine            = {current_time,
                                 double(worst_cell >= mesh.phase_begin[1]),
                                 (X[0] + X[2] + X[4]) / 3,
                                 (X[1] + X[3] + X[5]) / 3,
                                 worst_ratio};
            }
          for (const auto &row : dealii::Utilities::MPI::all_gather(comm, mine))
            if (!std::isnan(row[2]))
              {
                std::ostringstream message;
                message << "At t = " << row[0] << " s the "
                        << (row[1] > 0 ? "grain" : "binder") << " cell at ("
                        << row[2] * 1e3 << ", " << row[3] * 1e3
                        << ") mm (reference position) is squeezed to about 1/"
                        << std::sqrt(row[4])
                        << " of its height, so that the stable step has "
                           "fallen below "
                        << minimum_step_fraction
                        << " of the initial one: the mesh cannot follow the "
                           "deformation there. A finer mesh may help."
                        << compression_note(row[1] > 0);
                throw StepFailure(message.str());
              }
        }
    }

    std::string
    TimeStepping::compression_note(const unsigned int phase) const
    {
      const std::string note = model.bulk_forces->law(phase).compression_note();
      return note.empty() ? note : " " + note;
    }

    void
    TimeStepping::report_inverted_cell(const unsigned int cell) const
    {
      // (time, phase, x, y, det F) of this process's first inverted cell, or
      // a row of NaN
      std::vector<double> mine(5, std::numeric_limits<double>::quiet_NaN());
      if (cell != ~0u)
        {
          const Mesh::FlatMesh &mesh = *model.mesh;
          const double         *X    = &mesh.cell_vertices[6 * cell];
          const double *Fc = model.bulk_forces->deformation_gradient(cell);
          mine             = {current_time,
                              double(cell >= mesh.phase_begin[1]),
                              (X[0] + X[2] + X[4]) / 3,
                              (X[1] + X[3] + X[5]) / 3,
                              Fc[0] * Fc[3] - Fc[1] * Fc[2]};
        }
      const auto all = dealii::Utilities::MPI::all_gather(comm, mine);
      for (const auto &row : all)
        if (!std::isnan(row[2]))
          {
            std::ostringstream message;
            message << "At t = " << row[0] << " s the "
                    << (row[1] > 0 ? "grain" : "binder") << " cell centred at ("
                    << row[2] * 1e3 << ", " << row[3] * 1e3
                    << ") mm is inverted (det F = " << row[4]
                    << "): the mesh cannot follow the deformation there. A "
                       "longer Loading/Ramp time, a lower Impact velocity or "
                       "a finer mesh may help."
                    << compression_note(row[1] > 0);
            throw StepFailure(message.str());
          }
      throw StepFailure("A cell is inverted (det F is not finite).");
    }

    void
    TimeStepping::save(Checkpoint::Writer &writer) const
    {
      writer.put_local_elements(current_u);
      writer.put_local_elements(current_v);
      writer.put_local_elements(current_f);
      // (contact_scratch is zero between steps)
      writer.put(model.contact != nullptr);
      supports.save(writer);
      writer.put(top_reaction);
      writer.put(contact_active);
      writer.put(bulk_omega2);
      writer.put(worst_cell);
      writer.put(dt);
      writer.put(last_step);
      writer.put(step_change_energy);
      writer.put(current_time);
      writer.put(n_steps);
      writer.put(stats);
    }

    void
    TimeStepping::load(Checkpoint::Reader &reader)
    {
      reader.get_local_elements(current_u);
      reader.get_local_elements(current_v);
      reader.get_local_elements(current_f);
      bool with_contact;
      reader.get(with_contact);
      if (with_contact != (model.contact != nullptr))
        reader.mismatch("contact is on in one and off in the other");
      supports.load(reader);
      reader.get_same_size(top_reaction);
      reader.get(contact_active);
      reader.get(bulk_omega2);
      reader.get(worst_cell);
      reader.get(dt);
      reader.get(last_step);
      reader.get(step_change_energy);
      reader.get(current_time);
      reader.get(n_steps);
      reader.get(stats);
    }
  } // namespace Solver
} // namespace pbx
