#include "sph/runner/run_outputs.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "sph/io/csv_writer.hpp"
#include "sph/io/vtk_series_writer.hpp"
#include "sph/runner/diagnostics_plot.hpp"
#include "sph/runner/picture_series.hpp"
#include "sph/runner/probe_series.hpp"
#include "sph/runner/run.hpp"

namespace sph {

namespace {

using Clock = std::chrono::steady_clock;

// diagnostics.csv: a row at every output time, the run's columns, the analysis' and the table of
// measures'.
class DiagnosticsTable final : public RunOutput {
 public:
  explicit DiagnosticsTable(const AnalysisProbe* probe) {
    columns_ = {"t", "steps", "dt", "dt_limit", "fluid_particles", "removed_particles"};
    if (probe)
      for (const std::string& name : probe->columns()) columns_.push_back(name);
    for (const FlowMeasure& m : flow_measures())
      if (!m.column.empty()) columns_.emplace_back(m.column);
  }
  std::string_view part() const override { return "diagnostics"; }
  void persist(io::Archive& a) override {
    if (!a.loading()) size_ = csv_->size();
    a.section("diagnostics.csv");
    a(size_);
  }
  void start(io::OutputDirectory* files, bool resumed) override {
    const std::filesystem::path path = files->file("diagnostics.csv");
    csv_ = resumed ? std::make_unique<io::CsvWriter>(path, columns_, size_) : std::make_unique<io::CsvWriter>(path, columns_);
  }
  void record(const RunView& run) override {
    const Row& r = run.record.rows().back();
    std::vector<double> v = {r.t, static_cast<double>(r.steps), r.dt, static_cast<double>(r.limit),
                             static_cast<double>(r.flow.fluid_particles), static_cast<double>(r.removed)};
    v.insert(v.end(), r.probe.begin(), r.probe.end());
    for (const FlowMeasure& m : flow_measures())
      if (!m.column.empty()) v.push_back(m.value(run.record.sample(r)));
    csv_->write_row(v);
  }

 private:
  std::vector<std::string> columns_;
  std::unique_ptr<io::CsvWriter> csv_;
  std::uint64_t size_ = 0;  // restored, until start() continues the table
};

// particles_NNNNNN.vtp at every output time, listed in particles.pvd.
class ParticleFrames final : public RunOutput {
 public:
  std::string_view part() const override { return "vtk"; }
  void persist(io::Archive& a) override {
    if (!a.loading()) times_ = vtk_->times();
    a.section("vtk frames");
    a(times_);
    if (!a.loading()) return;
    for (std::size_t k = 0; k < times_.size(); ++k)
      if (!std::isfinite(times_[k]) || (k > 0 && times_[k] < times_[k - 1])) a.refuse("frame times that are not finite and in order");
  }
  void start(io::OutputDirectory* files, bool) override { vtk_ = std::make_unique<io::VtkSeriesWriter>(*files, std::move(times_)); }
  void record(const RunView& run) override { vtk_->write(run.store, run.solver.time()); }

 private:
  std::vector<double> times_;  // restored, until start() continues the series
  std::unique_ptr<io::VtkSeriesWriter> vtk_;
};

// The scene's analysis: what it has learnt from the rows (its state), and at the end its
// comparison with its reference (summary.json's `validation`) and its plots.
class AnalysisOutput final : public RunOutput {
 public:
  explicit AnalysisOutput(AnalysisProbe& probe) : probe_(probe) {}
  std::string_view part() const override { return "analysis"; }
  void persist(io::Archive& a) override { probe_.persist(a); }
  void start(io::OutputDirectory* files, bool) override { files_ = files; }
  void finish(const RunView& run, Json::Value& summary, bool write_files) override {
    const std::vector<Row>& rows = run.record.rows();
    if (rows.size() < 2) return;
    std::vector<double> times;
    std::vector<std::vector<double>> values;
    for (const Row& r : rows) {
      times.push_back(r.t);
      values.push_back(r.probe);
    }
    io::OutputDirectory* files = write_files ? files_ : nullptr;
    summary["validation"] = probe_.summarise(times, values, files);
    if (files && !probe_.draws_own_plots() && write_analysis_plot(*files, probe_.columns())) summary["analysis_plot"] = "analysis.png";
  }

 private:
  AnalysisProbe& probe_;
  io::OutputDirectory* files_ = nullptr;
};

// diagnostics.png, drawn at the end from diagnostics.csv.
class Plots final : public RunOutput {
 public:
  explicit Plots(const StabilityCriteria& criteria) : criteria_(criteria) {}
  void start(io::OutputDirectory* files, bool) override { files_ = files; }
  void finish(const RunView&, Json::Value& summary, bool write_files) override {
    if (write_files) summary["diagnostics_plot"] = write_diagnostics_plot(*files_, criteria_) ? "diagnostics.png" : "";
  }

