// sph study on a tiny dam break: the product of two sweeps, a failing run that does not stop the
// study, the table and the plot's data, a second call that runs nothing, and a study file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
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
  // Two curves (cubic, wendland) of two points each in the plot's data: the time's median and
  // range, and a column for each of the five errors (the experiment's two, the finest run's three),
  // headed by the curve's name and its observed order.
  std::vector<std::string> headers;
  for (const std::string& line : lines_of(dir / "error_vs_runtime.dat"))
    if (line.rfind("wall_seconds\twall_seconds_min\twall_seconds_max\t", 0) == 0) headers.push_back(line);
  ASSERT_EQ(headers.size(), 2u);
  EXPECT_EQ(std::count(headers[0].begin(), headers[0].end(), '\t'), 7);
  EXPECT_NE(headers[0].find("\tcubic (p = "), std::string::npos) << headers[0];
  EXPECT_NE(headers[1].find("\twendland (p = "), std::string::npos) << headers[1];
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "error_vs_runtime.gp"));
  // The finest run of each kernel is the other's reference: its own difference is zero.
  const std::vector<std::string> orders = lines_of(dir / "observed_orders.csv");
  ASSERT_EQ(orders.size(), 11u);  // header + 2 configurations x 5 errors
  EXPECT_EQ(orders[3].rfind("cubic,converged.front_rms,", 0), 0u) << orders[3];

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

// Each run made `repeats` times, each in its own folder: the table's time is their median, with
// their range, and the answers are the first's (the same in every repeat).
TEST(Study, RepeatsEachRunAndTabulatesTheMedianTimeAndItsRange) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sph2d_study_repeats";
  fs::remove_all(dir);
  Study study;
  study.scene = "dam_break";
  study.sets = {"end_time=0.02", "vtk=off", "resolution=6"};
  study.axes = {parse_sweep("kernel=wendland")};
  study.out = dir;
  study.repeats = 3;
  EXPECT_EQ(run_study(study, nullptr, false).ran, 3u);
  std::vector<double> walls;
  for (const char* folder : {"kernel-wendland", "kernel-wendland.repeat-2", "kernel-wendland.repeat-3"}) {
    std::ifstream in(dir / folder / "summary.json");
    std::stringstream text;
    text << in.rdbuf();
    const std::string key = "\"wall_seconds\" : ";
    const auto at = text.str().find(key);
    ASSERT_NE(at, std::string::npos) << folder;
    walls.push_back(std::stod(text.str().substr(at + key.size())));
  }
  std::sort(walls.begin(), walls.end());
  const std::vector<std::string> table = lines_of(dir / "study.csv");
  ASSERT_EQ(table.size(), 2u);
  std::vector<std::string> header, row;
  for (const auto& [line, fields] : {std::pair{table[0], &header}, std::pair{table[1], &row}}) {
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');) fields->push_back(field);
  }
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? std::string() : row.at(static_cast<std::size_t>(it - header.begin()));
  };
  EXPECT_EQ(column("repeats"), "3");
  EXPECT_DOUBLE_EQ(std::stod(column("wall_seconds")), walls[1]);
  EXPECT_DOUBLE_EQ(std::stod(column("wall_seconds_min")), walls[0]);
  EXPECT_DOUBLE_EQ(std::stod(column("wall_seconds_max")), walls[2]);
  EXPECT_GT(std::stod(column("cpu_seconds")), 0.0);
  const StudyOutcome again = run_study(study, nullptr, false);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.skipped, 3u);
  fs::remove_all(dir);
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
  std::ofstream(file) << "scene: dam_break\nrepeats: 3\n";
  EXPECT_EQ(read_study_file(file).repeats, 3);
  std::ofstream(file) << "scene: dam_break\nrepeats: 0\n";
  EXPECT_THROW(read_study_file(file), SceneError);
  std::filesystem::remove(file);
}


