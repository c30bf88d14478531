// A scene leaves out what it does not need: with heat, contact or the
// viscoelastic binder switched off, the set-up allocates none of that
// module and the steps run none of it. The two-grain specimen at 50 m/s
// for 0.3 us, with everything on and with each module off in turn.

#include <pbx/contact/contact_surfaces.h>

#include "../simulation_helper.h"
#include "../tests.h"

namespace
{
  struct Case
  {
    std::string name, text;
  };
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using pbx_tests::check;
  const std::string heat_off = "subsection Heat\n set Mode = off\nend\n";
  const std::string contact_off =
    "subsection Contact\n set Enabled = false\nend\n";
  const std::string elastic_binder =
    "subsection Binder\n set Bulk law = neo-hookean\nend\n";
  const std::vector<Case> cases = {{"everything on", ""},
                                   {"heat off", heat_off},
                                   {"contact off", contact_off},
                                   {"elastic binder", elastic_binder}};
  for (const Case &c : cases)
    {
      std::ostringstream quiet; // the set-up reports are not compared
      auto *const        console = std::cout.rdbuf(quiet.rdbuf());
      pbx_tests::SimulationFromText s(pbx_tests::two_grain_specimen() + c.text);
      s->advance_to(3e-7);
      std::cout.rdbuf(console);

      const auto        &mesh     = s->flat_mesh();
      const unsigned int n_binder = mesh.phase_begin[1] - mesh.phase_begin[0];
      // values held, the cells that round a history block up included
      const double history_per_binder_cell =
        double(s->get_bulk_forces().n_history_values()) / n_binder;
      const auto  &stats = s->get_time_stepping().statistics();
      const auto   e     = s->energies();
      const double T_max = s->max_temperature();
      std::cout << c.name << ": heat field "
                << (s->get_heat() ? "allocated" : "none") << ", contact "
                << (s->get_contact() ? "allocated" : "none")
                << ", binder history "
                << (history_per_binder_cell > 0 ? "held" : "none") << std::endl;

      const bool heat = c.text != heat_off, contact = c.text != contact_off,
                 viscous = c.text != elastic_binder;
      check((s->get_heat() != nullptr) == heat,
            c.name + ": a temperature field only with heat on");
      check((s->get_contact() != nullptr) == contact,
            c.name + ": contact surfaces only with contact on");
      check((history_per_binder_cell > 0) == viscous,
            c.name + ": binder history only with the viscoelastic law");
      if (!heat)
        check(e.thermal == 0 && T_max == 300,
              c.name + ": no heat, the temperature stays at 300 K");
      if (!contact)
        check(stats.contact_seconds == 0 && stats.contact_sweeps == 0,
              c.name + ": no contact work in the steps");
      if (!viscous)
        check(e.viscous == 0, c.name + ": no viscous dissipation");
      else
        check(e.viscous > 0, c.name + ": viscous dissipation");
    }
  return pbx_tests::exit_code();
}
