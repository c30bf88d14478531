// A homogeneous HMX specimen of 2 x 2 crossed squares pulled slowly by its
// top (uniaxial strain, periodic sides): the one interior row of horizontal
// faces carries sigma_yy and fails across the whole width, while the
// diagonal faces stay below their peak (effective traction about 0.75
// sigma_yy). The fracture energy is Phi0 times the crack length (within
// 1 %), and the energy ledger closes.

#include "../simulation_helper.h"
#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                             L = 60e-6;
  pbx_tests::SimulationFromText            s(
    "subsection Geometry\n set Side length = 60e-6\n set Element size = 30e-6\n"
               "end\nsubsection Microstructure\n set Type = uniform\nend\n"
               "subsection Loading\n set Impact velocity = -2\n set Ramp time = 1e-7\n"
               "end\nsubsection Time\n set End time = 4e-6\nend\n"
               "subsection Output\n set Test mode = true\nend\n");
  s->advance_to(4e-6);
  const auto  &mesh  = s->flat_mesh();
  const auto  &state = s->face_states();
  const double phi0  = s->cohesive_laws().law(0).parameters().fracture_energy();
  double       failed_length = 0, damaged_length = 0;
  double       y_min = L, y_max = 0;
  for (unsigned int k = 0; k < mesh.n_faces; ++k)
    {
      const double length = 2 * mesh.face_weight[k];
      if (state[2 * k] >= 1 && state[2 * k + 1] >= 1)
        {
          failed_length += length;
          y_min = std::min(y_min, mesh.face_vertices[4 * k + 1]);
          y_max = std::max(y_max, mesh.face_vertices[4 * k + 1]);
        }
      else if (state[2 * k] > 1e-3 || state[2 * k + 1] > 1e-3)
        damaged_length += length;
    }
  const auto   e        = s->energies();
  const double fracture = e.fracture[0] + e.fracture[1] + e.fracture[2];
  std::cout << "failed length / L = " << rounded(failed_length / L, 6)
            << ", at y/L = " << rounded(y_min / L, 4) << " to "
            << rounded(y_max / L, 4) << "\n"
            << "fracture energy / (Phi0 x failed length) = "
            << rounded(fracture / (phi0 * failed_length), 4) << "\n";
  check(std::abs(failed_length / L - 1) < 1e-9, "one full row has failed");
  check(y_max - y_min < 1e-9, "the failed faces form one straight row");
  check(std::abs(fracture / (phi0 * failed_length) - 1) < 0.01,
        "fracture energy = Phi0 x crack length within 1 %");
  check(std::abs(e.residual()) < 1e-3 * e.external_work,
        "energy residual below 0.1 %");
  return pbx_tests::exit_code();
}
