# The sph2d library: all physics, search, scenes and I/O. Apps, tests and benchmarks link it.
add_library(sph2d
  sph/particles/particle_store.cpp
  sph/particles/cell_grid.cpp
  sph/particles/spatial_sort.cpp
  sph/kernels/kernels.cpp
  sph/neighbours/neighbour_search.cpp
  sph/neighbours/brute_force.cpp
  sph/neighbours/linked_cells.cpp
  sph/neighbours/quadtree.cpp
)
target_include_directories(sph2d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph2d
  PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen
  PRIVATE sph_warnings)
