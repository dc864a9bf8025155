#pragma once
// A study (sph study): the runs of a product of sweeps over scene keys, one after another with all
// threads, each in its own folder (and each repeated `repeats` times, in FOLDER.repeat-2, ...);
// then study.csv (a row per run: the swept values, size, cost as the median of the repeats and
// its range, validation numbers, stability measures, stable and why not), observed_orders.csv
// (each configuration's order of convergence per error over the curve axis) and
// error_vs_runtime.png (a panel per error, its absolute value against the median wall seconds on
// log axes with the repeats' range as error bars, each configuration a curve over the cost axis
// with its observed order in the key, unstable runs crossed; drawn by gnuplot from
// error_vs_runtime.gp, kept beside it). The dam break is also compared with the finest run of
// each configuration (converged_reference.hpp).
//
// A run that fails goes in the table with its reason and the study goes on; a run already finished
// (its summary.json, not interrupted, made from the same scene text, scene.yaml, with the same
// overrides, study_overrides.txt) is not run again, so an interrupted study is continued by the
// same command, and a changed scene is run anew.

#include <atomic>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sph {

// One dimension of a study. Each value has a label (for the folder and the table) and the
// overrides (--set) it stands for: `kernel: [cubic, wendland]` gives ("cubic", {"kernel=cubic"}), ...;
// a named value can stand for several (`method: {akde_shifting: [smoothing_length=akde, shifting=on]}`).
struct StudyAxis {
  std::string name;
  std::vector<std::pair<std::string, std::vector<std::string>>> values;
};

inline constexpr int max_study_repeats = 99;

struct Study {
  std::string scene;              // a scene file or a built-in name
  std::vector<std::string> sets;  // overrides for every run
  std::vector<StudyAxis> axes;
  std::filesystem::path out;
  // The axis a curve runs over (its values in the order given); "" or absent: every run a point.
  std::string curve_over = "resolution";
  // The validation numbers on the plot's y axes, a panel each (dotted paths into summary.json's
  // validation, or converged.* for the dam break against its finest run); empty: the analysis'
  // own (the dam break: the front RMS after the best delay and without it, and the front, height
  // and far-wall pressure against the finest run).
  std::vector<std::string> errors;
  // How many times each run is made: its wall and CPU time are the median of these, with their
  // range (a run's answers do not depend on the repeat).
  int repeats = 1;
};

// "key=v1,v2,..." (commas inside brackets or braces do not split).
StudyAxis parse_sweep(const std::string& text);

// Whether `file` is a study file (a mapping with a `scene` key) rather than a scene; SceneError
// naming the file and the line if it is not valid YAML.
bool is_study_file(const std::filesystem::path& file);

// A study file (docs/studies/*.yaml): scene, out, set, sweep (a mapping of axes, in order),
// curve_over, errors, repeats. Throws SceneError naming the file and the key.
Study read_study_file(const std::filesystem::path& file);

struct StudyOutcome {
  std::size_t ran = 0, skipped = 0, failed = 0;
  bool interrupted = false;
  bool plotted = false;  // gnuplot drew error_vs_runtime.png
};

StudyOutcome run_study(const Study& study, const std::atomic<bool>* stop_requested, bool progress = true);

}  // namespace sph
