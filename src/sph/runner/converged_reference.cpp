#include "sph/runner/converged_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "sph/io/file_output.hpp"
#include "sph/runner/observed_order.hpp"

namespace sph {

namespace {

constexpr std::uint64_t largest_table = 256ull << 20;

struct Series {
  std::vector<double> t, value;
};

// The columns of a CSV table of numbers with a header, by name.
using Table = std::map<std::string, std::vector<double>>;

// A file's table; empty when it cannot be read. Empty fields and "nan" read as NaN.
Table read_table(const std::filesystem::path& file) {
  Table table;
  std::string text;
  try {
    text = io::read_file(file, largest_table, io::Links::refuse);
  } catch (const std::runtime_error&) {
    return table;
  }
  std::istringstream in(text);
  std::string line, field;
  std::vector<std::string> names;
  if (!std::getline(in, line)) return table;
  for (std::istringstream header(line); std::getline(header, field, ',');) names.push_back(field);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (const std::string& name : names) {
      if (!std::getline(row, field, ',')) field.clear();
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      table[name].push_back(end != field.c_str() ? v : std::numeric_limits<double>::quiet_NaN());
    }
  }
  return table;
}

std::optional<Series> series(const Table& table, const std::string& t, const std::string& v) {
  const auto ti = table.find(t), vi = table.find(v);
  if (ti == table.end() || vi == table.end()) return std::nullopt;
  return Series{ti->second, vi->second};
}

// The reference at time t, linear between its samples; NaN outside them or next to a NaN.
double at(const Series& s, double t) {
  const auto it = std::lower_bound(s.t.begin(), s.t.end(), t);
  if (it == s.t.end()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = static_cast<std::size_t>(it - s.t.begin());
  if (s.t[k] == t) return s.value[k];
  if (k == 0) return std::numeric_limits<double>::quiet_NaN();
  const double w = (t - s.t[k - 1]) / (s.t[k] - s.t[k - 1]);
  return (1.0 - w) * s.value[k - 1] + w * s.value[k];
}

// RMS of run - reference over the run's times where both are finite; divided by the reference's
// RMS there when `relative`. NaN when they share no time.
double rms_difference(const Series& run, const Series& reference, bool relative) {
  double d2 = 0.0, r2 = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    const double r = at(reference, run.t[k]);
    if (!std::isfinite(r) || !std::isfinite(run.value[k])) continue;
    d2 += (run.value[k] - r) * (run.value[k] - r);
    r2 += r * r;
    ++n;
  }
  if (n == 0 || (relative && r2 == 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return relative ? std::sqrt(d2 / r2) : std::sqrt(d2 / static_cast<double>(n));
}

struct Quantity {
  const char* name;
  const char* file;
  const char* time_column;
  std::string value_column;
  bool relative;
};

}  // namespace

std::vector<Json::Value> converged_dam_break_errors(const std::vector<ResolvedRun>& runs) {
  std::vector<Json::Value> out(runs.size());
  std::vector<std::size_t> with_files;
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (std::filesystem::is_regular_file(runs[k].dir / "dam_break_validation.csv")) with_files.push_back(k);
  if (with_files.size() < 2) return out;
  // Finest last.
  std::sort(with_files.begin(), with_files.end(), [&](std::size_t a, std::size_t b) { return runs[a].dp > runs[b].dp; });
  const std::size_t finest = with_files.back();
  // Each file read once: a run's table serves its front and its height.
  std::map<std::filesystem::path, Table> tables;
  const auto table = [&](const std::filesystem::path& file) -> const Table& {
    const auto it = tables.find(file);
    return it != tables.end() ? it->second : tables.emplace(file, read_table(file)).first->second;
  };
  std::string far_wall;  // the first by name (the table's order)
  for (const auto& [name, values] : table(runs[finest].dir / "probes.csv"))
    if (name.rfind("far_wall", 0) == 0) {
      far_wall = name;
      break;
    }
  std::vector<Quantity> quantities{{"front_rms", "dam_break_validation.csv", "T", "Z", false},
                                   {"height_rms", "dam_break_validation.csv", "tau", "H", false}};
  if (!far_wall.empty()) quantities.push_back({"far_wall_pressure_rms", "probes.csv", "t", far_wall, true});
  for (const Quantity& q : quantities) {
    const auto reference = series(table(runs[finest].dir / q.file), q.time_column, q.value_column);
    if (!reference) continue;
    std::vector<double> dps, differences;
    for (const std::size_t k : with_files) {
      if (k == finest) continue;
      const auto run = series(table(runs[k].dir / q.file), q.time_column, q.value_column);
      const double d = run ? rms_difference(*run, *reference, q.relative) : std::numeric_limits<double>::quiet_NaN();
      out[k][q.name] = d;
      dps.push_back(runs[k].dp);
      differences.push_back(d);
    }
    out[finest][q.name] = 0.0;
    // Richardson's estimate of the reference's own error, from the order the differences fall at.
    Json::Value estimate;
    estimate["reference"] = runs[finest].dir.filename().string();
    estimate["quantity"] = q.value_column;
    if (const auto fit = richardson_fit(dps, differences, runs[finest].dp)) {
      estimate["order"] = fit->order;
      estimate["reference_error"] = fit->finest_error;
    }
    for (const std::size_t k : with_files) out[k]["reference"][q.name] = estimate;
  }
  return out;
}

}  // namespace sph
