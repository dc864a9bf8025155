#pragma once
// `sph check`: a scene validated without running it. The estimate (scene/size_estimate.hpp) first, so
// that a scene too big is refused before anything is built; then the particles are built and the
// solver's first step chosen, for the exact counts and dt.

#include <filesystem>
#include <string>

#include "sph/scene/scene.hpp"

namespace sph {

// The report, several lines; throws SceneError for a scene that run_scene would refuse.
// `processes` > 1: also each process's particles and memory in a run over that many (mpirun).
std::string check_scene(const Scene& scene, const std::filesystem::path& out_dir, double disk_budget, int processes = 1);

}  // namespace sph
