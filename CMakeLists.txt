cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})

# Release unless asked otherwise (the explicit loop is what we measure).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()
deal_ii_initialize_cached_variables()

# Debian's deal.II hands its own package build's -g to every program built
# with it. Debug information does not change the code, but it adds 100 MB
# to each precompiled header and makes every compile slower (a test program
# 8.6 -> 4.9 s, doc/benchmark.md, Build). Kept only when asked for.
option(PBX_DEBUG_INFO "Keep debug information (-g) in Release builds" OFF)
if(NOT PBX_DEBUG_INFO)
  string(REGEX REPLACE "(^| )-g( |$)" " " DEAL_II_CXX_FLAGS "${DEAL_II_CXX_FLAGS}")
endif()

# The instruction set of the compiling machine (AVX2, AVX-512 where it has
# them) instead of Debian's baseline x86-64 (SSE2): the binder law and the
# face loop do the same arithmetic in fewer instructions. Multiply-adds are
# not fused (-ffp-contract=off), so the results are the same to the bit as
# without the option (doc/benchmark.md). A program built so runs only on
# processors with the same instructions: turn it off to build for other
# machines (a cluster whose compute nodes differ from the node that builds,
# doc/cluster.md).
option(PBX_NATIVE "Compile for the processor of the machine that builds (-march=native)" ON)
if(PBX_NATIVE)
  string(APPEND DEAL_II_CXX_FLAGS " -march=native -ffp-contract=off")
endif()

# Loops marked `#pragma omp simd` (no threads: only the vectorization
# directive) are vectorized even where -O2's cost model would not; their
# lanes do each iteration's arithmetic exactly as the scalar loop does.
# Square roots do not set errno (-fno-math-errno), so that they can run in
# such lanes; their values are the same.
string(APPEND DEAL_II_CXX_FLAGS " -fopenmp-simd -fno-math-errno")

project(pbx-cfem CXX)

# What pbx-cfem does not use of deal.II's dependencies is left out of every
# compile and link (doc/benchmark.md, Build):
# * Every deal.II header starts with config.h, which includes Open MPI's C++
#   bindings (1 s per translation unit) and, through numbers.h, the whole of
#   Trilinos' Sacado (automatic differentiation, 3 s per translation unit
#   and an eighth of the precompiled headers). Open MPI's own switch leaves
#   out the bindings; Sacado's include guard, defined beforehand, leaves out
#   Sacado. A deal.II header that needed Sacado would stop the compile with
#   an error, not change what it compiles.
# * deal.II's target hands every program it links all 220 libraries deal.II
#   was built with (Trilinos, PETSc, MUMPS, ...), which the linker opens one
#   by one. The programs here call deal.II, Teuchos' core, MPI, HDF5, TBB,
#   Boost, zlib and PETSc (whose headers count MPI calls) directly;
#   libdeal.ii loads the rest at run time. A call into another one fails
#   the link with an undefined reference.
option(PBX_LEAN_DEAL_II
  "Leave Open MPI's C++ bindings, Sacado and the libraries pbx-cfem does not call out of its compiles and links" ON)
if(PBX_LEAN_DEAL_II)
  string(APPEND DEAL_II_CXX_FLAGS " -DOMPI_SKIP_MPICXX -DSACADO_HPP")
  if(NOT DEAL_II_TARGET_CONFIG_INCLUDED)
    include(${DEAL_II_TARGET_CONFIG})
    set(DEAL_II_TARGET_CONFIG_INCLUDED TRUE)
  endif()
  foreach(_deal_ii ${DEAL_II_TARGET_DEBUG} ${DEAL_II_TARGET_RELEASE})
    get_target_property(_libraries ${_deal_ii} INTERFACE_LINK_LIBRARIES)
    set(_called)
    foreach(_library ${_libraries})
      if(_library MATCHES "/lib(tbb|trilinos_teuchoscore|boost_[a-z_]+|mpi|z|hdf5|petsc)\\.so[.0-9]*$")
        list(APPEND _called ${_library})
      endif()
    endforeach()
    set_target_properties(${_deal_ii} PROPERTIES INTERFACE_LINK_LIBRARIES "${_called}")
  endforeach()
endif()

