// Checkpoint and restart: a run paused or killed after a checkpoint and resumed ends
// bitwise as the same run done in one go: the same diagnostics.csv, probes.csv, frames, .pvd and
// movie, byte for byte, and the same summary but for its timing.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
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
      for (const char* timing : {"wall_seconds", "cpu_seconds", "particle_steps_per_second", "threads", "resumed_at", "checkpoints", "neighbour_searches",
                                 "time_shares", "steps_on_one_thread", "steps_on_all_threads", "thread_changes"})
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
              "refinement.velocity_gradient=15", "refinement.merge=on", "refinement.hysteresis=0", "refinement.max_level=2", "integrator=leapfrog",
              "smoothing_length=rate", "shifting=on"},
             0.03, 0.05, "refinement.merged_groups"},
        // Outflow layers, drained mass, probes and the analysis' state.
        Case{"tank_drain", "tank_drain", {"resolution=80", "ramp=0", "end_time=0.03", "output_interval=0.005", "movie=on"}, 0.012,
             0.021, "removed_at_outlets"},
        // A swaying tank of adami walls under leapfrog: its acceleration, which the ghost
        // pressure reads before the first move after the resume.
        Case{"moving_adami_walls", "dam_break",
             {"resolution=10", "end_time=0.05", "output_interval=0.01", "walls.0.velocity=[0.05*sin(40*t), 0]",
              "wall_model=adami", "viscous_form=morris", "integrator=leapfrog"},
             0.025, 0.045, "steps"},
        // Open boundaries under leapfrog: buffers that become fluid (their half steps), the new
        // ids of the inlet's copies, the openings' counts.
        Case{"open_boundaries", "channel", {"resolution=10", "end_time=0.6", "output_interval=0.1", "integrator=leapfrog"}, 0.25,
             0.45, "openings.inlet.particles_in"},
        // Time bins over a refined zone (two bins from the first step): each particle's last step,
        // the bins set at the first step after the resume from the restored rates and lists.
        Case{"time_bins", "dam_break",
             {"resolution=10", "end_time=0.06", "output_interval=0.01", "refinement.zones=[{rectangle: [0, 0, 0.6, 0.146]}]",
              "refinement.transition=4", "integrator=leapfrog", "time_bins=on"},
             0.025, 0.045, "time_bins.sub_steps"},
        // Verlet in bins, shifted: the densities each step starts from (rho_start).
        Case{"verlet_time_bins", "dam_break",
             {"resolution=10", "end_time=0.06", "output_interval=0.01", "refinement.zones=[{rectangle: [0, 0, 0.6, 0.146]}]",
              "refinement.transition=4", "integrator=verlet", "time_bins=on", "shifting=on"},
             0.025, 0.045, "time_bins.sub_steps"}),
    [](const ::testing::TestParamInfo<Case>& test) { return test.param.name; });


