#pragma once
// What a scene's run will need, estimated from the scene alone (before a particle is made, so
// that a run too big for the machine is refused in a second, not after minutes of allocating):
// particle counts from the regions' areas and the walls' lengths, memory from those counts and
// the kernel's neighbour count, frames and disk from end_time and output_interval. parse_scene
// refuses a scene whose run would not fit in the memory at hand (before its checks fill the
// regions with particles); run_scene also refuses output that would not fit on the disk;
// `sph check` prints it.

#include <cstdint>
#include <filesystem>
#include <string>

#include "sph/scene/scene.hpp"

namespace sph {

struct RunEstimate {
  double fluid_particles = 0, wall_particles = 0, outlet_particles = 0, buffer_particles = 0;
  double split_daughters = 0;      // the most splitting can add (every particle in a zone split)
  double neighbours = 0;           // per particle: pi (kernel reach / dp)^2
  double memory_bytes = 0;         // peak, every field and the neighbour data
  double memory_recomputed = 0;    // the same with pair_data: recompute and neighbour_skin: 0 (nothing kept by pair)
  double kept_bytes = 0;           // of memory_bytes, the lists kept with a skin (neighbour_skin)
  double picture_bytes = 0;        // of those, the sheet of pictures drawn at the end
  double frames = 0;               // output times: diagnostics rows, VTK frames
  double disk_bytes = 0;           // VTK frames, pictures, movie, tables
  // What drives the memory most, as the scene key to change: "dp", "walls.2.layers", ...
  std::string memory_key, memory_reason;

  double particles() const { return fluid_particles + wall_particles + outlet_particles + buffer_particles + split_daughters; }
};

RunEstimate estimate_run(const Scene& scene);

// The memory this machine has free now (MemAvailable, or less: the environment variable
// SPH_MEMORY_BUDGET_GB) and the space free where `dir` will be.
double available_memory_bytes();
double available_disk_bytes(const std::filesystem::path& dir);

// Throws SceneError with the numbers and the key behind them when the estimate exceeds either
// (pair_data, where recomputing the kernel values would fit).
void refuse_if_too_big(const RunEstimate& estimate, double memory_bytes, double disk_bytes);

}  // namespace sph
