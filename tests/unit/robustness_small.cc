// Long runs on a small specimen: a 0.99 mm square of multifaceted grains
// (eta = 0.69, mean 100 um), 100 m/s with a 0.2 us ramp, driven to 12 %
// nominal strain (1.3 us), confined and unconfined, with heat and contact on.
// Each must reach its end time (no inverted cell, no step failure), keep
// |energy residual| <= 0.5 % of the external work at every history row
// (every 20 ns; rows below 1 % of the final work left out) and stay below
// 1000 K, and no node may pass the impactor face or the anvil. Faces fail
// and slide, so node pairs and node-to-segment contact
// across the partition boundary are both exercised: on 1 and 2 processes
// the energies agree to the printed digits, confined at 0.5 us (5 % strain)
// and unconfined at 0.26 us (2.6 %), contact already active in both.
// (Later, fracture and stick-slip make the run sensitive to round-off: a
// 1e-9 change of the impact velocity changes the kinetic energy at 1.3 us by
// 2 %, as much as the partition does.)

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    std::cout.setstate(std::ios::failbit); // rank 0 prints
  for (const std::string sides : {"confined", "unconfined"})
    {
      pbx_tests::SimulationFromText s(
        "subsection Geometry\n set Side length = 0.99e-3\n"
        " set Element size = 30e-6\nend\n"
        "subsection Microstructure\n set Type = multifaceted\n"
        " subsection multifaceted\n  set Volume fraction = 0.69\n"
        "  set Seed = 7\n  set Mean diameter = 1e-4\n"
        "  set Diameter SD = 1.5e-5\n  set Wrap in x = " +
        std::string(sides == "confined" ? "true" : "false") +
        "\n end\nend\n"
        "subsection Loading\n set Lateral sides = " +
        sides +
        "\n set Impact velocity = 100\n set Ramp time = 2e-7\nend\n"
        "subsection Output\n set Test mode = true\nend\n");
      // Unconfined, from about 0.32 us on, fracture with stick-slip on the
      // free-standing specimen amplifies round-off: a change of the impact
      // velocity by one unit in the last place moves the kinetic energy by
      // 4e-5 at 0.37 us, as far as 2 processes do, so later digits carry no
      // meaning.
      const unsigned int printed = sides == "confined" ? 25 : 13;
      std::vector<std::pair<double, double>> rows; // (W, residual)
      bool                                   reached = true;
      std::string                            stopped;
      try
        {
          for (unsigned int i = 1; i <= 65; ++i)
            {
              s->advance_to(i * 2e-8);
              const auto e = s->energies();
              rows.emplace_back(e.external_work, e.residual());
              if (i == printed)
                {
                  const auto failed = s->failed_faces();
                  std::cout
                    << sides << " at " << rounded(i * 0.02, 2)
                    << " us: failed faces " << failed[0] << "/" << failed[1]
                    << "/" << failed[2] << ", energies (J/m): external "
                    << rounded(e.external_work, 6) << ", kinetic "
                    << rounded(e.kinetic, 6) << ", friction "
                    << rounded(e.friction[0] + e.friction[1] + e.friction[2], 6)
                    << ", contact loss " << rounded(e.contact_loss, 4)
                    << std::endl;
                  check(e.friction[0] + e.friction[1] + e.friction[2] > 0,
                        sides + ": faces in contact by then");
                }
            }
        }
      catch (const std::exception &failure)
        {
          reached = false;
          stopped = failure.what();
        }
      check(reached, sides + ": reaches 12 % strain", stopped);
      const double strain     = s->nominal_state().strain;
      const double final_work = rows.empty() ? 0. : rows.back().first;
      double       worst      = 0;
      for (const auto &[work, residual] : rows)
        if (work > 0.01 * final_work)
          worst = std::max(worst, std::abs(residual) / work);
      const double temperature = s->max_temperature();
      // Nothing passes the impactor face or the anvil.
      const auto  &mesh  = s->flat_mesh();
      const auto  &u     = s->get_displacement();
      const double top   = 0.99e-3 * (1 - strain);
      double       above = 0, below = 0;
      for (unsigned int c = 0; c < mesh.n_cells; ++c)
        for (unsigned int a = 0; a < 3; ++a)
          {
            const double y = mesh.cell_vertices[6 * c + 2 * a + 1] +
                             u.local_element(mesh.cell_dofs[6 * c + 2 * a + 1]);
            above = std::max(above, y - top);
            below = std::max(below, -y);
          }
      above = dealii::Utilities::MPI::max(above, MPI_COMM_WORLD);
      below = dealii::Utilities::MPI::max(below, MPI_COMM_WORLD);
      check(above < 1e-9 * 30e-6 && below < 1e-9 * 30e-6,
            sides + ": no node beyond the impactor face or the anvil",
            std::to_string(above / 30e-6 * 1e9) + " nh, " +
              std::to_string(below / 30e-6 * 1e9) + " nh");
      check(strain > 0.119, sides + ": nominal strain above 11.9 %");
      check(worst <= 5e-3,
            sides + ": |residual| <= 0.5 % of the external work at every row",
            std::to_string(worst));
      check(temperature < 1000,
            sides + ": temperature below 1000 K",
            std::to_string(temperature));
    }
  return pbx_tests::exit_code();
}
