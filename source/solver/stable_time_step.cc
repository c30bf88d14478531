#include <pbx/solver/stable_time_step.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pbx
{
  namespace Solver
  {
    double
    element_eigenvalue(const double         *g,
                       const double          area,
                       const PhaseStiffness &phase)
    {
      // K_e = A B^T D B (small strain, plane strain); dofs (ux0, uy0, ...).
      const double l = phase.lambda, m = phase.mu, M = l + 2 * m;
      double       K[6][6];
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = 0; b < 3; ++b)
          {
            const double ax = g[2 * a], ay = g[2 * a + 1], bx = g[2 * b],
                         by         = g[2 * b + 1];
            K[2 * a][2 * b]         = area * (M * ax * bx + m * ay * by);
            K[2 * a][2 * b + 1]     = area * (l * ax * by + m * ay * bx);
            K[2 * a + 1][2 * b]     = area * (l * ay * bx + m * ax * by);
            K[2 * a + 1][2 * b + 1] = area * (M * ay * by + m * ax * bx);
          }
      // Power iteration on the symmetric positive semi-definite K_e; the
      // start vector has components along every deformation mode.
      double x[6] = {1, 0.31, -0.47, 0.83, 0.11, -0.69}, lambda_max = 0;
      for (unsigned int it = 0; it < 200; ++it)
        {
          double y[6], norm = 0;
          for (unsigned int i = 0; i < 6; ++i)
            {
              y[i] = 0;
              for (unsigned int j = 0; j < 6; ++j)
                y[i] += K[i][j] * x[j];
              norm += y[i] * y[i];
            }
          norm = std::sqrt(norm);
          if (norm == 0)
            return 0;
          double xy = 0;
          for (unsigned int i = 0; i < 6; ++i)
            xy += x[i] * y[i];
          for (unsigned int i = 0; i < 6; ++i)
            x[i] = y[i] / norm;
          const double previous = lambda_max;
          lambda_max            = norm;
          (void)xy;
          if (it > 10 && std::abs(lambda_max - previous) < 1e-12 * lambda_max)
            break;
        }
      const double node_mass = phase.density * area / 3;
      return lambda_max / node_mass;
    }


    StableTimeStep
    estimate_stable_time_step(
      const Mesh::FlatMesh                                     &mesh,
      const dealii::LinearAlgebra::distributed::Vector<double> &mass,
      const std::array<PhaseStiffness, 2>                      &phases,
      const Cohesive::CohesiveLaws                             &cohesive_laws,
      std::vector<double>                                      *cell_omega2)
    {
      const MPI_Comm comm = mesh.partitioner->get_mpi_communicator();

      double omega2_bulk = 0, transit = std::numeric_limits<double>::max();
      if (cell_omega2)
        cell_omega2->resize(mesh.n_cells);
      for (unsigned int p = 0; p < 2; ++p)
        for (unsigned int c = mesh.phase_begin[p]; c < mesh.phase_begin[p + 1];
             ++c)
          {
            const double omega2 =
              element_eigenvalue(mesh.cell_gradients(c).data(),
                                 mesh.cell_area[c],
                                 phases[p]);
            omega2_bulk = std::max(omega2_bulk, omega2);
            if (cell_omega2)
              (*cell_omega2)[c] = omega2;
            const double c_d = std::sqrt((phases[p].lambda + 2 * phases[p].mu) /
                                         phases[p].density);
            transit          = std::min(transit, mesh.cell_altitude[c] / c_d);
          }

      // Gershgorin row sums of M^-1/2 K_c M^-1/2, accumulated on the x dof
      // of every node (ghost contributions summed by compress).
      dealii::LinearAlgebra::distributed::Vector<double> row(mesh.partitioner);
      for (unsigned int k = 0; k < mesh.n_faces; ++k)
        {
          const auto  &law = cohesive_laws.law(mesh.face_type[k]).parameters();
          const double stiffness =
            mesh.face_weight[k] * std::max(law.initial_stiffness(),
                                           law.initial_tangential_stiffness());
          for (unsigned int pair = 0; pair < 2; ++pair)
            {
              const unsigned int i  = mesh.face_dofs[8 * k + 4 * pair];
              const unsigned int j  = mesh.face_dofs[8 * k + 4 * pair + 2];
              const double       mi = mass.local_element(i),
                           mj       = mass.local_element(j);
              const double cross    = 1. / std::sqrt(mi * mj);
              row.local_element(i) += stiffness * (1. / mi + cross);
              row.local_element(j) += stiffness * (1. / mj + cross);
            }
        }
      row.compress(dealii::VectorOperation::add);
      const double omega2_cohesive = row.linfty_norm();

      StableTimeStep result;
      omega2_bulk      = dealii::Utilities::MPI::max(omega2_bulk, comm);
      transit          = dealii::Utilities::MPI::min(transit, comm);
      const double inf = std::numeric_limits<double>::infinity();
      result.bulk      = omega2_bulk > 0 ? 2. / std::sqrt(omega2_bulk) : inf;
      result.cohesive =
        omega2_cohesive > 0 ? 2. / std::sqrt(omega2_cohesive) : inf;
      result.combined     = 2. / std::sqrt(omega2_bulk + omega2_cohesive);
      result.wave_transit = transit;
      return result;
    }
  } // namespace Solver
} // namespace pbx
