// Generator "multifaceted": the volume fraction measured on a 30 um mesh of a
// 3 mm square is within 0.01 of the target at 0.42, 0.69, 0.82, and no two
// grains overlap.

#include "microstructure_tools.h"

int
main()
{
  pbx_tests::check_generator("multifaceted",
                             {0.42, 0.69, 0.82},
                             {{"Seed", "3"}});
  return pbx_tests::exit_code();
}
