// Generator "diamonds": the volume fraction measured on a 30 um mesh of a
// 3 mm square is within 0.01 of the target at 0.42, 0.69, 0.74, and no two
// grains overlap.

#include "microstructure_tools.h"

int
main()
{
  pbx_tests::check_generator("diamonds", {0.42, 0.69, 0.74}, {{"Seed", "3"}});
  return pbx_tests::exit_code();
}
