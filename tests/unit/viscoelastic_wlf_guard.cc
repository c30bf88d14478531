// The WLF guard: a binder cell at or below T0 - C2 + 10 K (182 K with the
// defaults) stops the update with a message naming the limit, instead of
// producing a singular shift factor; just above the limit the update works.
// The limit follows T0 and C2 from the parameters.

#include <pbx/material/viscoelastic.h>

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <tests.h>
#include <vector>

#include "viscoelastic_tools.h"

using namespace pbx::Material;
using namespace viscoelastic_tests;

namespace
{
  /** Update a batch of two cells; return the exception text ("" if none). */
  std::string
  try_update(const BulkLaw &law, const double T_second_cell)
  {
    std::vector<double> history(law.history_size(2));
    law.initialize_history(history.data(), 2);
    const double F_old[8] = {1, 0, 0, 1, 1, 0, 0, 1};
    const double F[8]     = {1.01, 0, 0, 1, 1.01, 0, 0, 1};
    const double T[2]     = {296., T_second_cell};
    double       P[8], psi[2], d[2];
    CellBatch    batch;
    batch.n_cells       = 2;
    batch.F             = F;
    batch.F_old         = F_old;
    batch.temperature   = T;
    batch.history       = history.data();
    batch.P             = P;
    batch.stored_energy = psi;
    batch.dissipation   = d;
    try
      {
        law.update(1e-9, batch);
      }
    catch (const dealii::ExceptionBase &e)
      {
        return e.what();
      }
    bool finite = true;
    for (const double p : P)
      finite = finite && std::isfinite(p);
    return finite ? "" : "non-finite stress";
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
  const auto  law = make_law();
  const auto &ve  = dynamic_cast<const Viscoelastic &>(*law);
  std::cout << "lowest temperature: " << ve.lowest_temperature() << " K"
            << std::endl;
  pbx_tests::check(ve.lowest_temperature() == 182., "limit T0 - C2 + 10 K");

  pbx_tests::check(try_update(*law, 182.5).empty(), "182.5 K runs");
  pbx_tests::check(try_update(*law, 233.).empty(), "233 K runs");
  for (const double T : {182., 181., 172., 150., -1.})
    {
      const std::string message = try_update(*law, T);
      pbx_tests::check(contains(message, "T0 - C2 + 10 K = 182 K") &&
                         contains(message,
                                  "Bulk law viscoelastic: temperature"),
                       std::to_string(int(T)) + " K stops with the limit");
    }
  pbx_tests::check(
    contains(try_update(*law, std::numeric_limits<double>::quiet_NaN()),
             "182 K"),
    "NaN temperature stops");

  // The limit moves with T0 and C2.
  const auto other = make_law("set WLF C2 = 100\nset WLF reference "
                              "temperature = 300\n");
  pbx_tests::check(try_update(*other, 211.).empty(),
                   "C2 = 100, T0 = 300: 211 K runs");
  pbx_tests::check(contains(try_update(*other, 210.), "= 210 K"),
                   "C2 = 100, T0 = 300: 210 K stops");

  // Print one message in full.
  std::cout << additional_information(try_update(*law, 180.)) << std::endl;
  return pbx_tests::exit_code();
}
