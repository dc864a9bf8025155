# Every dependency comes from a Debian package; a missing one stops configuration with the package
# to install (scripts/install-deps.sh installs them all).
function(sph_require found package)
  if(NOT ${found})
    message(FATAL_ERROR "sph2d: missing dependency. Install the Debian package '${package}' "
                        "(apt-get install ${package}, or run scripts/install-deps.sh as root).")
  endif()
endfunction()

find_package(Eigen3 3.3 QUIET NO_MODULE)
sph_require(Eigen3_FOUND libeigen3-dev)

find_package(OpenMP QUIET COMPONENTS CXX)
sph_require(OpenMP_CXX_FOUND libomp-dev)

find_package(VTK 9 QUIET COMPONENTS CommonCore CommonDataModel IOXML IOImage RenderingFreeType)
sph_require(VTK_FOUND libvtk9-dev)

find_package(GIF 5 QUIET)
sph_require(GIF_FOUND libgif-dev)

find_package(jsoncpp QUIET CONFIG)
sph_require(jsoncpp_FOUND libjsoncpp-dev)

find_package(yaml-cpp QUIET)
sph_require(yaml-cpp_FOUND libyaml-cpp-dev)

find_package(CLI11 QUIET CONFIG)
sph_require(CLI11_FOUND libcli11-dev)

if(SPH_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
  sph_require(MPI_CXX_FOUND libopenmpi-dev)
  # The library itself, not Debian's CMake target, which also asks for libptscotch-dev's files.
  find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos)
  find_library(ZOLTAN_LIBRARY trilinos_zoltan)
  sph_require(ZOLTAN_LIBRARY libtrilinos-zoltan-dev)
endif()

if(SPH_BUILD_TESTS)
  find_package(GTest QUIET)
  sph_require(GTest_FOUND libgtest-dev)
endif()
if(SPH_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  sph_require(benchmark_FOUND libbenchmark-dev)
endif()
