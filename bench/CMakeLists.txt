# Google Benchmark harness; bench/run_neighbour_targets.sh runs it and prints the summary.
function(sph_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sph2d sph_warnings benchmark::benchmark)
endfunction()

sph_benchmark(neighbours_bench neighbours_bench.cpp)
sph_benchmark(kernels_bench kernels_bench.cpp)
sph_benchmark(solver_bench solver_bench.cpp)
sph_benchmark(refinement_bench refinement_bench.cpp)
sph_benchmark(stages_bench stages_bench.cpp)
