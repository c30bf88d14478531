// A face whose two sides turn by more than a right angle against each
// other fails as a whole (CohesiveForces, FaceFrame::sides_turned_over(),
// doc/theory.md). One binder face from (0, 0) to (h, 0), its minus side
// fixed; its plus side is turned about node b+ (held open by 1 um) by an
// angle theta, which opens pair a until it fails. Up to 90 degrees pair b
// still holds and the face acts; past 90 degrees the face fails: both pairs
// are handed over (new_failures()), it adds no force from then on, and the
// energy pair b held at that displacement (1/2 w (T_n Delta_n + T_t
// Delta_t), the share of the ledger's recoverable energy it drops) is
// released, so that the ledger goes on closing. The fracture energy stays
// what the pairs dissipated (lambda_max is kept).

#include <pbx/cohesive/cohesive_forces.h>
#include <pbx/cohesive/face_frame.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <iostream>

#include "../single_face.h"
#include "../tests.h"

using namespace pbx::Cohesive;
using pbx_tests::check;
using pbx_tests::rounded;

namespace
{
  constexpr double h  = 30e-6; // face length (m)
  constexpr double db = 1e-6;  // opening of pair b (m)

  // Displacements (a-, a+, b-, b+; x then y) with the plus edge turned by
  // theta (degrees) against the minus edge about b+ = (h, db).
  std::array<double, 8>
  turned(const double theta)
  {
    const double t = theta * M_PI / 180;
    // a+ = b+ - h (cos t, -sin t); X(a) = (0, 0), X(b) = (h, 0)
    return {{0, 0, h - h * std::cos(t), db + h * std::sin(t), 0, 0, 0, db}};
  }

  double
  largest_force(const double *f)
  {
    double largest = 0;
    for (unsigned int i = 0; i < 8; ++i)
      largest = std::max(largest, std::abs(f[i]));
    return largest;
  }
} // namespace

int
main()
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  const CohesiveLaws laws(prm);
  const BilinearLaw &law = laws.law(matrix);

  const pbx::Mesh::FlatMesh mesh = pbx_tests::single_face_mesh(h, matrix);
  const double              w    = 0.5 * h;

  CohesiveForces faces;
  faces.initialize(mesh, laws);
  double f[8];

  const auto evaluate = [&](const double theta) {
    const auto u = turned(theta);
    std::fill(std::begin(f), std::end(f), 0.);
    return faces.add_forces<true>(mesh, laws, u.data(), f);
  };

  // Turning the plus side opens pair a until it fails; pair b holds.
  bool a_failed_alone = false;
  for (double theta = 0; theta <= 89.5; theta += 0.5)
    {
      evaluate(theta);
      for (const auto &[k, pair] : faces.new_failures())
        a_failed_alone = k == 0 && pair == 0 && !faces.face_failed(0);
    }
  std::cout << "pair a failed, pair b lambda_max = "
            << rounded(faces.states()[1], 3) << std::endl;
  check(a_failed_alone && BilinearLaw::failed(faces.states()[0]) &&
          !BilinearLaw::failed(faces.states()[1]),
        "turning the plus side fails pair a, and pair b holds");

  // At 89.5 degrees the face still acts.
  const auto before = evaluate(89.5);
  check(largest_force(f) > 0 && before.recoverable > 0 &&
          !faces.face_failed(0) && faces.count_turned_over() == 0,
        "at 89.5 degrees the face still carries pair b's traction");

  // Past 90 degrees: the energy pair b holds at u, from a copy of its state.
  const auto                u = turned(90.5);
  const FaceFrame           frame(u.data(),
                        mesh.face_dofs.data(),
                        mesh.face_tangent.data());
  double                    dn, dt, tn, tt;
  double                    state = faces.states()[1];
  const std::vector<double> states_before(faces.states());
  frame.separation(u.data(), mesh.face_dofs.data(), 1, dn, dt);
  law.traction(dn, dt, state, tn, tt);
  const double held = 0.5 * w * (tn * dn + tt * dt);
  const auto   at   = evaluate(90.5);
  std::cout << "turned over at 90.5 degrees: released "
            << rounded(at.released / held, 12) << " of the energy pair b held ("
            << rounded(held * 1e9, 4) << " nJ/m), recoverable "
            << at.recoverable << std::endl;
  check(faces.face_failed(0) && faces.count_turned_over() == 1,
        "past 90 degrees the face has failed as a whole");
  check(faces.new_failures().size() == 1 &&
          faces.new_failures()[0] == std::make_pair(0u, 1u),
        "pair b is handed over (pair a already was)");
  check(largest_force(f) == 0 && at.recoverable == 0,
        "the face adds no force and holds no energy");
  check(held > 0 && std::abs(at.released - held) <= 1e-12 * held,
        "the energy pair b held is released");
  check(faces.states()[0] == states_before[0] && faces.states()[1] == state,
        "lambda_max is kept: the fracture energy is what the pairs "
        "dissipated");
  const auto fracture = faces.fracture_energy(mesh, laws);
  check(std::abs(fracture[matrix] - w * (law.dissipated_energy(1.) +
                                         law.dissipated_energy(state))) <=
          1e-12 * fracture[matrix],
        "fracture energy = w (Phi0 + Phi(lambda_max of pair b))");

  // And from then on nothing, even turned back.
  const auto after = evaluate(45);
  check(largest_force(f) == 0 && after.released == 0 &&
          faces.new_failures().empty() && faces.face_failed(0),
        "a face that turned over stays failed");
  return pbx_tests::exit_code();
}
