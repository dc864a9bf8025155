add_executable(sph main.cpp)
target_link_libraries(sph PRIVATE sph2d sph_warnings CLI11::CLI11)