# The core library: every model, the mesh, the solver and the output.
# Shared, because models register themselves in static initializers.
set(PBX_SOURCES
  source/base/checkpoint.cc
  source/base/parameter_file.cc
  source/cohesive/bilinear_law.cc
  source/cohesive/cohesive_forces.cc
  source/cohesive/zone_criteria.cc
  source/material/bulk_forces.cc
  source/material/bulk_law.cc
  source/material/neo_hookean.cc
  source/material/saint_venant_kirchhoff.cc
  source/material/viscoelastic.cc
  source/mesh/crossed_mesh.cc
  source/microstructure/microstructure.cc
  source/microstructure/uniform.cc
  source/microstructure/circles.cc
  source/microstructure/box_index.cc
  source/microstructure/size_distribution.cc
  source/microstructure/mesh_samples.cc
  source/microstructure/grain_set.cc
  source/microstructure/grain_packing.cc
  source/microstructure/power_diagram.cc
  source/microstructure/generated_grains.cc
  source/microstructure/normal_circles.cc
  source/microstructure/bimodal_circles.cc
  source/microstructure/diamonds.cc
  source/microstructure/multifaceted.cc
  source/microstructure/gray_image.cc
  source/microstructure/image.cc
  source/microstructure/statistics.cc
  source/contact/contact_surfaces.cc
  source/contact/contact_laws.cc
  source/heat/temperature_field.cc
  source/mesh/flat_mesh.cc
  source/solver/loading.cc
  source/solver/phase.cc
  source/solver/support_planes.cc
  source/solver/stable_time_step.cc
  source/solver/time_stepping.cc
  source/solver/simulation.cc
  source/solver/simulation_run.cc
  source/postprocess/postprocessor.cc
  source/postprocess/curve_analysis.cc
  source/postprocess/history.cc
  source/postprocess/fields.cc
  source/postprocess/cracks.cc
  source/postprocess/temperature_histogram.cc
  source/postprocess/summary.cc
  )
add_library(pbx-core SHARED ${PBX_SOURCES})
if(PBX_NATIVE)
  # GCC 12 sees a use of an uninitialized slot in Boost.Geometry's R*-tree
  # (its fixed heap of 17, box_index.cc) when it compiles for AVX: a false
  # warning, silenced for that file alone, which is compiled on its own.
  set_source_files_properties(source/microstructure/box_index.cc PROPERTIES
    COMPILE_OPTIONS -Wno-maybe-uninitialized SKIP_UNITY_BUILD_INCLUSION ON)
endif()
# Compiled in batches of six sources: each batch loads the precompiled
# header once (the library's clean build 129 -> 72 s on two cores; a change
# to one source recompiles its batch).
option(PBX_UNITY_BUILD "Compile the core library in batches of six sources" ON)
if(PBX_UNITY_BUILD)
  set_target_properties(pbx-core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
endif()
# The deal.II headers most translation units parse, compiled once.
if(COMMAND target_precompile_headers)
  target_precompile_headers(pbx-core PRIVATE
    <deal.II/base/mpi.h> <deal.II/base/parameter_handler.h>
    <deal.II/lac/la_parallel_vector.h> <deal.II/dofs/dof_handler.h>
    <deal.II/distributed/fully_distributed_tria.h> <deal.II/fe/fe_system.h>
    <deal.II/numerics/data_out.h> <string> <vector>)
endif()
target_include_directories(pbx-core PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(pbx-core)
find_package(PNG REQUIRED)
target_link_libraries(pbx-core PNG::PNG)

add_executable(pbx-cfem source/main.cc)
deal_ii_setup_target(pbx-cfem)
target_link_libraries(pbx-cfem pbx-core)
# Relinked when the library changes: the test harness reruns the app tests
# only when the program is newer than their output (tests/unit likewise).
set_property(TARGET pbx-cfem APPEND PROPERTY LINK_DEPENDS $<TARGET_FILE:pbx-core>)

add_executable(benchmark_microstructure contrib/benchmark_microstructure.cc)
deal_ii_setup_target(benchmark_microstructure)
target_link_libraries(benchmark_microstructure pbx-core)
add_executable(benchmark_binder contrib/benchmark_binder.cc)
deal_ii_setup_target(benchmark_binder)
target_link_libraries(benchmark_binder pbx-core)
# (no deal.II headers: what the machine gives, for contrib/benchmark)
add_executable(benchmark_probe contrib/benchmark_probe.cc)
deal_ii_setup_target(benchmark_probe)
add_executable(verify_cases contrib/verify_cases.cc)
deal_ii_setup_target(verify_cases)
target_link_libraries(verify_cases pbx-core)
target_include_directories(verify_cases PRIVATE ${CMAKE_SOURCE_DIR}/tests)

enable_testing()
add_subdirectory(tests)
