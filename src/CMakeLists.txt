# The sph2d library: all physics, search, scenes and I/O. Apps, tests and benchmarks link it.
add_library(sph2d
  sph/particles/particle_store.cpp
  sph/particles/cell_grid.cpp
  sph/particles/spatial_sort.cpp
  sph/particles/particle_transfer.cpp
  sph/kernels/kernels.cpp
  sph/neighbours/neighbour_search.cpp
  sph/neighbours/brute_force.cpp
  sph/neighbours/linked_cells.cpp
  sph/neighbours/quadtree.cpp
  sph/neighbours/periodic_search.cpp
  sph/neighbours/skinned_lists.cpp
  sph/time/scheme.cpp
  sph/time/leapfrog.cpp
  sph/time/verlet.cpp
  sph/time/time_step.cpp
  sph/time/time_bins.cpp
  sph/time/binned_leapfrog.cpp
  sph/time/binned_verlet.cpp
  sph/physics/smoothing_length.cpp
  sph/refinement/refinement.cpp
  sph/refinement/split_error.cpp
  sph/solver/boundary_lists.cpp
  sph/solver/solver.cpp
  sph/solver/distribution.cpp
  sph/boundary/open_boundaries.cpp
  sph/boundary/walls.cpp
  sph/geometry/shapes.cpp
  sph/geometry/lattice.cpp
  sph/scene/expression.cpp
  sph/scene/scene_reader.cpp
  sph/scene/scene_parser.cpp
  sph/scene/scene_builder.cpp
  sph/scene/size_estimate.cpp
  sph/scene/builtin_scenes.cpp
  sph/scene/key_reference.cpp
  sph/diagnostics/flow_diagnostics.cpp
  sph/diagnostics/enclosed_voids.cpp
  sph/diagnostics/gas_breakthrough.cpp
  sph/diagnostics/probes.cpp
  sph/diagnostics/stability_criteria.cpp
  sph/diagnostics/flow_measures.cpp
  sph/diagnostics/dam_break.cpp
  sph/runner/run.cpp
  sph/runner/run_record.cpp
  sph/runner/run_outputs.cpp
  sph/runner/analysis_probe.cpp
  sph/runner/report.cpp
  sph/runner/split_error_map.cpp
  sph/runner/study.cpp
  sph/runner/converged_reference.cpp
  sph/runner/diagnostics_plot.cpp
  sph/runner/probe_series.cpp
  sph/runner/picture_series.cpp
  sph/runner/check.cpp
  sph/runner/output_folder.cpp
  sph/runner/thread_governor.cpp
  sph/io/file_output.cpp
  sph/io/output_directory.cpp
  sph/io/names.cpp
  sph/io/csv_writer.cpp
  sph/io/json_output.cpp
  sph/io/vtk_series_writer.cpp
  sph/io/particle_image.cpp
  sph/io/text.cpp
  sph/io/gif_movie.cpp
  sph/io/gnuplot.cpp
  sph/io/archive.cpp
)
target_include_directories(sph2d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph2d
  PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen JsonCpp::JsonCpp yaml-cpp
  PRIVATE sph_warnings ${VTK_LIBRARIES} GIF::GIF)

# The distributed run (solver/distribution.hpp over MPI, the partition by Zoltan): only with
# SPH_MPI, so that the serial library needs neither.
if(SPH_MPI)
  add_library(sph2d_mpi sph/distributed/zoltan_partition.cpp sph/distributed/mpi_distribution.cpp)
  target_include_directories(sph2d_mpi SYSTEM PRIVATE ${ZOLTAN_INCLUDE_DIR})
  target_link_libraries(sph2d_mpi PUBLIC sph2d MPI::MPI_CXX PRIVATE sph_warnings ${ZOLTAN_LIBRARY})
  target_compile_definitions(sph2d_mpi PUBLIC SPH_WITH_MPI)
endif()
