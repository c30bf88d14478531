set(TEST_LIBRARIES pbx-core)
include_directories(${CMAKE_SOURCE_DIR}/tests)
deal_ii_pickup_tests()

# One precompiled header for all test programs: each includes the solver's
# headers, which take most of its compile time. Built once with pch_host.cc,
# with the flags of the test programs.
if(COMMAND target_precompile_headers)
  add_executable(pch-host EXCLUDE_FROM_ALL pch_host.cc)
  deal_ii_setup_target(pch-host)
  target_link_libraries(pch-host pbx-core)
  target_precompile_headers(pch-host PRIVATE
    <pbx/solver/simulation.h> <deal.II/base/mpi.h> <iostream> <string>)
  get_property(_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(_target ${_targets})
    if(_target MATCHES "\\.(release|debug)$")
      target_precompile_headers(${_target} REUSE_FROM pch-host)
    endif()
  endforeach()
endif()