// A checkpoint is a file from anywhere (a run folder copied from a cluster) and its
// checksum guards against damage, not against an attacker, who recomputes it. A crafted
// checkpoint is refused naming its part, before the run steps or reads a file it did not write.
class CraftedCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sph2d_crafted_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    const Scene s = parse_scene(std::string(find_builtin_scene("dam_break")->yaml), "dam_break",
                                {"resolution=6", "end_time=0.05", "vtk=off", "movie=on", "pictures=[0.01]"});
    RunOptions paused{dir_, true, false, nullptr};
    paused.stop_at = 0.02;
    ASSERT_TRUE(run_scene(s, paused).paused);
    const std::string file = read(dir_ / checkpoint_file);
    const std::size_t header = std::string_view("sph2d checkpoint\n").size() + sizeof(std::uint32_t);
    io::Archive contents(file.substr(header, file.size() - header - sizeof(std::uint64_t)), "test");
    contents.value(parts_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The offset just past the section `name` of a part (the name stored as its length and bytes).
  static std::size_t after_section(const std::string& part, const std::string& name) {
    std::string marker(sizeof(std::uint64_t), '\0');
    const std::uint64_t length = name.size();
    std::memcpy(marker.data(), &length, sizeof length);
    marker += name;
    const std::size_t at = part.find(marker);
    EXPECT_NE(at, std::string::npos) << name;
    return at + marker.size();
  }
  template <class T>
  static void poke(std::string& part, std::size_t at, T value) {
    std::memcpy(part.data() + at, &value, sizeof value);
  }
  // Writes the parts as a checkpoint (checksum and all), resumes it and expects the refusal.
  void expect_refused(const std::string& part, const std::string& why) {
    io::Archive contents;
    contents.value(parts_);
    std::ofstream(dir_ / checkpoint_file, std::ios::binary) << io::Checkpoint::frame(contents.bytes());
    try {
      Resumable r = read_checkpoint(dir_);
      RunOptions options{dir_, true, false, nullptr};
      options.resume = &r.checkpoint;
      run_scene(parse_scene(r.scene_yaml, r.scene_source), options);
      ADD_FAILURE() << "a crafted " << part << " was resumed";
    } catch (const io::ArchiveError& e) {
      EXPECT_NE(std::string(e.what()).find("part '" + part + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
  std::map<std::string, std::string> parts_;
};

TEST_F(CraftedCheckpoint, MovieFrameLargerThanItsPixelsIsRefused) {
  std::string& pictures = parts_["pictures"];
  const std::size_t width = after_section(pictures, "movie") + 2 * sizeof(std::uint64_t);  // past its size and frame count
  poke(pictures, width, 4000);
  poke(pictures, width + sizeof(int), 4000);
  expect_refused("pictures", "a movie of 3 frames of 4000 x 4000 pixels");
}

TEST_F(CraftedCheckpoint, TimeThatIsNotFiniteIsRefused) {  // the run looped for ever
  poke(parts_["solver"], after_section(parts_["solver"], "solver"), std::numeric_limits<double>::quiet_NaN());
  expect_refused("solver", "the time nan s");
}

TEST_F(CraftedCheckpoint, PictureFileOutsideTheFolderIsRefused) {  // the sheet would read it back
  std::ofstream(dir_.parent_path() / "sph2d_crafted_victim.png") << "not the run's";
  std::string& pictures = parts_["pictures"];
  const std::size_t at = after_section(pictures, "pictures");
  std::uint64_t length = 0;
  std::memcpy(&length, pictures.data() + at, sizeof length);
  const std::string list = R"([{"file": "../sph2d_crafted_victim.png", "time": 0.01}])";
  const std::uint64_t crafted = list.size();
  pictures = pictures.substr(0, at) + std::string(reinterpret_cast<const char*>(&crafted), sizeof crafted) + list +
             pictures.substr(at + sizeof length + length);
  expect_refused("pictures", "a picture list whose files are not the pictures' names");
  fs::remove(dir_.parent_path() / "sph2d_crafted_victim.png");
}

TEST_F(CraftedCheckpoint, SmoothingLengthNoMethodReachesIsRefused) {  // every pair a neighbour
  poke(parts_["particles"], after_section(parts_["particles"], "h") + sizeof(std::uint64_t), 1e3);
  expect_refused("particles", "a smoothing length of 1000");
}

// A checkpoint or summary that is a link (to /dev/zero: memory exhausted) or a FIFO (never ends)
// is refused at once.
TEST_F(CraftedCheckpoint, LinksAndFifosAreNotRead) {
  fs::remove(dir_ / checkpoint_file);
  fs::create_symlink("/dev/zero", dir_ / checkpoint_file);
  EXPECT_THROW(read_checkpoint(dir_), io::ArchiveError);
  fs::remove(dir_ / checkpoint_file);
  ASSERT_EQ(::mkfifo((dir_ / checkpoint_file).c_str(), 0600), 0);
  EXPECT_THROW(read_checkpoint(dir_), io::ArchiveError);
  fs::remove(dir_ / "summary.json");
  fs::create_symlink("/dev/zero", dir_ / "summary.json");
  EXPECT_THROW(read_summary(dir_), std::runtime_error);
}

}  // namespace
}  // namespace sph
