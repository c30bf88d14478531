# deal.II's test harness: tests/unit/<name>.cc link pbx-core, tests/app/<name>.prm
# run pbx-cfem; each is compared with <name>.output by numdiff.
find_program(NUMDIFF_EXECUTABLE NAMES numdiff)
if(NOT NUMDIFF_EXECUTABLE)
  message(FATAL_ERROR "numdiff is needed for the tests (apt-get install numdiff)")
endif()
# Everything the tests run, in one target: `make -j2 test-programs` builds
# the test programs side by side and alongside the library (targets named
# one by one on make's command line are built one after the other). The
# test programs add themselves (unit/CMakeLists.txt).
add_custom_target(test-programs)
get_property(_targets DIRECTORY ${CMAKE_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
add_dependencies(test-programs ${_targets})
add_subdirectory(unit)
add_subdirectory(app)

# The checked-in parameter reference is what the program prints.
add_test(NAME doc/parameters_reference
  COMMAND sh -c "$<TARGET_FILE:pbx-cfem> --print-parameters | diff -u ${CMAKE_SOURCE_DIR}/doc/parameters.prm -")

# Every shipped scene is a valid parameter file.
file(GLOB _scenes RELATIVE ${CMAKE_SOURCE_DIR}/prm ${CMAKE_SOURCE_DIR}/prm/*.prm
  ${CMAKE_SOURCE_DIR}/prm/verify/*.prm)
foreach(_scene ${_scenes})
  add_test(NAME prm/validate/${_scene}
    COMMAND pbx-cfem --validate ${CMAKE_SOURCE_DIR}/prm/${_scene})
endforeach()

# A run killed with SIGKILL resumes from its checkpoint, identical to an
# uninterrupted one.
add_test(NAME app/checkpoint_kill
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_kill.sh
          $<TARGET_FILE:pbx-cfem> ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_kill)

# The set-up in groups (Geometry/Set-up group size) on 3 and 4 processes
# gives the results of 1 process.
add_test(NAME app/mpi_groups
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi_groups.sh
          $<TARGET_FILE:pbx-cfem> ${CMAKE_CURRENT_BINARY_DIR}/mpi_groups)

# contrib/verify on its cheaper cases without their finest levels: the
# observed orders (Prony update under sinusoidal loading 2, frictional work
# 1, heat kernel 2), the exact cases (fracture energy = Phi0 x crack
# length, Prony relaxation and constant rate) and the bounds (wave speed
# against the closed form with the faces' compliance, ledger closure and
# the stress-strain curve against the step) are checked (--check).
add_test(NAME contrib/verify_quick
  COMMAND python3 ${CMAKE_SOURCE_DIR}/contrib/verify --build ${CMAKE_BINARY_DIR}
          --quick --check --no-doc --out ${CMAKE_CURRENT_BINARY_DIR}/verify_quick
          --only wave_hmx,prony_relaxation,prony_constant_rate,prony_sinusoid,fracture_mode_I,fracture_mixed_mode,friction_work,heat_kernel,time_step)

# A subset of the stability map (doc/stability.md): the base scene, the
# 1000 m/s impact, a stiff cohesive law (eta0 = 1e-5, unstable before the
# crossing fix), the soft binder at 450 K and the fixed-anvil corner at
# 15 um with neo-Hookean grains (a silent wrong answer before faces whose
# sides turn over failed as a whole) must each be stable or stop cleanly
# within the residual bound.
add_test(NAME contrib/stability_ci
  COMMAND python3 ${CMAKE_SOURCE_DIR}/contrib/stability --build ${CMAKE_BINARY_DIR}
          --check --no-doc --jobs 1 --out ${CMAKE_CURRENT_BINARY_DIR}/stability_ci
          --only base_confined,v1000_unconfined,eta0_1e-05_confined,T450K_confined,h15um_grain_neo_hookean_unconfined)

# contrib/random-scenes on eight scenes of seed 3 (about 25 s): each must
# reach its end with |residual|/W <= 0.5 % at every history row or stop
# with the program's own message; a crash or a non-finite energy fails.
add_test(NAME contrib/random_scenes_quick
  COMMAND python3 ${CMAKE_SOURCE_DIR}/contrib/random-scenes --build ${CMAKE_BINARY_DIR}
          --seed 3 --count 8 --jobs 1 --out ${CMAKE_CURRENT_BINARY_DIR}/random_scenes_quick)

# contrib/study on its reduced set-up: the grain-fraction runs behind the
# temperature histograms (Fig. 16) and the four morphologies (Figs. 19-21)
# must each reach their end with finite results and |residual|/W <= 0.5 %
# at every history row.
add_test(NAME contrib/study_quick
  COMMAND python3 ${CMAKE_SOURCE_DIR}/contrib/study histograms,morphology
          --quick --check --no-doc --seeds 1 --jobs 1
          --out ${CMAKE_CURRENT_BINARY_DIR}/study_quick --build ${CMAKE_BINARY_DIR})
