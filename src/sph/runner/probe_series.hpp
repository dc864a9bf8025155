#pragma once
// The scene's probes (diagnostics/probes.hpp) over a run: probes.csv, one row per output time,
// and probes.png, a panel per quantity, drawn by gnuplot at the end (probes.gp beside it).

#include <json/value.h>

#include <filesystem>
#include <memory>

#include "sph/io/archive.hpp"
#include "sph/io/csv_writer.hpp"
#include "sph/scene/scene.hpp"

namespace sph {

class ProbeSeries {
 public:
  // Writes nothing without probes or with `out_dir` null. With `resumed`, continues probes.csv
  // from where save() left it.
  ProbeSeries(const Scene& scene, const std::filesystem::path* out_dir, io::Archive* resumed = nullptr);
  void record(const ParticleStore& store, double t);
  // The probes' summary (name, quantity, last value), and the plot when files are written and
  // `plot` is set.
  Json::Value finish(bool plot = true) const;
  // The last values and how much of probes.csv is written (a checkpoint's part).
  void save(io::Archive& archive) const;

 private:
  const Scene& scene_;
  ProbeContext context_;
  std::unique_ptr<io::CsvWriter> csv_;
  std::filesystem::path dir_;
  std::vector<double> last_;
};

}  // namespace sph
