// Contact module: parameters. The subsection "Contact" declares Enabled,
// the search margin, the release slip, the Jacobi sweeps of the corrector and
// their tolerance and, per interface type, the Coulomb coefficient mu; the
// defaults are read, explicit values are read per type, and out-of-range or
// malformed values are rejected with an error.

#include <pbx/contact/contact_laws.h>

#include "../tests.h"

using namespace pbx;
using pbx_tests::check;

namespace
{
  /** Whether setting @p entry of @p subsection to @p value is rejected,
   * when set or when read. */
  bool
  rejected(dealii::ParameterHandler &prm,
           const std::string        &subsection,
           const std::string        &entry,
           const std::string        &value)
  {
    bool thrown = false;
    prm.enter_subsection("Contact");
    if (!subsection.empty())
      prm.enter_subsection(subsection);
    try
      {
        prm.set(entry, value);
      }
    catch (const std::exception &)
      {
        thrown = true;
      }
    if (!subsection.empty())
      prm.leave_subsection();
    prm.leave_subsection();
    if (!thrown)
      try
        {
          const Contact::ContactLaws laws(prm);
        }
      catch (const std::exception &)
        {
          thrown = true;
        }
    return thrown;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(6);
  dealii::ParameterHandler prm;
  Contact::ContactLaws::declare_parameters(prm);
  {
    const Contact::ContactLaws laws(prm);
    for (unsigned int t = 0; t < Cohesive::n_interface_types; ++t)
      {
        std::cout << Cohesive::type_name(t)
                  << ": mu = " << laws.friction_coefficient(t) << "\n";
        check(laws.friction_coefficient(t) == 0.5,
              Cohesive::type_name(t) + ": default mu = 0.5");
      }
    std::cout << "search margin " << laws.search_margin << ", release slip "
              << laws.release_slip << ", sweeps " << laws.sweeps
              << ", tolerance " << laws.tolerance << "\n";
    check(laws.enabled && laws.search_margin == 0.25 &&
            laws.release_slip == 0.5 && laws.sweeps == 8 &&
            laws.tolerance == 0.05,
          "defaults: enabled, margin 0.25 h, release 0.5, at most 8 sweeps "
          "to 5 %");
  }
  prm.enter_subsection("Contact");
  prm.set("Enabled", false);
  prm.set("Sweeps", "20");
  prm.set("Tolerance", "0.001");
  prm.enter_subsection("Matrix");
  prm.set("Friction coefficient", "0.2");
  prm.leave_subsection();
  prm.leave_subsection();
  {
    const Contact::ContactLaws laws(prm);
    check(!laws.enabled && laws.sweeps == 20 && laws.tolerance == 0.001,
          "Enabled, Sweeps and Tolerance read");
    check(laws.friction_coefficient(Cohesive::matrix) == 0.2 &&
            laws.friction_coefficient(Cohesive::grain) == 0.5,
          "mu read per type");
  }
  check(rejected(prm, "Grain", "Friction coefficient", "-0.1"),
        "negative mu rejected");
  check(rejected(prm, "Grain", "Friction coefficient", "rough"),
        "malformed mu rejected");
  check(rejected(prm, "", "Sweeps", "0"), "zero sweeps rejected");
  check(rejected(prm, "", "Tolerance", "0"), "zero tolerance rejected");
  check(rejected(prm, "", "Search margin", "2"),
        "search margin above one element rejected");
  bool thrown = false;
  try
    {
      const Contact::ContactLaws laws(std::array<double, 3>{{0.5, -1, 0.5}});
    }
  catch (const std::exception &)
    {
      thrown = true;
    }
  check(thrown, "negative mu rejected by the constructor");
  return pbx_tests::exit_code();
}
