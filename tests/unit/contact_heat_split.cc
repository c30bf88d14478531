// Contact module: frictional heat. The split of eq. 17 between binder and
// grain is exact (h1/h2 = sqrt(k1 rho1 c1 / (k2 rho2 c2)), h1 + h2 = q); a
// failed grain-binder interface sliding under a normal load (explicit
// dynamics with the contact corrector) books its work mu q x in the
// interface column, and the heat handed to the binder and grain nodes
// sums to it in the ratio of eq. 17.

#include <pbx/contact/contact_surfaces.h>

#include <deal.II/base/mpi.h>

#include <vector>

#include "../tests.h"
#include "contact_tools.h"

using namespace pbx::Contact;
using contact_tests::Dynamics;
using pbx_tests::check;
using pbx_tests::relative_error;
using pbx_tests::rounded;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::setprecision(8);
  // binder (phase 0), grain (phase 1): rho (kg/m^3), c (J/(kg K)), k
  const std::array<ThermalProperties, 2> phases = {
    {{900., 1500., 0.14}, {1580., 1254., 0.40}}};
  const HeatPartition partition(phases);
  const double ratio = std::sqrt(0.14 * 900. * 1500. / (0.40 * 1580. * 1254.));
  double       h1, h2;
  partition.split(1.0, 0, 1, h1, h2);
  std::cout << "binder/grain share = " << rounded(h1 / h2, 8)
            << ", eq. 17 ratio = " << rounded(ratio, 8) << "\n";
  check(relative_error(h1 / h2, ratio) < 1e-14, "eq. 17 ratio exact");
  check(h1 + h2 == 1.0, "shares sum to the heat");
  partition.split(1.0, 1, 1, h1, h2);
  check(h1 == 0.5 && h2 == 0.5, "same phase: half each");

  // One failed interface face along y = 0: binder below (fixed), grain
  // above (free nodes of mass m), pressed down by q and pulled along by
  // p = 2 mu q per node over a fifth of the face.
  const double              h = 30e-6, mu = 0.3, m = 1e-7, q = 1., dt = 1e-9;
  contact_tests::FaceArrays faces;
  faces.face_dofs     = {0, 1, 2, 3, 4, 5, 6, 7};
  faces.face_tangent  = {h, 0};
  faces.face_weight   = {0.5 * h};
  faces.face_vertices = {0, 0, h, 0};
  faces.face_type     = {pbx::Cohesive::interface};
  faces.face_cells    = {0, -1};
  MeshView view;
  faces.point(view);
  view.first_grain_cell = 1; // cell 0 is binder
  view.side_length      = h;
  view.element_size     = h;
  view.periodic         = true;
  const ContactLaws laws(std::array<double, 3>{{mu, mu, mu}});
  ContactSurfaces   contact(laws, view, partition);
  contact.collect_heat(true);
  contact.register_failed_pair(0, 0);
  contact.register_failed_pair(0, 1);
  Dynamics run(contact, contact_tests::upper_block_masses(1, m), dt);
  contact_tests::load_upper(run.load, 1, 2 * mu * q, -q);
  double booked = 0, binder = 0, grain = 0, other = 0;
  while (run.u[2] < 0.2 * h)
    {
      run.step();
      const auto &work = contact.step_ledger().friction.work;
      booked += work[pbx::Cohesive::interface];
      other += work[pbx::Cohesive::grain] + work[pbx::Cohesive::matrix];
      for (const NodeHeat &heat : contact.heat())
        (heat.dof == 0 || heat.dof == 4 ? binder : grain) += heat.heat;
    }
  std::cout << "interface work / (mu q x) per node = "
            << rounded(booked / (2 * mu * q * run.u[2]), 3) << "\n"
            << "heat binder / grain = " << rounded(binder / grain, 8) << "\n";
  check(booked > 0 && other == 0, "booked as interface");
  check(relative_error(booked, 2 * mu * q * run.u[2]) < 1e-2,
        "frictional work mu q x per node");
  check(relative_error(binder + grain, booked) < 1e-12,
        "heat handed out = frictional work");
  check(relative_error(binder / grain, ratio) < 1e-12, "heat split by eq. 17");
  return pbx_tests::exit_code();
}
