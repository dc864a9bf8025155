#pragma once
// Runs a scene from its particles to end_time and writes what a user looks at:
//   particles.pvd + particles_NNNNNN.vtp   (ParaView)
//   diagnostics.csv                        (one row per output time)
//   <field>_t<time>.png, pictures.png      (particles coloured by a field, no ParaView needed)
//   diagnostics.png (+ .gp)                (conservation and stability measures against time)
//   summary.json                           (counts, timing, stability, validation numbers)
//   checkpoint.bin                         (the whole state, every checkpoint_every and when stopped early)
// A run that goes non-finite, loses fluid through a wall or is interrupted stops with a diagnosis
// (terminal and summary.json) and keeps everything written so far. A run resumed from its
// checkpoint continues its files and ends bitwise as the same run done in one go.

#include <json/value.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "sph/io/archive.hpp"
#include "sph/scene/scene.hpp"

namespace sph {

class Distribution;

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
  // Simulated time between checkpoints [s]; 0: a checkpoint only when the run is interrupted.
  double checkpoint_every = 0.0;
  // The run pauses (with a checkpoint) at the first step that reaches this time.
  double stop_at = std::numeric_limits<double>::infinity();
  // Continue the run in out_dir from this checkpoint (read_checkpoint) instead of starting it.
  io::Checkpoint* resume = nullptr;
  // Use fewer of the OpenMP threads when fewer run the steps faster (a busy machine:
  // thread_governor.hpp); false: always all of them (scaling measurements).
  bool adapt_threads = true;
  // A run over processes (mpirun: solver/distribution.hpp): each steps its share, every one
  // measures the gathered particles, and only the first writes (give the others write_files
  // false). None, or one process: the serial run.
  Distribution* distribution = nullptr;
};

struct RunResult {
  bool stable = true;
  bool interrupted = false;  // by a signal, or paused
  bool paused = false;       // at stop_at, to be resumed
  bool output_failed = false;  // a file could not be written (the diagnosis says which)
  // A distributed run's process failed on its own (its output, its memory): the others wait for
  // it in a step, and the caller ends them (MPI_Abort) once this one has written its summary.
  bool failed_alone = false;
  std::string diagnosis;  // why the run stopped early, failing; empty when it reached end_time
  std::string ended_by;   // why it ended before end_time having shown what its analysis asks for
  Json::Value summary;    // what summary.json holds
};

RunResult run_scene(const Scene& scene, const RunOptions& options);

// The checkpoint in a run's folder, and the scene it ran (its effective text and source name).
struct Resumable {
  io::Checkpoint checkpoint;
  std::string scene_yaml, scene_source;
  double checkpoint_every = 0.0;  // the interval the run was given
  double time = 0.0;              // the checkpoint's
  // The checkpoint's "scene" part: all but the checkpoint itself.
  void persist(io::Archive& archive) {
    archive.section("scene");
    archive(scene_yaml, scene_source, checkpoint_every, time);
    if (archive.loading() && !(std::isfinite(time) && time >= 0.0 && std::isfinite(checkpoint_every) && checkpoint_every >= 0.0))
      archive.refuse("the time " + std::to_string(time) + " s and a checkpoint every " + std::to_string(checkpoint_every) + " s");
  }
};
// Throws io::ArchiveError naming the file when there is no usable checkpoint.
Resumable read_checkpoint(const std::filesystem::path& run_dir);
inline constexpr const char* checkpoint_file = "checkpoint.bin";

}  // namespace sph
