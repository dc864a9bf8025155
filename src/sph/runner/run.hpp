#pragma once
// Runs a scene from its particles to end_time and writes what a user looks at:
//   particles.pvd + particles_NNNNNN.vtp   (ParaView)
//   diagnostics.csv                        (one row per output time)
//   <field>_t<time>.png, pictures.png      (particles coloured by a field, no ParaView needed)
//   diagnostics.png (+ .gp)                (conservation and stability measures against time)
//   summary.json                           (counts, timing, stability, validation numbers)
// A run that goes non-finite, loses fluid through a wall or is interrupted stops with a diagnosis
// (terminal and summary.json) and keeps everything written so far.

#include <json/value.h>

#include <atomic>
#include <filesystem>
#include <limits>
#include <string>

#include "sph/scene/scene.hpp"

namespace sph {

struct RunOptions {
  std::filesystem::path out_dir;
  bool write_files = true;  // false: run and measure only (smoke tests)
  bool progress = true;     // the progress line on the terminal
  // Set from a signal handler to stop the run cleanly between steps.
  const std::atomic<bool>* stop_requested = nullptr;
  // The most the output may take [bytes] (besides the free space, which always limits it).
  double disk_budget = std::numeric_limits<double>::infinity();
  // A folder holding an earlier run's output is refused unless this is set; then it is cleaned.
  bool overwrite = false;
};

struct RunResult {
  bool stable = true;
  bool interrupted = false;
  bool output_failed = false;  // a file could not be written (the diagnosis says which)
  std::string diagnosis;  // why the run stopped early, failing; empty when it reached end_time
  std::string ended_by;   // why it ended before end_time having shown what its analysis asks for
  Json::Value summary;    // what summary.json holds
};

RunResult run_scene(const Scene& scene, const RunOptions& options);

}  // namespace sph
