// Contact module: frictional heat. The split of eq. 17 between binder and
// grain is exact (h1/h2 = sqrt(k1 rho1 c1 / (k2 rho2 c2)), h1 + h2 = q); a
// failed grain-binder interface sliding under a normal load books its work
// in the interface column, and the heat handed to the binder and grain nodes
// sums to it in the ratio of eq. 17.

#include <pbx/contact/contact_surfaces.h>

#include <vector>

#include "../tests.h"

using namespace pbx::Contact;
using pbx_tests::check;
using pbx_tests::relative_error;
using pbx_tests::rounded;

int
main()
{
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

  // One failed interface face along y = 0: binder below, grain above.
  const double              h = 30e-6, k = 1e16;
  std::vector<unsigned int> face_dofs = {0, 1, 2, 3, 4, 5, 6, 7};
  std::vector<double>       tangent = {h, 0}, weight = {0.5 * h},
                      vertices     = {0, 0, h, 0};
  std::vector<unsigned char> type  = {pbx::Cohesive::interface};
  std::vector<int>           cells = {0, -1};
  MeshView                   view;
  view.n_faces          = 1;
  view.face_dofs        = face_dofs.data();
  view.face_tangent     = tangent.data();
  view.face_weight      = weight.data();
  view.face_type        = type.data();
  view.face_vertices    = vertices.data();
  view.face_cells       = cells.data();
  view.first_grain_cell = 1; // cell 0 is binder
  view.side_length      = h;
  view.element_size     = h;
  view.periodic         = true;
  FrictionParameters p;
  p.friction_coefficient = 0.3;
  p.normal_penalty = p.tangential_penalty = k;
  const ContactLaws laws(std::array<FrictionParameters, 3>{{p, p, p}});
  ContactSurfaces   contact(laws, view, partition);
  contact.collect_heat(true);
  contact.register_failed_pair(0, 0);
  contact.register_failed_pair(0, 1);
  std::vector<double> u(8, 0.), f(8, 0.);
  double              booked = 0, binder = 0, grain = 0, other = 0;
  for (unsigned int i = 0; i <= 100; ++i)
    {
      u[2] = u[6] = 0.2 * h * i / 100;
      u[3] = u[7] = -1e-4 * h;
      contact.add_forces(u.data(), f.data(), false);
      booked += contact.step_friction().work[pbx::Cohesive::interface];
      other += contact.step_friction().work[pbx::Cohesive::grain] +
               contact.step_friction().work[pbx::Cohesive::matrix];
      for (const NodeHeat &q : contact.heat())
        (q.dof == 0 || q.dof == 4 ? binder : grain) += q.heat;
    }
  const double N = k * 1e-4 * h * h;
  std::cout << "interface work / (mu N s) = "
            << rounded(booked / (0.3 * N * 0.2 * h), 4) << "\n"
            << "heat binder / grain = " << rounded(binder / grain, 8) << "\n";
  check(booked > 0 && other == 0, "booked as interface");
  check(relative_error(binder + grain, booked) < 1e-14,
        "heat handed out = frictional work");
  check(relative_error(binder / grain, ratio) < 1e-12, "heat split by eq. 17");
  return pbx_tests::exit_code();
}