// A study file is shared, and its `out` and its sweep name the folders a study runs in.
// A study runs only in folders it made (a run's manifest marks them), so an axis `my` with a value
// `project` does not empty someone's my-project; it replaces only what its own runs wrote.
TEST(Study, RunsOnlyInFoldersItMadeAndReplacesOnlyWhatItsRunsWrote) {
  namespace fs = std::filesystem;
  const fs::path home = fs::temp_directory_path() / "sph2d_study_home";
  fs::remove_all(home);
  fs::create_directories(home / "my-project");
  std::ofstream(home / "my-project" / "thesis.tex") << "years of work";
  fs::create_directories(home / "elsewhere");
  fs::create_directory_symlink(home / "elsewhere", home / "my-link");
  Study study;
  study.scene = "dam_break";
  study.sets = {"end_time=0.01", "vtk=off", "resolution=6"};
  study.axes = {StudyAxis{"my", {{"project", {}}, {"link", {}}, {"run", {}}}}};
  study.out = home;
  const StudyOutcome first = run_study(study, nullptr, false);
  EXPECT_EQ(first.failed, 2u);
  EXPECT_EQ(first.ran, 1u);
  std::ifstream thesis(home / "my-project" / "thesis.tex");
  std::string text((std::istreambuf_iterator<char>(thesis)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "years of work");
  EXPECT_EQ(std::distance(fs::directory_iterator(home / "my-project"), fs::directory_iterator()), 1);
  EXPECT_TRUE(fs::is_empty(home / "elsewhere"));
  const std::vector<std::string> table = lines_of(home / "study.csv");
  ASSERT_EQ(table.size(), 4u);
  EXPECT_NE(table[1].find("a study runs only in folders it made"), std::string::npos) << table[1];
  EXPECT_NE(table[2].find("is a symbolic link"), std::string::npos) << table[2];
  // Run again with other overrides: the run's files are replaced, a file someone put beside them stays.
  std::ofstream(home / "my-run" / "notes.txt") << "mine";
  study.sets.push_back("c0=25");
  EXPECT_EQ(run_study(study, nullptr, false).ran, 1u);
  EXPECT_TRUE(fs::exists(home / "my-run" / "notes.txt"));
  EXPECT_NE(lines_of(home / "my-run" / "study_overrides.txt").back().find("c0=25"), std::string::npos);
  fs::remove_all(home);
}

// Names from a study file or the command line go by the one rule for names, and a
// configuration's name reaches gnuplot only as data (the header of its block), so a label that
// is odd but a name plots as it is and runs nothing.
TEST(Study, NamesAreCheckedAndLabelsReachThePlotOnlyAsData) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sph2d_study_names";
  fs::remove_all(dir);
  const fs::path pwned = dir / "pwned";
  Study study;
  study.scene = "dam_break";
  study.sets = {"end_time=0.1", "vtk=off", "resolution=6", "output_interval=0.01"};
  study.out = dir;
  study.errors = {"front_vs_T.rms"};
  auto refused = [&](Study bad, const std::string& why) {
    try {
      run_study(bad, nullptr, false);
      ADD_FAILURE() << "accepted; expected: " << why;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  Study bad = study;
  bad.errors = {"front_vs_T.rms'.system('touch " + pwned.string() + "').'"};
  refused(bad, "the error 'front_vs_T.rms'.system(");
  bad = study;
  bad.curve_over = "resolution`touch " + pwned.string() + "`";
  refused(bad, "curve_over 'resolution`touch");
  bad = study;
  bad.axes = {parse_sweep("kernel=cubic,it's")};
  refused(bad, "the value of sweep axis 'kernel' 'it's': a name holds no quote character");
  EXPECT_FALSE(fs::exists(dir)) << "a refused study wrote";

  const std::string odd = "cubic @x $(touch " + pwned.string() + ") #1, [2]; |";
  study.axes = {StudyAxis{"method", {{odd, {"kernel=cubic"}}}}};
  study.curve_over = "";
  ASSERT_EQ(run_study(study, nullptr, false).ran, 1u);
  EXPECT_EQ(lines_of(dir / "error_vs_runtime.dat").front(), "wall_seconds\twall_seconds_min\twall_seconds_max\t" + odd);
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::is_regular_file(dir / "error_vs_runtime.png"));
  }
  EXPECT_FALSE(fs::exists(pwned));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sph
