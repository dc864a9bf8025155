#include "sph/runner/probe_series.hpp"

#include <cmath>
#include <map>
#include <string>

#include "sph/io/archive.hpp"
#include "sph/io/file_output.hpp"
#include "sph/io/gnuplot.hpp"

namespace sph {

ProbeSeries::ProbeSeries(const Scene& scene, const std::filesystem::path* out_dir, io::Archive* resumed)
    : scene_(scene), context_{scene.solver.kernel, scene.solver.eos.rho0, scene.solver.eos.background} {
  std::uint64_t csv_size = 0;
  if (resumed) {
    resumed->section("probes");
    (*resumed)(last_, csv_size);
  }
  if (scene.probes.empty() || !out_dir) return;
  dir_ = *out_dir;
  std::vector<std::string> columns{"t"};
  for (const ProbeSpec& p : scene.probes) columns.push_back(p.name);
  csv_ = resumed ? std::make_unique<io::CsvWriter>(dir_ / "probes.csv", columns, csv_size)
                 : std::make_unique<io::CsvWriter>(dir_ / "probes.csv", columns);
}

void ProbeSeries::save(io::Archive& archive) const {
  std::vector<double> last = last_;
  std::uint64_t csv_size = csv_ ? csv_->size() : 0;
  archive.section("probes");
  archive(last, csv_size);
}

void ProbeSeries::record(const ParticleStore& store, double t) {
  if (scene_.probes.empty()) return;
  last_.assign(1, t);
  for (const ProbeSpec& p : scene_.probes) last_.push_back(measure_probe(p, store, context_));
  if (csv_) csv_->write_row(last_);
}

Json::Value ProbeSeries::finish(bool plot) const {
  Json::Value list(Json::arrayValue);
  for (std::size_t k = 0; k < scene_.probes.size(); ++k) {
    Json::Value p;
    p["name"] = scene_.probes[k].name;
    p["quantity"] = std::string(probe_quantity(scene_.probes[k]));
    if (k + 1 < last_.size() && std::isfinite(last_[k + 1])) p["last"] = last_[k + 1];
    list.append(p);
  }
  if (!csv_ || !plot) return list;
  // A panel per quantity, every probe of it a line.
  std::map<std::string, std::vector<std::string>> by_quantity;
  for (const ProbeSpec& p : scene_.probes) by_quantity[std::string(probe_quantity(p))].push_back(p.name);
  std::string gp =
      "# Drawn by sph run from probes.csv; rerun with: gnuplot probes.gp (in this folder)\n"
      "set terminal pngcairo size " + std::to_string(500 * by_quantity.size() + 100) +
      ",450 font ',10' noenhanced\nset output 'probes.png'\n"
      "set datafile separator ','\nset datafile columnheaders\nset grid\nset key top right font ',9'\n"
      "set xlabel 't [s]'\nset multiplot layout 1," + std::to_string(by_quantity.size()) + " title 'Probes (docs/scenes.md#probes)'\n";
  for (const auto& [quantity, names] : by_quantity) {
    gp += "set title '" + quantity + "'\nplot ";
    for (std::size_t k = 0; k < names.size(); ++k)
      gp += std::string(k ? ", " : "") + "'probes.csv' using (column('t')):(column('" + names[k] +
            "')) with lines lw 1.5 title '" + names[k] + "'";
    gp += "\n";
  }
  gp += "unset multiplot\n";
  io::write_file_atomic(dir_ / "probes.gp", gp);
  io::run_gnuplot(dir_, "probes.gp");
  return list;
}

}  // namespace sph
