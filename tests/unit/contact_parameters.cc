// Contact module: parameters. The subsection "Contact" declares Enabled,
// the search settings and, per interface type, mu and the penalties; "auto"
// penalties are K0 = T_max/(eta0 Delta_nc) of the type, which the cohesive
// term of the stable step already covers; a larger penalty is reported as not
// covered, and a malformed one is rejected.

#include <pbx/contact/friction_law.h>

#include "../tests.h"

using namespace pbx;
using pbx_tests::check;
using pbx_tests::relative_error;

int
main()
{
  std::cout << std::setprecision(6);
  dealii::ParameterHandler prm;
  Cohesive::CohesiveLaws::declare_parameters(prm);
  Contact::ContactLaws::declare_parameters(prm);
  const Cohesive::CohesiveLaws cohesive(prm);
  {
    const Contact::ContactLaws laws(prm, cohesive);
    for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
      {
        const auto  &c  = laws.law(t).parameters();
        const double k0 = cohesive.law(t).parameters().initial_stiffness();
        std::cout << Cohesive::type_name(t)
                  << ": mu = " << c.friction_coefficient
                  << ", k_n = " << c.normal_penalty
                  << " Pa/m, k_t = " << c.tangential_penalty << " Pa/m\n";
        check(c.normal_penalty == k0 && c.tangential_penalty == k0 &&
                c.friction_coefficient == 0.5,
              Cohesive::type_name(t) + ": defaults mu = 0.5, penalties K0");
      }
    check(laws.enabled, "enabled by default");
    check(laws.covered_by_cohesive_step(cohesive),
          "default penalties covered by the cohesive stable step");
  }
  prm.enter_subsection("Contact");
  prm.set("Enabled", false);
  prm.enter_subsection("Matrix");
  prm.set("Normal penalty", "1e17");
  prm.set("Friction coefficient", "0.2");
  prm.leave_subsection();
  prm.leave_subsection();
  {
    const Contact::ContactLaws laws(prm, cohesive);
    check(!laws.enabled, "Enabled = false read");
    check(laws.law(Cohesive::matrix).parameters().normal_penalty == 1e17 &&
            laws.law(Cohesive::matrix).parameters().friction_coefficient == 0.2,
          "explicit penalty and mu read");
    check(!laws.covered_by_cohesive_step(cohesive),
          "a stiffer penalty is reported as not covered");
  }
  prm.enter_subsection("Contact");
  prm.enter_subsection("Grain");
  prm.set("Tangential penalty", "stiff");
  prm.leave_subsection();
  prm.leave_subsection();
  bool thrown = false;
  try
    {
      const Contact::ContactLaws laws(prm, cohesive);
    }
  catch (const std::exception &)
    {
      thrown = true;
    }
  check(thrown, "malformed penalty rejected");
  return pbx_tests::exit_code();
}
