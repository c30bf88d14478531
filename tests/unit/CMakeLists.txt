set(TEST_LIBRARIES pbx-core)
include_directories(${CMAKE_SOURCE_DIR}/tests)
deal_ii_pickup_tests()

# One precompiled header for all test programs: each includes the solver's
# headers, which take most of its compile time. Built once with pch_host.cc,
# with the flags of the test programs.
if(COMMAND target_precompile_headers)
  # Not linked with pbx-core, so that its header is built while the
  # library compiles.
  add_executable(pch-host EXCLUDE_FROM_ALL pch_host.cc)
  deal_ii_setup_target(pch-host)
  target_include_directories(pch-host PRIVATE ${CMAKE_SOURCE_DIR}/include)
  target_precompile_headers(pch-host PRIVATE
    <pbx/solver/simulation.h> <deal.II/base/mpi.h> <iostream> <string>)
endif()
get_property(_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(_target ${_targets})
  if(_target MATCHES "\\.(release|debug)$")
    add_dependencies(test-programs ${_target})
    # Relinked when the library changes, so that the harness, which reruns a
    # test when its program is newer than its output, does not keep the
    # output of the library before.
    set_property(TARGET ${_target} APPEND PROPERTY LINK_DEPENDS $<TARGET_FILE:pbx-core>)
    if(COMMAND target_precompile_headers)
      target_precompile_headers(${_target} REUSE_FROM pch-host)
      # The harness's empty interrupt_guard.cc would load the 560 MB header
      # for nothing (4 s).
      get_target_property(_sources ${_target} SOURCES)
      foreach(_source ${_sources})
        if(_source MATCHES "interrupt_guard\\.cc$")
          set_source_files_properties(${_source} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
        endif()
      endforeach()
    endif()
  endif()
endforeach()
