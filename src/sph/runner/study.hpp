#pragma once
// A study (sph study): the runs of a product of sweeps over scene keys, one after another with all
// threads, each in its own folder; then study.csv (a row per run: the swept values, size, cost,
// validation numbers, stability measures, stable and why not) and error_vs_runtime.png (the
// validation error against wall seconds on log axes, each configuration a curve over the cost
// axis, unstable runs marked; drawn by gnuplot from error_vs_runtime.gp, kept beside it).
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

struct Study {
  std::string scene;              // a scene file or a built-in name
  std::vector<std::string> sets;  // overrides for every run
  std::vector<StudyAxis> axes;
  std::filesystem::path out;
  // The axis a curve runs over (its values in the order given); "" or absent: every run a point.
  std::string curve_over = "resolution";
  // The validation numbers on the plot's y axes, a panel each (dotted paths into summary.json's
  // validation); empty: the analysis' own (the dam break: the front RMS after the best delay, and
  // without the delay).
  std::vector<std::string> errors;
};

// "key=v1,v2,..." (commas inside brackets or braces do not split).
StudyAxis parse_sweep(const std::string& text);

// Whether `file` is a study file (a mapping with a `scene` key) rather than a scene; SceneError
// naming the file and the line if it is not valid YAML.
bool is_study_file(const std::filesystem::path& file);

// A study file (docs/studies/*.yaml): scene, out, set, sweep (a mapping of axes, in order),
// curve_over, errors. Throws SceneError naming the file and the key.
Study read_study_file(const std::filesystem::path& file);

struct StudyOutcome {
  std::size_t ran = 0, skipped = 0, failed = 0;
  bool interrupted = false;
  bool plotted = false;  // gnuplot drew error_vs_runtime.png
};

StudyOutcome run_study(const Study& study, const std::atomic<bool>* stop_requested, bool progress = true);

}  // namespace sph
