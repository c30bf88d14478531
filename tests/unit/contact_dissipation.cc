// The contact corrector takes kinetic energy out at every step and never
// puts it in (doc/contact.md, Energy), checked step by step in scenes where
// closed cracks carry load, rub and slide.
//
// The impulses J change the kinetic energy of the velocities they correct
// by sum_c J_c.B_c (v+ + v-) / 2 (ContactSurfaces::StepLedger::
// kinetic_change). The sweeps start from zero with a diagonal D >= B M^-1
// B^T, so that none overshoots, and no constraint asks for more than to stop
// an approach: that change is never positive beyond its round-off. The
// ledger books the impulses' work on the velocities of the scheme,
// contact_loss (normal) and friction. That work differs from the kinetic
// change by the forces' half kick, so the scheme does not bound its sign;
// each part may take either sign by a term of order dt (contact.md), and
// their sum, measured never to fall below zero, is checked not to at any
// step. Holding node pairs at a gap of 0 instead of at the
// penetration they start the step with (pushing it out) fails the first
// check; diagonals 0.7 times their value, with which the sweeps overshoot,
// fail the second. (Where a correction holds a node, its impulse
// cancels the half kick of the node's unbalanced force at every step: the
// corrections take several times W out of v^{n+1/2,-}, and the next half
// kicks give most of it back.)
//
// Two scenes, each to about 12 % strain, heat off, one process: the
// stepping is the run's, and the kinetic change is this process's share
// (on several processes a share alone is not bounded):
// * a confined binder block with 30 % of its faces failed at t = 0: node
//   pairs held in compression, with the friction their penalty bounds;
// * the two-grain specimen, unconfined at 100 m/s, with 10 % failed: the
//   failed nodes slide over the partner side (node-to-segment contact).

#include <pbx/contact/contact_surfaces.h>

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

namespace
{
  void
  run(const std::string &name, const std::string &text, const double end)
  {
    pbx_tests::SimulationFromText s(text);
    const auto                   *contact   = s->get_contact();
    unsigned int                  corrected = 0, gains = 0, slave_steps = 0;
    double                        taken = 0, worst_gain = 0;
    double                        lowest_net = 0;
    while (s->time() < end * (1 - 1e-9))
      {
        try
          {
            s->advance_to(std::min(end, s->time() + s->time_step()));
          }
        catch (const dealii::ExceptionBase &error)
          {
            check(false, name + ": reaches its end", error.what());
            return;
          }
        const auto &step = contact->step_ledger();
        if (step.kinetic_change_scale > 0)
          ++corrected;
        taken -= step.kinetic_change;
        if (step.kinetic_change > 1e-12 * step.kinetic_change_scale)
          {
            ++gains;
            worst_gain =
              std::max(worst_gain,
                       step.kinetic_change / step.kinetic_change_scale);
          }
        if (contact->statistics().closed_slaves > 0)
          ++slave_steps;
        const pbx::Solver::Energies e   = s->energies();
        double                      net = e.contact_loss;
        for (const double q : e.friction)
          net += q;
        lowest_net = std::min(lowest_net, net / e.external_work);
      }
    const pbx::Solver::Energies e        = s->energies();
    double                      friction = 0;
    for (const double q : e.friction)
      friction += q;
    std::cout << name << ": " << corrected << " of " << s->step_number()
              << " steps corrected, " << slave_steps
              << " with node-to-segment contact; the corrections took "
              << rounded(taken / e.external_work, 2)
              << " W of kinetic energy; contact loss + friction "
              << rounded((e.contact_loss + friction) / e.external_work, 2)
              << " W" << std::endl;
    check(corrected > 100, name + ": contact at work");
    check(gains == 0,
          name + ": no step's corrections raise the kinetic energy",
          std::to_string(gains) + " steps, worst " +
            std::to_string(worst_gain) + " of the step's terms");
    check(lowest_net > -1e-12,
          name + ": contact loss + friction >= 0 after every step",
          std::to_string(lowest_net) + " W");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const std::string quiet = "subsection Heat\n set Mode = off\nend\n"
                            "subsection Output\n set Test mode = true\nend\n";
  run("pre-cracked binder block",
      "subsection Geometry\n set Side length = 0.6e-3\n"
      " set Element size = 30e-6\nend\n"
      "subsection Microstructure\n set Type = uniform\n"
      " subsection uniform\n  set Phase = binder\n end\nend\n"
      "subsection Loading\n set Lateral sides = confined\n"
      " set Impact velocity = 50\n set Ramp time = 1e-7\nend\n"
      "subsection Cohesive law\n set Initially failed fraction = 0.3\nend\n" +
        quiet,
      1.4e-6);
  run("two grains, unconfined",
      pbx_tests::two_grain_specimen() +
        "subsection Loading\n set Lateral sides = unconfined\n"
        " set Impact velocity = 100\n set Ramp time = 1e-7\nend\n"
        "subsection Cohesive law\n set Initially failed fraction = 0.1\nend\n" +
        quiet,
      7.7e-7);
  return pbx_tests::exit_code();
}
