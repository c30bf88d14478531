// Eq. 17: frictional heat Q generated between two materials is split as
// Q_1 / Q_2 = sqrt(k_1 rho_1 c_1 / (k_2 rho_2 c_2)) with Q_1 + Q_2 = Q;
// identical materials take half each, swapping the materials swaps the parts.
// The parameters of subsection "Heat": defaults and parsing.

#include <pbx/heat/temperature_field.h>

#include <sstream>

#include "../tests.h"

using pbx_tests::check;
using pbx_tests::rounded;

int
main()
{
  using pbx::Heat::split_frictional_heat;
  using pbx::Heat::ThermalProperties;
  const ThermalProperties hmx{1580, 1254, 0.40}, estane{900, 1500, 0.14};
  const double            Q = 1.7e-3;

  const auto   split = split_frictional_heat(Q, hmx, estane);
  const double ratio = std::sqrt(0.40 * 1580 * 1254 / (0.14 * 900 * 1500));
  std::cout << "effusivity HMX " << rounded(hmx.effusivity(), 5) << ", Estane "
            << rounded(estane.effusivity(), 5) << " J/(m^2 K s^0.5)\n"
            << "Q_HMX / Q " << rounded(split.first / Q, 6) << ", Q_Estane / Q "
            << rounded(split.second / Q, 6) << ", ratio "
            << rounded(split.first / split.second, 6) << "\n";
  check(pbx_tests::relative_error(split.first / split.second, ratio) < 1e-14,
        "Q_1 / Q_2 = sqrt(k1 rho1 c1 / (k2 rho2 c2))");
  check(split.first + split.second == Q, "Q_1 + Q_2 = Q exactly");

  const auto same = split_frictional_heat(Q, hmx, hmx);
  check(same.first == 0.5 * Q && same.second == 0.5 * Q,
        "identical materials: half each");
  const auto swapped = split_frictional_heat(Q, estane, hmx);
  check(pbx_tests::relative_error(swapped.first, split.second) < 1e-15 &&
          pbx_tests::relative_error(swapped.second, split.first) < 1e-15,
        "swapping the materials swaps the parts");
  const ThermalProperties insulator{900, 1500, 0};
  const auto              one_sided = split_frictional_heat(Q, hmx, insulator);
  check(one_sided.first == Q && one_sided.second == 0,
        "a side with k = 0 takes nothing");

  // Parameters
  dealii::ParameterHandler prm;
  pbx::Heat::Parameters::declare_parameters(prm);
  pbx::Heat::Parameters defaults;
  defaults.parse_parameters(prm);
  std::cout << "defaults: mode conduction "
            << (defaults.mode == pbx::Heat::Mode::conduction) << ", k binder "
            << defaults.conductivity[0] << ", k grain "
            << defaults.conductivity[1] << " W/(m K), interval "
            << defaults.thermal_step_interval << " s, thresholds "
            << defaults.hot_spot_thresholds.size() << "\n";
  check(defaults.mode == pbx::Heat::Mode::conduction &&
          defaults.conductivity[0] == 0.14 && defaults.conductivity[1] == 0.40,
        "defaults of doc/heat.md");
  prm.parse_input_from_string("subsection Heat\n set Mode = adiabatic\n"
                              " set Grain conductivity = 0.5\n"
                              " set Hot spot thresholds = 600, 350\nend\n");
  pbx::Heat::Parameters parsed;
  parsed.parse_parameters(prm);
  check(parsed.mode == pbx::Heat::Mode::adiabatic &&
          parsed.conductivity[1] == 0.5 &&
          parsed.hot_spot_thresholds == std::vector<double>({350., 600.}),
        "parsed: adiabatic, k grain, sorted thresholds");
  prm.parse_input_from_string("subsection Heat\n set Mode = off\nend\n");
  parsed.parse_parameters(prm);
  check(parsed.mode == pbx::Heat::Mode::off, "parsed: off");
  bool rejected = false;
  try
    {
      prm.parse_input_from_string("subsection Heat\n set Mode = on\nend\n");
    }
  catch (const std::exception &)
    {
      rejected = true;
    }
  check(rejected, "unknown mode rejected");
  return pbx_tests::exit_code();
}
