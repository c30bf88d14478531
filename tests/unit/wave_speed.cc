// A compressive pulse in a homogeneous HMX column with periodic sides
// (uniaxial strain) travels at the dilatational speed of the bulk with the
// intact cohesive surfaces in series: c = sqrt(M_eff/rho), the faces adding
// the compliance (1 + sqrt 2)/(K0 h) (wave_tools.h). The speed is measured
// from the momentum the wave has taken in. Three element sizes: the error
// against c falls with h; the faces' share, c_d - c, grows as 1/h and the
// measured speed follows it (at 15 um it is 0.14 % below c_d).

#include "../tests.h"
#include "wave_tools.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::array<double, 3>              sizes  = {{60e-6, 30e-6, 15e-6}};
  const std::array<double, 3>              bounds = {{3e-3, 1e-3, 2e-4}};
  for (unsigned int i = 0; i < sizes.size(); ++i)
    {
      const double h = sizes[i];
      const auto   w = pbx_tests::plane_wave_in_hmx(h);
      if (i == 0)
        std::cout << "c_d = " << rounded(w.bulk, 6) << " m/s\n";
      const double error = std::abs(w.speed - w.exact) / w.exact;
      std::cout << "h = " << h * 1e6 << " um: c = " << rounded(w.speed, 5)
                << " m/s, exact " << rounded(w.exact, 6)
                << " m/s (faces' share " << rounded(1 - w.exact / w.bulk, 2)
                << "), error " << rounded(error, 2) << ", cost " << w.cost
                << " cell-steps\n";
      check(error < bounds[i],
            "  wave speed within " + std::to_string(bounds[i]) +
              " of sqrt(M_eff/rho)",
            std::to_string(error));
      if (i == sizes.size() - 1)
        check(std::abs(w.speed - w.bulk) > 5 * std::abs(w.speed - w.exact),
              "  the faces' compliance explains the offset from c_d");
    }
  return pbx_tests::exit_code();
}
