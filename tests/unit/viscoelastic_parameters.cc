// Parameters of the viscoelastic law: the defaults of doc/viscoelastic.md,
// the moduli the solver asks for, the history size, and the validation of a
// table given in the prm (positive values, equal lengths), with messages
// naming the entry.

#include <pbx/material/viscoelastic.h>

#include <deal.II/base/exceptions.h>

#include <iostream>
#include <memory>
#include <string>
#include <tests.h>

#include "viscoelastic_tools.h"

using namespace pbx::Material;
using namespace viscoelastic_tests;

namespace
{
  /** The exception text of creating a law from @p lines ("" if none). */
  std::string
  error_of(const std::string &lines)
  {
    try
      {
        make_law(lines);
      }
    catch (const dealii::ExceptionBase &e)
      {
        return e.what();
      }
    return "";
  }

  bool
  contains(const std::string &text, const std::string &part)
  {
    return text.find(part) != std::string::npos;
  }
  /** The "Additional information" of a deal.II exception, on one line. */
  std::string
  additional_information(const std::string &what)
  {
    const std::string key   = "Additional information:";
    std::size_t       start = what.find(key);
    if (start == std::string::npos)
      return what;
    start += key.size();
    const std::size_t end  = what.find("\n\n", start);
    std::string       text = what.substr(start, end - start), result;
    for (const char ch : text)
      if (!(ch == ' ' || ch == '\n') ||
          (!result.empty() && result.back() != ' '))
        result += (ch == '\n' ? ' ' : ch);
    while (!result.empty() && result.back() == ' ')
      result.pop_back();
    return result;
  }
} // namespace

int
main()
{
  pbx_tests::check(contains(BulkLawFactory::names(), "viscoelastic"),
                   "registered as 'viscoelastic'");
  const auto  law = make_law();
  const auto &ve  = dynamic_cast<const Viscoelastic &>(*law);
  const auto &p   = ve.get_parameters();
  std::cout << "name: " << law->name() << std::endl
            << "branches: " << p.moduli.size() << std::endl
            << "G0 (GPa): " << pbx_tests::rounded(law->shear_modulus() / 1e9, 6)
            << std::endl
            << "K + 4/3 G0 (GPa): "
            << pbx_tests::rounded(law->dilatational_modulus() / 1e9, 6)
            << std::endl
            << "E = 9 K G0/(3K + G0) (GPa): "
            << pbx_tests::rounded(law->youngs_modulus() / 1e9, 6) << std::endl
            << "history values per cell: " << law->n_history_values()
            << std::endl
            << "tau_1, tau_22 (s): " << p.relaxation_times.front() << ", "
            << p.relaxation_times.back() << std::endl;
  pbx_tests::check(std::abs(law->shear_modulus() / 1e9 - 2.156) < 5e-4,
                   "G0 = 2.156 GPa");
  pbx_tests::check(std::abs(law->dilatational_modulus() -
                            (3.65e9 + 4. / 3. * law->shear_modulus())) < 1,
                   "dilatational modulus K + 4/3 G0");
  pbx_tests::check(law->n_history_values() == 13 + 5 * 22,
                   "13 + 5 x 22 history values");
  pbx_tests::check(p.relaxation_times.front() == 1.5e7 &&
                     p.relaxation_times.back() == 1.5e-14 &&
                     p.moduli.front() == 4.1687e3 &&
                     p.moduli.back() == 7.5858e7 && p.bulk_modulus == 3.65e9 &&
                     p.C1 == 6.5 && p.C2 == 120. &&
                     p.reference_temperature == 292. &&
                     p.long_term_modulus == 0.,
                   "defaults of doc/viscoelastic.md");

  // A table in any order is sorted by decreasing relaxation time.
  const auto  law2 = make_law("set Prony moduli = 1e6, 2e6, 3e6\n"
                              "set Relaxation times = 1e-6, 1e-3, 1e-9\n");
  const auto &p2   = dynamic_cast<const Viscoelastic &>(*law2).get_parameters();
  pbx_tests::check(p2.moduli[0] == 2e6 && p2.moduli[1] == 1e6 &&
                     p2.moduli[2] == 3e6 && p2.relaxation_times[0] == 1e-3,
                   "branches sorted by decreasing relaxation time");

  // Validation.
  const std::string e1 = error_of("set Prony moduli = 1e6, 2e6\n");
  pbx_tests::check(contains(e1, "'Prony moduli' has 2 values") &&
                     contains(e1, "'Relaxation times' has 22"),
                   "unequal lengths named");
  const std::string e2 = error_of("set Prony moduli = 1e6, 2e6, -3e6\n"
                                  "set Relaxation times = 1, 2, 3\n");
  pbx_tests::check(contains(e2, "'Prony moduli': value 3 (-3e+06)"),
                   "negative modulus named");
  const std::string e3 = error_of("set Prony moduli = 1e6, 2e6, 3e6\n"
                                  "set Relaxation times = 1, 0, 3\n");
  pbx_tests::check(contains(e3, "'Relaxation times': value 2 (0)"),
                   "zero relaxation time named");
  pbx_tests::check(contains(error_of("set Bulk modulus = 0\n"),
                            "'Bulk modulus'"),
                   "bulk modulus named");
  pbx_tests::check(contains(error_of("set Long-term shear modulus = -1\n"),
                            "'Long-term shear modulus'"),
                   "long-term modulus named");
  pbx_tests::check(contains(error_of("set WLF C2 = -5\n"), "'WLF C2'"),
                   "WLF C2 named");
  pbx_tests::check(contains(error_of("set Prony moduli = 1e6, abc\n"),
                            "Prony moduli"),
                   "non-number rejected");
  std::cout << additional_information(e2) << std::endl;
  return pbx_tests::exit_code();
}
