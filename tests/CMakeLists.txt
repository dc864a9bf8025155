include(GoogleTest)

# One executable per floor of src/, each a set of GoogleTest suites.
function(sph_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sph2d sph_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # ctest runs cases side by side: threads that sleep at barriers instead of spinning keep an
  # oversubscribed machine from slowing OpenMP teams by orders of magnitude.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endfunction()

sph_test(particles_test particles/particle_store_test.cpp)
sph_test(kernels_test kernels/kernels_test.cpp)
sph_test(neighbours_test neighbours/neighbour_search_test.cpp neighbours/skinned_lists_test.cpp support/allocation_counter.cpp)
sph_test(io_test io/io_test.cpp)
target_link_libraries(io_test PRIVATE ${VTK_LIBRARIES})  # reads the files back with VTK's readers
sph_test(time_test time/integrators_test.cpp)
sph_test(physics_test physics/lattice_gradients_test.cpp physics/brute_force_physics_test.cpp)
sph_test(solver_test solver/solver_test.cpp solver/boundary_lists_test.cpp support/allocation_counter.cpp)
sph_test(methods_test solver/methods_test.cpp)
sph_test(refinement_test refinement/refinement_test.cpp)
sph_test(geometry_test geometry/geometry_test.cpp)
sph_test(boundary_test boundary/walls_test.cpp boundary/open_boundaries_test.cpp)
sph_test(scene_test scene/scene_test.cpp)
target_compile_definitions(scene_test PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # reads docs/guide/scenes.md
sph_test(diagnostics_test diagnostics/dam_break_test.cpp diagnostics/stability_test.cpp diagnostics/gas_breakthrough_test.cpp diagnostics/probes_test.cpp)
sph_test(runner_test runner/smoke_test.cpp runner/study_test.cpp runner/tank_drain_test.cpp runner/checkpoint_test.cpp runner/thread_governor_test.cpp runner/still_water_test.cpp runner/convergence_test.cpp runner/elliptical_drop_test.cpp)
target_compile_definitions(runner_test PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # reads docs/examples/

# The real binary on hostile input: exit codes, messages, signals (tests/app/cli_test.sh).
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_test.sh $<TARGET_FILE:sph>)
set_tests_properties(cli PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# The validation suite: hours of runs, so not in the default test run (scripts/test.sh leaves the
# label out); ctest --test-dir build -L validation, or scripts/validate.sh.
add_test(NAME validation COMMAND ${PROJECT_SOURCE_DIR}/scripts/validate.sh ${PROJECT_SOURCE_DIR}/out/validation)
set_tests_properties(validation PROPERTIES LABELS validation TIMEOUT 14400)

# The run over MPI processes against the serial run, at 1 to 4 processes (more than the cores:
# --oversubscribe), one thread each.
if(SPH_MPI)
  add_executable(distributed_test distributed/distributed_test.cpp)
  target_link_libraries(distributed_test PRIVATE sph2d_mpi sph_warnings GTest::gtest)
  foreach(np 1 2 3 4)
    add_test(NAME distributed_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe $<TARGET_FILE:distributed_test>)
    set_tests_properties(distributed_np${np} PROPERTIES LABELS unit TIMEOUT 900 PROCESSORS ${np}
      ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
  add_test(NAME distributed_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/distributed_cli_test.sh $<TARGET_FILE:sph> ${MPIEXEC_EXECUTABLE})
  set_tests_properties(distributed_cli PROPERTIES LABELS unit TIMEOUT 300 PROCESSORS 2
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
