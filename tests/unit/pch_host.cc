// The precompiled header of the test programs is built with this file
// (tests/unit/CMakeLists.txt); it is no test.
#include "../simulation_helper.h"

int
main()
{
  return 0;
}
