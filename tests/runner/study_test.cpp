// sph study on a tiny dam break: the product of two sweeps, a failing run that does not stop the
// study, the table and the plot's data, a second call that runs nothing, and a study file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sph/runner/study.hpp"
#include "sph/scene/scene.hpp"

namespace sph {
namespace {

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Study, SweepsTabulatesSkipsFinishedRunsAndGoesOnPastAFailure) {
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_study";
  std::filesystem::remove_all(dir);
  Study study;
  study.scene = "dam_break";
  study.sets = {"end_time=0.1", "vtk=off", "output_interval=0.01"};  // to T = 1.2: 3 front points
  study.axes = {parse_sweep("kernel=cubic,wendland,nonsense"), parse_sweep("resolution=6,8")};
  study.out = dir;
  const StudyOutcome first = run_study(study, nullptr, false);
  EXPECT_EQ(first.ran, 4u);
  EXPECT_EQ(first.failed, 2u);  // kernel=nonsense, at both resolutions
  EXPECT_EQ(first.skipped, 0u);
  const std::vector<std::string> table = lines_of(dir / "study.csv");
  ASSERT_EQ(table.size(), 7u);  // header + 6 runs
  EXPECT_EQ(table[0].rfind("run,kernel,resolution,fluid_particles,", 0), 0u) << table[0];
  EXPECT_NE(table[0].find("validation.front_vs_T_best_delay.rms"), std::string::npos);
  EXPECT_NE(table[0].find("stability.max_clumped_fraction"), std::string::npos);
  EXPECT_EQ(table[1].rfind("kernel-cubic_resolution-6,cubic,6,72,", 0), 0u) << table[1];  // 6 x 12 fluid
  EXPECT_NE(table[5].find("nonsense"), std::string::npos);
  // Two curves (cubic, wendland) of two points each in the plot's data.
  std::ifstream data(dir / "error_vs_runtime.dat");
  std::stringstream text;
  text << data.rdbuf();
  EXPECT_NE(text.str().find("# cubic\n"), std::string::npos);
  EXPECT_NE(text.str().find("# wendland\n"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "error_vs_runtime.gp"));

  const auto written = std::filesystem::last_write_time(dir / "kernel-cubic_resolution-6" / "summary.json");
  const StudyOutcome second = run_study(study, nullptr, false);
  EXPECT_EQ(second.ran, 0u);
  EXPECT_EQ(second.skipped, 4u);
  EXPECT_EQ(std::filesystem::last_write_time(dir / "kernel-cubic_resolution-6" / "summary.json"), written);
  EXPECT_EQ(lines_of(dir / "study.csv").size(), 7u);

  // Other overrides for the same folder, or another scene: run again.
  study.sets.push_back("c0=25");
  study.axes = {parse_sweep("kernel=cubic"), parse_sweep("resolution=6")};
  EXPECT_EQ(run_study(study, nullptr, false).ran, 1u);
  study.scene = "dam_break_paper";
  EXPECT_EQ(run_study(study, nullptr, false).ran, 1u);
  EXPECT_EQ(run_study(study, nullptr, false).skipped, 1u);
  std::filesystem::remove_all(dir);
}

TEST(Study, SweepValuesKeepBracketsWhole) {
  const StudyAxis axis = parse_sweep("refinement.zones=[{rectangle: [0, 0, 1, 1]}],[{circle: [0, 0, 1]}]");
  ASSERT_EQ(axis.values.size(), 2u);
  EXPECT_EQ(axis.values[0].second.front(), "refinement.zones=[{rectangle: [0, 0, 1, 1]}]");
  EXPECT_THROW(parse_sweep("kernel"), SceneError);
  EXPECT_THROW(parse_sweep("kernel=cubic,,wendland"), SceneError);
}

TEST(Study, FileNamesScenePresetsAndNamedConfigurations) {
  const auto file = std::filesystem::temp_directory_path() / "sph2d_study_file.yaml";
  std::ofstream(file) << "scene: dam_break\nset: [end_time=0.01]\nsweep:\n  method:\n    none: []\n"
                         "    akde_shifting: [smoothing_length=akde, shifting=on]\n  resolution: [6, 8]\n";
  const Study study = read_study_file(file);
  EXPECT_EQ(study.scene, "dam_break");
  EXPECT_EQ(study.out, std::filesystem::path("out/studies/sph2d_study_file"));
  ASSERT_EQ(study.axes.size(), 2u);
  EXPECT_EQ(study.axes[0].name, "method");
  ASSERT_EQ(study.axes[0].values.size(), 2u);
  EXPECT_TRUE(study.axes[0].values[0].second.empty());
  EXPECT_EQ(study.axes[0].values[1].second, (std::vector<std::string>{"smoothing_length=akde", "shifting=on"}));
  EXPECT_EQ(study.axes[1].values[1].second, (std::vector<std::string>{"resolution=8"}));
  std::ofstream(file) << "scene: dam_break\nsweeps: {}\n";
  EXPECT_THROW(read_study_file(file), SceneError);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace sph
