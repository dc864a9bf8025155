#include "sph/runner/study.hpp"

#include <json/value.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "sph/io/file_output.hpp"
#include "sph/io/gnuplot.hpp"
#include "sph/io/names.hpp"
#include "sph/io/output_directory.hpp"
#include "sph/runner/converged_reference.hpp"
#include "sph/runner/observed_order.hpp"
#include "sph/runner/output_folder.hpp"
#include "sph/runner/report.hpp"
#include "sph/runner/run.hpp"
#include "sph/scene/builtin_scenes.hpp"
#include "sph/scene/scene.hpp"
#include "sph/scene/scene_reader.hpp"

namespace sph {

namespace {

constexpr std::uint64_t largest_kept_file = 16ull << 20;  // a scene's text, its overrides

// Splits at commas outside brackets and braces ("[0, 1],2" -> "[0, 1]", "2").
std::vector<std::string> split_values(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  int depth = 0;
  for (const char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  out.push_back(current);
  return out;
}

// A folder name from labels: letters, digits, '.', '-' kept, anything else '-'.
std::string folder_part(const std::string& text) {
  std::string out;
  for (const char c : text) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '-';
  return out;
}

// One run of the product: its label per axis and its overrides.
struct StudyPoint {
  std::vector<std::string> labels;
  std::vector<std::string> sets;
  std::string folder;
};

std::vector<StudyPoint> product(const Study& study) {
  std::vector<StudyPoint> points{{}};
  for (const StudyAxis& axis : study.axes) {
    std::vector<StudyPoint> next;
    for (const StudyPoint& p : points)
      for (const auto& [label, sets] : axis.values) {
        StudyPoint q = p;
        q.labels.push_back(label);
        q.sets.insert(q.sets.end(), sets.begin(), sets.end());
        if (!q.folder.empty()) q.folder += '_';
        q.folder.append(folder_part(axis.name)).append("-").append(folder_part(label));
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }
  if (study.axes.empty()) points.front().folder = "run";
  return points;
}

// Every number (and truth value) under `v`, by dotted path.
void flatten(const Json::Value& v, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  if (v.isObject()) {
    for (const std::string& name : v.getMemberNames()) flatten(v[name], prefix.empty() ? name : prefix + "." + name, out);
  } else if (v.isBool()) {
    out.emplace_back(prefix, v.asBool() ? "1" : "0");
  } else if (v.isNumeric()) {
    out.emplace_back(prefix, io::format_double(v.asDouble()));
  }
}

// A file the study keeps in a run's folder; "" when it is not there (nor a regular file).
std::string read_kept(const std::filesystem::path& file) {
  try {
    return io::read_file(file, largest_kept_file, io::Links::refuse);
  } catch (const std::runtime_error&) {
    return "";
  }
}

// The study's own files in its folder (its runs' folders beside them are theirs).
bool is_study_output(std::string_view name) {
  return name == "study.csv" || name == "observed_orders.csv" || name == "error_vs_runtime.dat" ||
         name == "error_vs_runtime_unstable.dat" || name == "error_vs_runtime.gp" || name == "error_vs_runtime.png";
}

// Every name a study takes from its file or the command line, by the one rule for names.
void check_names(const Study& study) {
  auto check = [](const std::string& name, const std::string& what) {
    if (const std::string problem = io::name_problem(name); !problem.empty())
      throw SceneError(what + " '" + name + "': " + problem);
  };
  for (const StudyAxis& axis : study.axes) {
    check(axis.name, "the sweep axis");
    for (const auto& [label, sets] : axis.values) check(label, "the value of sweep axis '" + axis.name + "'");
  }
  for (const std::string& e : study.errors) check(e, "the error");
  if (!study.curve_over.empty()) check(study.curve_over, "curve_over");
}

// Readies `dir` for a run of the study: the files an earlier run listed there are removed, so
// that its frames do not mix with the new ones. "" when it is ready; else why the study does not
// run there: a study runs only in folders it made (a run's manifest marks them), never in a link
// or a folder of someone's files that happens to have a run's name.
std::string ready_run_folder(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const fs::file_status status = fs::symlink_status(dir);
  if (!fs::exists(status)) return "";
  if (fs::is_symlink(status)) return "'" + dir.string() + "' is a symbolic link: a study runs only in folders it made";
  std::error_code ec;
  if (!fs::is_directory(status)) return "'" + dir.string() + "' is not a folder";
  if (!fs::exists(fs::symlink_status(dir / io::manifest_name)) && !fs::is_empty(dir, ec))
    return "'" + dir.string() + "' holds files and no run's " + io::manifest_name +
           ": a study runs only in folders it made (move it away, or give the study another out)";
  io::OutputDirectory(dir, is_run_output).remove_listed();
  return "";
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

const Json::Value* find_path(const Json::Value& root, const std::string& dotted) {
  const Json::Value* v = &root;
  std::stringstream parts(dotted);
  std::string part;
  while (std::getline(parts, part, '.')) {
    if (!v->isObject() || !v->isMember(part)) return nullptr;
    v = &(*v)[part];
  }
  return v;
}

// The errors a study plots when it names none: the dam break's front RMS against the experiment
// after the best delay and without it, and its front, height and far-wall pressure against the
// finest run; an analytic benchmark's final error norms.
std::vector<std::string> default_errors(const Json::Value& validation) {
  if (validation.isMember("front_vs_T_best_delay")) {
    std::vector<std::string> errors{"front_vs_T_best_delay.rms", "front_vs_T.rms"};
    for (const char* name : {"front_rms", "height_rms", "far_wall_pressure_rms"})
      if (validation["converged"].isMember(name)) errors.push_back(std::string("converged.") + name);
    return errors;
  }
  std::vector<std::string> errors;
  for (const std::string& name : validation.getMemberNames())
    if (validation[name].isObject() && validation[name].isMember("final")) errors.push_back(name + ".final");
  return errors;
}

struct RunRecord {
  StudyPoint point;
  Json::Value summary;  // the first repeat's; null when the run failed before it wrote one
  std::string failure;
  std::vector<double> wall, cpu;  // [s], a value per finished repeat

  // The median and the range of `values` (finished repeats); NaN without one.
  static std::array<double, 3> spread(std::vector<double> values) {
    if (values.empty()) return {std::nan(""), std::nan(""), std::nan("")};
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return {0.5 * (values[(n - 1) / 2] + values[n / 2]), values.front(), values.back()};
  }
  double dp() const { return summary.isNull() ? 0.0 : summary["dp"].asDouble(); }
};

// The configurations: the labels of every axis but the curve's, in the order they first appear;
// each the records of its curve, in the curve axis' order.
struct Configurations {
  std::vector<std::string> names;
  std::map<std::string, std::vector<RunRecord*>> curves;
};
Configurations configurations(const Study& study, std::vector<RunRecord>& records) {
  const auto curve_axis = std::find_if(study.axes.begin(), study.axes.end(), [&](const StudyAxis& a) { return a.name == study.curve_over; });
  const std::size_t curve_index = static_cast<std::size_t>(curve_axis - study.axes.begin());
  Configurations c;
  for (RunRecord& r : records) {
    std::string name;
    for (std::size_t k = 0; k < r.point.labels.size(); ++k)
      if (k != curve_index) name += (name.empty() ? "" : " ") + r.point.labels[k];
    if (name.empty()) name = "runs";
    if (!c.curves.count(name)) c.names.push_back(name);
    c.curves[name].push_back(&r);
  }
  return c;
}

// Each dam-break configuration's runs against its finest (validation.converged); none without a
// curve axis, whose runs are not one configuration's resolutions.
void add_converged_errors(const Study& study, const std::filesystem::path& out, std::vector<RunRecord>& records) {
  if (study.curve_over.empty()) return;
  Configurations c = configurations(study, records);
  for (const std::string& name : c.names) {
    std::vector<ResolvedRun> runs;
    std::vector<RunRecord*> with_summary;
    for (RunRecord* r : c.curves[name])
      if (!r->summary.isNull() && r->summary["validation"].isMember("front_vs_T")) {
        runs.push_back({out / r->point.folder, r->dp()});
        with_summary.push_back(r);
      }
    const std::vector<Json::Value> errors = converged_dam_break_errors(runs);
    for (std::size_t k = 0; k < errors.size(); ++k)
      if (!errors[k].isNull()) with_summary[k]->summary["validation"]["converged"] = errors[k];
  }
}

void write_table(io::OutputDirectory& out, const Study& study, const std::vector<RunRecord>& records) {
  std::vector<std::string> columns{"run"};
  for (const StudyAxis& a : study.axes) columns.push_back(a.name);
  const std::vector<std::string> fixed{"fluid_particles", "wall_particles", "steps", "sim_time", "repeats", "wall_seconds",
                                       "wall_seconds_min", "wall_seconds_max", "cpu_seconds", "cpu_seconds_min", "cpu_seconds_max",
                                       "particle_steps_per_second", "threads", "stable", "instability", "diagnosis"};
  columns.insert(columns.end(), fixed.begin(), fixed.end());
  std::vector<std::map<std::string, std::string>> rows;
  for (const RunRecord& r : records) {
    std::map<std::string, std::string> row{{"run", r.point.folder}};
    for (std::size_t k = 0; k < study.axes.size(); ++k) row[study.axes[k].name] = r.point.labels[k];
    if (!r.failure.empty()) {
      row["stable"] = "0";
      row["diagnosis"] = r.failure;
    }
    if (!r.summary.isNull()) {
      std::vector<std::pair<std::string, std::string>> values;
      for (const char* key : {"fluid_particles", "wall_particles", "steps", "sim_time", "threads", "stable"})
        flatten(r.summary[key], key, values);
      // The cost: the repeats' median and range; the speed at the median.
      const auto wall = RunRecord::spread(r.wall), cpu = RunRecord::spread(r.cpu);
      row["repeats"] = std::to_string(r.wall.size());
      for (const auto& [name, spread] : {std::pair{"wall_seconds", wall}, std::pair{"cpu_seconds", cpu}}) {
        row[name] = io::format_double(spread[0]);
        row[std::string(name) + "_min"] = io::format_double(spread[1]);
        row[std::string(name) + "_max"] = io::format_double(spread[2]);
      }
      row["particle_steps_per_second"] =
          io::format_double(r.summary["particle_steps_per_second"].asDouble() * r.summary["wall_seconds"].asDouble() / wall[0]);
      row["instability"] = r.summary["instability"]["text"].asString();
      row["diagnosis"] = r.summary["diagnosis"].asString();
      flatten(r.summary["validation"], "validation", values);
      flatten(r.summary["stability"], "stability", values);
      for (const auto& [name, value] : values) {
        row[name] = value;
        if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
      }
    }
    rows.push_back(std::move(row));
  }
  std::string text;
  for (std::size_t c = 0; c < columns.size(); ++c) text += (c ? "," : "") + csv_field(columns[c]);
  text += "\n";
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto it = row.find(columns[c]);
      text += (c ? "," : "") + (it == row.end() ? std::string() : csv_field(it->second));
    }
    text += "\n";
  }
  io::write_file_atomic(out.file("study.csv"), text);
}

// error_vs_runtime.dat (a block per configuration, over the curve axis: the median wall seconds
// and their range, then each error's absolute value; headed by the configuration's name and its
// observed order, as data), .gp, the PNG when gnuplot is there; and observed_orders.csv. The
// order is fitted over a curve's stable runs (an unstable run's error says nothing of the order).
bool write_plot(io::OutputDirectory& out, const Study& study, std::vector<RunRecord>& records) {
  std::vector<std::string> errors = study.errors;
  for (const RunRecord& r : records)
    if (errors.empty() && r.summary.isMember("validation")) errors = default_errors(r.summary["validation"]);
  if (errors.empty()) return false;
  const auto error_of = [](const RunRecord& r, const std::string& e) {
    const Json::Value* v = find_path(r.summary["validation"], e);
    const bool ok = v && v->isNumeric() && v->asDouble() != 0.0 && std::isfinite(v->asDouble());
    return ok ? std::abs(v->asDouble()) : std::nan("");
  };
  // For an error against the finest run: Richardson's estimate of the order and of the finest
  // run's own error (converged_reference.hpp); null otherwise.
  const auto richardson = [](const std::vector<RunRecord*>& curve, const std::string& e) {
    const std::string prefix = "converged.";
    if (e.rfind(prefix, 0) == 0)
      for (const RunRecord* r : curve) {
        const Json::Value& estimate = r->summary["validation"]["converged"]["reference"][e.substr(prefix.size())];
        if (estimate.isMember("reference_error")) return estimate;
      }
    return Json::Value();
  };
  const std::string time_columns = "wall_seconds\twall_seconds_min\twall_seconds_max";
  std::string data, unstable = "# " + time_columns, orders = "configuration,error,order,points,reference_error\n";
  for (const std::string& e : errors) unstable += "\t" + e;
  unstable += "\n";
  bool any_unstable = false;
  std::size_t plotted = 0;
  Configurations c = configurations(study, records);
  for (const std::string& name : c.names) {
    std::string block;
    std::vector<std::vector<double>> dps(errors.size()), values(errors.size());
    for (const RunRecord* r : c.curves[name]) {
      if (r->summary.isNull() || r->wall.empty()) continue;
      const bool stable = r->summary["stable"].asBool();
      const auto wall = RunRecord::spread(r->wall);
      std::string line = io::format_double(wall[0]) + "\t" + io::format_double(wall[1]) + "\t" + io::format_double(wall[2]);
      bool any = false;
      for (std::size_t k = 0; k < errors.size(); ++k) {
        const double e = error_of(*r, errors[k]);
        line.append("\t").append(std::isfinite(e) ? io::format_double(e) : std::string("NaN"));
        any = any || std::isfinite(e);
        if (std::isfinite(e) && stable) dps[k].push_back(r->dp()), values[k].push_back(e);
      }
      if (!any) continue;
      block += line + "\n";
      if (!stable) unstable += line + "\n", any_unstable = true;
    }
    if (block.empty()) continue;
    std::string header = time_columns;
    for (std::size_t k = 0; k < errors.size(); ++k) {
      const Json::Value estimate = richardson(c.curves[name], errors[k]);
      const std::optional<double> order = estimate.isNull() ? observed_order(dps[k], values[k]) : estimate["order"].asDouble();
      char text[32] = "";
      if (order) std::snprintf(text, sizeof text, " (p = %.2f)", *order);
      header += "\t" + name + text;
      orders += csv_field(name) + "," + csv_field(errors[k]) + "," + (order ? io::format_double(*order) : std::string()) + "," +
                std::to_string(values[k].size()) + "," +
                (estimate.isNull() ? std::string() : io::format_double(estimate["reference_error"].asDouble())) + "\n";
    }
    data += header + "\n" + block + "\n\n";
    ++plotted;
  }
  io::write_file_atomic(out.file("observed_orders.csv"), orders);
  if (plotted == 0) return false;
  io::write_file_atomic(out.file("error_vs_runtime.dat"), data);
  if (any_unstable) io::write_file_atomic(out.file("error_vs_runtime_unstable.dat"), unstable);
  // Panels of 700 pixels side by side, each with its key (its curves' orders) while a dozen
  // curves fit; more: one key, right of the last panel, in columns of 45 entries.
  const std::size_t panels = errors.size(), key_columns = (plotted + (any_unstable ? 1 : 0) + 44) / 45;
  const bool keys_inside = plotted <= 12;
  const double panel = 700.0, key = keys_inside ? 0.0 : 300.0 * static_cast<double>(key_columns);
  const double width = panel * static_cast<double>(panels) + key;
  std::string gp = "# Drawn by sph study; rerun with: gnuplot error_vs_runtime.gp (in this folder)\n"
                   "set terminal pngcairo size " + std::to_string(static_cast<int>(width)) + ",650 font ',10' noenhanced\n"
                   "set output (ARGC > 0 ? ARG1 : 'error_vs_runtime.png')\nset datafile separator tab\nset logscale xy\nset grid\n"
                   "set xlabel 'wall seconds (median of the repeats, their range as a bar)'\nset multiplot\n";
  for (std::size_t e = 0; e < panels; ++e) {
    const bool last = e + 1 == panels;
    const std::string column = std::to_string(e + 4);
    gp += "set origin " + io::format_double(panel * static_cast<double>(e) / width) + ", 0\nset size " +
          io::format_double((panel + (last ? key : 0.0)) / width) + ", 1\n";
    gp += keys_inside ? "set key inside right top font ',8'" : last ? "set key outside right top maxrows 45 font ',8'" : "unset key";
    gp += keys_inside || last ? " title 'p: observed order in dp'\n" : "\n";
    gp += "set title " + io::gnuplot_string("|" + errors[e] + "|" +
                                            (study.curve_over.empty() ? std::string() : ", each curve over " + study.curve_over)) + "\n";
    gp += "set ylabel " + io::gnuplot_string("|" + errors[e] + "|") + "\n";
    gp += "plot for [k=0:" + std::to_string(plotted - 1) + "] 'error_vs_runtime.dat' index k using 1:" + column +
          ":2:3 with xerrorlines lw 1.5 pt 7 ps 0.8 title columnheader(" + column + ")";
    if (any_unstable)
      gp += ", 'error_vs_runtime_unstable.dat' using 1:" + column + " with points pt 2 ps 2.5 lw 2 lc rgb 'red' title 'unstable'";
    gp += "\n";
  }
  gp += "unset multiplot\n";
  return io::run_gnuplot(out, "error_vs_runtime.gp", gp, {"error_vs_runtime.png"});
}

StudyAxis read_axis(const YAML::Node& value, const std::string& name, const std::string& where) {
  StudyAxis axis{name, {}};
  auto overrides = [&](const YAML::Node& n, const std::string& label) {
    std::vector<std::string> sets;
    if (n.IsScalar()) sets.push_back(n.as<std::string>());
    else if (n.IsSequence())
      for (const YAML::Node& s : n) sets.push_back(s.as<std::string>());
    else if (!n.IsNull())
      throw SceneError(where + ": sweep." + name + "." + label + ": expected a list of key=value overrides");
    return sets;
  };
  if (value.IsSequence()) {
    for (const YAML::Node& v : value) axis.values.push_back({v.as<std::string>(), {name + "=" + v.as<std::string>()}});
  } else if (value.IsMap()) {
    for (const auto& kv : value) {
      const std::string label = kv.first.as<std::string>();
      axis.values.push_back({label, overrides(kv.second, label)});
    }
  } else {
    throw SceneError(where + ": sweep." + name + ": expected a list of values or a mapping of named overrides");
  }
  if (axis.values.empty()) throw SceneError(where + ": sweep." + name + ": no values");
  return axis;
}

}  // namespace

StudyAxis parse_sweep(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw SceneError("--sweep '" + text + "': expected key=v1,v2,...");
  StudyAxis axis{text.substr(0, eq), {}};
  for (const std::string& v : split_values(text.substr(eq + 1))) {
    if (v.empty()) throw SceneError("--sweep '" + text + "': an empty value");
    axis.values.push_back({v, {axis.name + "=" + v}});
  }
  return axis;
}

namespace {
YAML::Node load_yaml_file(const std::filesystem::path& file) {
  try {
    const std::string text = io::read_file(file, largest_kept_file, io::Links::follow);
    refuse_alias_bombs(text, file.string());
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(file.string() + ": line " + std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}
}  // namespace

bool is_study_file(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) return false;
  const YAML::Node root = load_yaml_file(file);
  return root.IsMap() && root["scene"];
}

Study read_study_file(const std::filesystem::path& file) {
  const std::string where = file.string();
  const YAML::Node root = load_yaml_file(file);
  if (!root.IsMap()) throw SceneError(where + ": expected a mapping (scene, sweep, ...)");
  Study study;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    try {
      if (key == "scene") study.scene = v.as<std::string>();
      else if (key == "out") study.out = v.as<std::string>();
      else if (key == "curve_over") study.curve_over = v.IsNull() ? "" : v.as<std::string>();
      else if (key == "repeats") {
        study.repeats = v.as<int>();
        if (study.repeats < 1 || study.repeats > max_study_repeats)
          throw SceneError(where + ": repeats: a whole number from 1 to " + std::to_string(max_study_repeats));
      }
      else if (key == "set")
        for (const YAML::Node& s : v) study.sets.push_back(s.as<std::string>());
      else if (key == "errors")
        for (const YAML::Node& s : v) study.errors.push_back(s.as<std::string>());
      else if (key == "sweep") {
        if (!v.IsMap()) throw SceneError(where + ": sweep: expected a mapping of axes");
        for (const auto& axis : v) study.axes.push_back(read_axis(axis.second, axis.first.as<std::string>(), where));
      } else if (key != "description")
        throw SceneError(where + ": unknown key '" + key + "' (scene, out, set, sweep, curve_over, errors, repeats, description)");
    } catch (const YAML::Exception& e) {
      throw SceneError(where + ": " + key + ": " + e.what());
    }
  }
  if (study.scene.empty()) throw SceneError(where + ": scene: missing");
  if (study.out.empty()) study.out = std::filesystem::path("out/studies") / file.stem();
  return study;
}

namespace {

// A run's folder for its repeat `r` (0: the first).
std::string repeat_folder(const std::string& folder, int r) {
  return r == 0 ? folder : folder + ".repeat-" + std::to_string(r + 1);
}

// The summary of a run that finished in `dir` before, made from the same scene text and
// overrides; null otherwise (a folder made otherwise is run again).
Json::Value finished_before(const std::filesystem::path& dir, const SceneText& text, const std::string& overrides) {
  if (!std::filesystem::is_regular_file(dir / "summary.json") || read_kept(dir / "study_overrides.txt") != overrides ||
      read_kept(dir / "scene.yaml") != text.yaml)
    return Json::Value();
  Json::Value summary;
  try {
    summary = read_summary(dir);
  } catch (const std::exception&) {
    return Json::Value();
  }
  const bool finished = !summary["interrupted"].asBool() && summary["status"].asString() != "running";
  return finished ? summary : Json::Value();
}

// What became of a run made now: its summary, or why there is none.
struct Attempt {
  Json::Value summary;  // null when it failed or was interrupted
  std::string failure;
  bool interrupted = false;
};

Attempt run_in(const std::filesystem::path& dir, const SceneText& text, const std::vector<std::string>& sets,
               const std::string& overrides, const std::atomic<bool>* stop_requested) {
  Attempt a;
  try {
    if (const std::string refused = ready_run_folder(dir); !refused.empty()) throw std::runtime_error(refused);
    const Scene scene = parse_scene(text.yaml, text.source, sets);
    const RunResult result = run_scene(scene, {dir, true, false, stop_requested});
    io::OutputDirectory kept(dir, is_run_output);
    io::write_file_atomic(kept.file("study_overrides.txt"), overrides);
    io::write_file_atomic(kept.file("scene.yaml"), text.yaml);
    if (result.interrupted) a.interrupted = true, a.failure = "interrupted";
    else a.summary = result.summary;
  } catch (const std::exception& e) {
    a.failure = e.what();
  }
  return a;
}

}  // namespace

StudyOutcome run_study(const Study& study, const std::atomic<bool>* stop_requested, bool progress) {
  StudyOutcome outcome;
  check_names(study);
  const SceneText text = load_scene_text(study.scene);
  io::OutputDirectory out(study.out, is_study_output);
  const std::vector<StudyPoint> points = product(study);
  std::vector<RunRecord> records;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const StudyPoint& p = points[k];
    RunRecord record{p, Json::Value(), "", {}, {}};
    std::vector<std::string> sets = study.sets;
    sets.insert(sets.end(), p.sets.begin(), p.sets.end());
    std::string overrides;
    for (const std::string& set : sets) overrides += set + "\n";
    for (int r = 0; r < study.repeats; ++r) {
      const std::string folder = repeat_folder(p.folder, r);
      Json::Value summary = finished_before(study.out / folder, text, overrides);
      if (!summary.isNull()) {
        ++outcome.skipped;
      } else if (outcome.interrupted) {
        break;  // the rest is for the next call
      } else {
        if (progress) std::fprintf(stderr, "sph study: [%zu/%zu] %s\n", k + 1, points.size(), folder.c_str());
        const Attempt a = run_in(study.out / folder, text, sets, overrides, stop_requested);
        if (a.summary.isNull()) {
          record.failure = a.failure;
          if (a.interrupted) outcome.interrupted = true;
          else ++outcome.failed;
          if (progress && !a.interrupted) std::fprintf(stderr, "sph study:   failed: %s\n", a.failure.c_str());
          break;  // a failed run is not repeated
        }
        summary = a.summary;
        ++outcome.ran;
        if (progress) {
          const bool stable = summary["stable"].asBool();
          const std::string why = summary["diagnosis"].asString().empty() ? summary["instability"]["text"].asString()
                                                                          : summary["diagnosis"].asString();
          std::fprintf(stderr, "sph study:   %s, %.1f s%s%s\n", stable ? "stable" : "UNSTABLE", summary["wall_seconds"].asDouble(),
                       stable ? "" : ": ", stable ? "" : why.c_str());
        }
      }
      record.wall.push_back(summary["wall_seconds"].asDouble());
      record.cpu.push_back(summary["cpu_seconds"].asDouble());
      if (r == 0) record.summary = std::move(summary);
    }
    records.push_back(std::move(record));
  }
  add_converged_errors(study, study.out, records);
  write_table(out, study, records);
  outcome.plotted = write_plot(out, study, records);
  return outcome;
}

}  // namespace sph
