// Checkpoint and restart (issue 13): a run paused or killed after a checkpoint and resumed ends
// bitwise as the same run done in one go: the same diagnostics.csv, probes.csv, frames, .pvd and
// movie, byte for byte, and the same summary but for its timing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "sph/runner/report.hpp"
#include "sph/runner/run.hpp"
#include "sph/scene/builtin_scenes.hpp"

namespace sph {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct Case {
  std::string name, scene;
  std::vector<std::string> sets;
  double pause_at, killed_at;  // a checkpoint at pause_at, and files written on to killed_at
  std::string grows;            // a summary count that must grow after the pause: the state resumed is used
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Resume : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {  // a folder per test: ctest runs them side by side
    std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();  // "Paused.../dam_break"
    std::replace(test.begin(), test.end(), '/', '_');
    dir_ = fs::temp_directory_path() / ("sph2d_resume_" + test);
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Scene scene() const {
    const Case& c = GetParam();
    return parse_scene(std::string(find_builtin_scene(c.scene)->yaml), c.scene, c.sets);
  }
  RunResult resume(const fs::path& run, double stop_at = std::numeric_limits<double>::infinity()) {
    Resumable r = read_checkpoint(run);
    RunOptions options{run, true, false, nullptr};
    options.resume = &r.checkpoint;
    options.stop_at = stop_at;
    return run_scene(parse_scene(r.scene_yaml, r.scene_source), options);
  }
  // Every file of the one-go run is in the resumed run's folder with the same bytes.
  void expect_same_files(const fs::path& one_go, const fs::path& resumed) {
    std::size_t compared = 0;
    for (const auto& entry : fs::directory_iterator(one_go)) {
      const std::string name = entry.path().filename().string();
      const std::string ext = entry.path().extension().string();
      if (ext != ".csv" && ext != ".vtp" && ext != ".pvd" && ext != ".gif") continue;  // not the timing or the PNGs' text
      EXPECT_TRUE(read(entry.path()) == read(resumed / name)) << name << " differs from the one-go run's";
      ++compared;
    }
    EXPECT_GE(compared, 4u);
    for (const auto& entry : fs::directory_iterator(resumed))  // nothing the one-go run did not write
      EXPECT_TRUE(fs::exists(one_go / entry.path().filename())) << entry.path().filename();
    Json::Value a = read_summary(one_go), b = read_summary(resumed);
    ASSERT_EQ(b["resumed_at"].size(), 1u);
    EXPECT_NEAR(b["resumed_at"][0].asDouble(), GetParam().pause_at, 0.002);
    for (Json::Value* s : {&a, &b})
      for (const char* timing : {"wall_seconds", "particle_steps_per_second", "threads", "resumed_at", "checkpoints",
                                 "time_shares", "steps_on_one_thread", "steps_on_all_threads"})
        s->removeMember(timing);
    EXPECT_EQ(a.toStyledString(), b.toStyledString());
    EXPECT_FALSE(fs::exists(resumed / checkpoint_file));  // a finished run has nothing to resume
  }
  fs::path dir_;
};

TEST_P(Resume, PausedRunEndsBitwiseAsOneGo) {
  const Scene s = scene();
  const RunResult whole = run_scene(s, {dir_ / "one_go", true, false, nullptr});
  ASSERT_TRUE(whole.diagnosis.empty()) << whole.diagnosis;
  RunOptions paused{dir_ / "paused", true, false, nullptr};
  paused.stop_at = GetParam().pause_at;
  const RunResult first = run_scene(s, paused);
  ASSERT_TRUE(first.paused) << first.diagnosis;
  EXPECT_EQ(read_summary(dir_ / "paused")["status"].asString(), "paused");
  const auto count = [&](const Json::Value& summary) {
    const Json::Value* v = &summary;
    for (std::size_t at = 0, dot = 0; dot != std::string::npos; at = dot + 1)
      v = &(*v)[GetParam().grows.substr(at, (dot = GetParam().grows.find('.', at)) - at)];
    return v->asDouble();
  };
  const double at_pause = count(first.summary);
  const RunResult rest = resume(dir_ / "paused");
  EXPECT_TRUE(rest.diagnosis.empty()) << rest.diagnosis;
  EXPECT_GT(count(rest.summary), at_pause) << GetParam().grows;
  expect_same_files(dir_ / "one_go", dir_ / "paused");
  EXPECT_THROW(resume(dir_ / "paused"), io::ArchiveError);  // done: nothing to resume
}

// A run killed after its checkpoint has written rows, frames and movie frames beyond it: the
// resumed run drops them and writes them again. (tests/app/cli_test.sh kills a real process.)
TEST_P(Resume, RunKilledAfterItsCheckpointEndsBitwiseAsOneGo) {
  const Scene s = scene();
  run_scene(s, {dir_ / "one_go", true, false, nullptr});
  RunOptions paused{dir_ / "killed", true, false, nullptr};
  paused.stop_at = GetParam().pause_at;
  ASSERT_TRUE(run_scene(s, paused).paused);
  const std::string checkpoint = read(dir_ / "killed" / checkpoint_file);
  ASSERT_TRUE(resume(dir_ / "killed", GetParam().killed_at).paused);  // the output a kill would leave
  std::ofstream(dir_ / "killed" / checkpoint_file, std::ios::binary) << checkpoint;  // the last checkpoint before it
  resume(dir_ / "killed");
  expect_same_files(dir_ / "one_go", dir_ / "killed");
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Resume,
    ::testing::Values(
        Case{"dam_break", "dam_break", {"resolution=10", "end_time=0.06", "output_interval=0.01", "movie=on"}, 0.025, 0.045,
             "steps"},
        // Splitting and merging (ids, levels, the parents of open sibling sets: the merges come
        // after the pause), leapfrog's half steps, h integrated by (26), shifting.
        Case{"splitting",
             "dam_break",
             {"resolution=10", "end_time=0.08", "output_interval=0.01", "refinement.zones=[{rectangle: [0, 0, 0.146, 0.08]}]",
              "refinement.velocity_gradient=15", "refinement.merge=on", "refinement.max_level=2", "integrator=leapfrog",
              "smoothing_length=rate", "shifting=on"},
             0.03, 0.05, "refinement.merged_groups"},
        // Outflow layers, drained mass, probes and the analysis' state.
        Case{"tank_drain", "tank_drain", {"resolution=80", "ramp=0", "end_time=0.03", "output_interval=0.005", "movie=on"}, 0.012,
             0.021, "removed_at_outlets"}),
    [](const ::testing::TestParamInfo<Case>& test) { return test.param.name; });

}  // namespace
}  // namespace sph