 private:
  const StabilityCriteria& criteria_;
  io::OutputDirectory* files_ = nullptr;
};

// The progress line on the terminal (every half second, rewritten in place) or in a log (every
// ten seconds, a line each); its rates count from where this session started.
class ProgressLine final : public RunOutput {
 public:
  ProgressLine(Clock::time_point start, const Solver& solver)
      : start_(start), last_(start), start_time_(solver.time()), start_steps_(solver.steps()), terminal_(isatty(STDERR_FILENO)) {}
  void step(const RunView& run) override {
    const Clock::time_point now = Clock::now();
    if (now - last_ <= std::chrono::milliseconds(terminal_ ? 500 : 10000)) return;
    print(run, now);
    last_ = now;
  }
  void finish(const RunView& run, Json::Value&, bool) override {
    print(run, Clock::now());
    if (terminal_) std::fprintf(stderr, "\n");
  }

 private:
  void print(const RunView& run, Clock::time_point now) const {
    const Solver& solver = run.solver;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const double rate = seconds > 0.0 ? static_cast<double>(solver.steps() - start_steps_) / seconds : 0.0;
    const double sim_rate = seconds > 0.0 ? (solver.time() - start_time_) / seconds : 0.0;
    const double eta = sim_rate > 0.0 ? (run.scene.end_time - solver.time()) / sim_rate : 0.0;
    std::fprintf(stderr, "%st = %.4f / %.4g s  step %zu  dt %.2e (%s)  %zu particles  %.0f steps/s  ETA %dm%02ds%s",
                 terminal_ ? "\r" : "", solver.time(), run.scene.end_time, solver.steps(), run.record.last_dt(),
                 std::string(to_string(run.record.last_limit())).c_str(), run.store.size(), rate, static_cast<int>(eta) / 60,
                 static_cast<int>(eta) % 60, terminal_ ? "   " : "\n");
    std::fflush(stderr);
  }

  Clock::time_point start_, last_;
  double start_time_;
  std::size_t start_steps_;
  bool terminal_;
};

}  // namespace

CheckpointWriter::CheckpointWriter(std::vector<CheckpointPart> parts, double every, double now, std::function<void()> before_write)
    : parts_(std::move(parts)), every_(every),
      due_(every > 0.0 ? (std::floor(now / every + 1e-9) + 1.0) * every : std::numeric_limits<double>::infinity()),
      before_write_(std::move(before_write)) {}

void CheckpointWriter::step(const RunView& run) {
  const double t = run.solver.time();
  if (t < due_ - 1e-9 * every_) return;
  write();
  due_ = (std::floor(t / every_ + 1e-9) + 1.0) * every_;
}

void CheckpointWriter::write() {
  if (before_write_) before_write_();
  if (!files_) return;  // another process of a distributed run
  const Clock::time_point began = Clock::now();
  io::Checkpoint c;
  for (const CheckpointPart& part : parts_) part.persist(c.part(std::string(part.name)));
  c.write(files_->file(checkpoint_file));
  ++written_;
  seconds_ += std::chrono::duration<double>(Clock::now() - began).count();
}

void CheckpointWriter::finish(const RunView&, Json::Value& summary, bool) {
  if (written_ == 0) return;
  summary["checkpoints"]["written"] = static_cast<Json::UInt64>(written_);
  summary["checkpoints"]["seconds"] = seconds_;  // writing them, this session
}

RunOutputs make_outputs(const Scene& scene, const ParticleStore& store, AnalysisProbe* probe, bool write_files, bool progress,
                        Clock::time_point session_start, const Solver& solver) {
  RunOutputs outputs;
  auto& list = outputs.list;
  if (write_files) list.push_back(std::make_unique<DiagnosticsTable>(probe));
  list.push_back(std::make_unique<ProbeSeries>(scene));
  if (write_files && scene.output.vtk) list.push_back(std::make_unique<ParticleFrames>());
  list.push_back(std::make_unique<PictureSeries>(scene, store));
  if (probe) list.push_back(std::make_unique<AnalysisOutput>(*probe));
  if (write_files) list.push_back(std::make_unique<Plots>(scene.stability));
  if (progress) list.push_back(std::make_unique<ProgressLine>(session_start, solver));
  return outputs;
}

void add_checkpoint(RunOutputs& outputs, std::vector<CheckpointPart> parts, double every, double now,
                    std::function<void()> before_write) {
  auto checkpoint = std::make_unique<CheckpointWriter>(std::move(parts), every, now, std::move(before_write));
  outputs.checkpoint = checkpoint.get();
  outputs.list.push_back(std::move(checkpoint));
}

}  // namespace sph
