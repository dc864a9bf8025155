add_subdirectory(sph)
