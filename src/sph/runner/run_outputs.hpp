#pragma once
// The outputs a run is made of (run_output.hpp), built from the scene, and the checkpoint that
// holds the state of all of them.

#include <chrono>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "sph/runner/analysis_probe.hpp"
#include "sph/runner/run_output.hpp"

namespace sph {

// A named part of a checkpoint and the one function that saves it there or restores it.
struct CheckpointPart {
  std::string_view name;
  std::function<void(io::Archive&)> persist;
};

// checkpoint.bin: every part, written whole or not at all (a temporary file renamed), each time a
// step ends at or past a multiple of `every` seconds of simulated time (it does not shorten a step
// to land there, so a run with checkpoints takes the same steps as one without), and whenever the
// run asks (an interrupt, a pause).
class CheckpointWriter final : public RunOutput {
 public:
  // `before_write` readies the parts (a distributed run gathers its particles): it is called on
  // every process of one, where only the first, which has the files, writes.
  CheckpointWriter(std::vector<CheckpointPart> parts, double every, double now, std::function<void()> before_write = {});
  void start(io::OutputDirectory* files, bool) override { files_ = files; }
  void step(const RunView& run) override;
  void write();
  void finish(const RunView& run, Json::Value& summary, bool write_files) override;  // how many, at what cost

 private:
  std::vector<CheckpointPart> parts_;
  double every_, due_;
  std::function<void()> before_write_;
  io::OutputDirectory* files_ = nullptr;
  std::size_t written_ = 0;
  double seconds_ = 0.0;
};

struct RunOutputs {
  std::vector<std::unique_ptr<RunOutput>> list;  // in the order they record
  CheckpointWriter* checkpoint = nullptr;        // in the list when the run writes files
};

// The outputs the scene asks for: the table, the probes, the frames, the pictures and the movie,
// the analysis (`probe` may be null) and the plots; without `write_files`, only the probes, the
// pictures and the analysis, for their parts of the summary. The progress line with `progress`,
// its rates counted from `session_start` and the solver's state then. The checkpoint (last, when
// writing files) is added by add_checkpoint, once every part is known.
RunOutputs make_outputs(const Scene& scene, const ParticleStore& store, AnalysisProbe* probe, bool write_files, bool progress,
                        std::chrono::steady_clock::time_point session_start, const Solver& solver);
void add_checkpoint(RunOutputs& outputs, std::vector<CheckpointPart> parts, double every, double now,
                    std::function<void()> before_write = {});

}  // namespace sph
