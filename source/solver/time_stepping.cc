#include <pbx/solver/time_stepping.h>

#include <algorithm>
#include <cmath>
#include <limits>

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
          const double *g       = &flat_mesh.cell_gradients[6 * c];
          double        largest = 0;
          for (unsigned int a = 0; a < 3; ++a)
            largest =
              std::max(largest,
                       g[2 * a] * g[2 * a] + g[2 * a + 1] * g[2 * a + 1]);
          inverse_gradient2[c] = 1. / largest;
        }
    }

  } // namespace Solver
} // namespace pbx
