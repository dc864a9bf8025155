# Warnings for our own targets only (dependencies' headers are included as SYSTEM).
add_library(sph_warnings INTERFACE)
target_compile_options(sph_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(CMAKE_BUILD_TYPE STREQUAL "Release")
  # -march is left to the user (CMAKE_CXX_FLAGS) so that binaries stay portable.
  add_compile_options(-O3)
endif()

if(SPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
