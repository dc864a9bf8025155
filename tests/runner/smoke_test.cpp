// A smoke run of every built-in scene (a few steps, no files) and of the output path of one
// (STYLE: "a smoke run of every app and built-in scene").
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "sph/io/gif_movie.hpp"
#include "sph/io/particle_image.hpp"
#include "sph/runner/picture_series.hpp"
#include "sph/runner/report.hpp"
#include "sph/scene/size_estimate.hpp"
#include "sph/runner/run.hpp"
#include "sph/scene/builtin_scenes.hpp"

namespace sph {
namespace {

class BuiltinSceneSmoke : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinSceneSmoke, RunsAFewStepsStably) {
  const auto builtin = find_builtin_scene(GetParam());
  ASSERT_TRUE(builtin.has_value());
  const Scene scene = parse_scene(std::string(builtin->yaml), GetParam(), {"end_time=0.002", "output_interval=0.001"});
  const RunResult result = run_scene(scene, {"", false, false, nullptr});
  EXPECT_TRUE(result.stable) << result.diagnosis;
  EXPECT_EQ(result.summary["sim_time"].asDouble(), 0.002);
  EXPECT_GT(result.summary["steps"].asUInt64(), 0u);
  EXPECT_EQ(result.summary["stability"]["mass_balance_error"].asDouble(), 0.0);
}

// An analysis without plots of its own gets analysis.png: its columns against time, the exact
// solution in its column's panel.
TEST(RunOutput, AnalysisColumnsArePlotted) {
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_analysis_plot";
  std::filesystem::remove_all(dir);
  const Scene scene = parse_scene(std::string(find_builtin_scene("poiseuille")->yaml), "poiseuille",
                                  {"end_time=0.02", "output_interval=0.01", "vtk=off"});
  const RunResult result = run_scene(scene, {dir, true, false, nullptr});
  ASSERT_TRUE(result.stable) << result.diagnosis;
  std::ifstream gp(dir / "analysis.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("(column('centre_velocity_exact')) with lines lw 1.5 title 'exact'"), std::string::npos) << script;
  EXPECT_EQ(script.find("set title 'centre_velocity_exact'"), std::string::npos);  // no panel of its own
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "analysis.png"));
    EXPECT_EQ(result.summary["analysis_plot"].asString(), "analysis.png");
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, BuiltinSceneSmoke, ::testing::ValuesIn([] {
                           std::vector<std::string> names;
                           for (const BuiltinScene& s : builtin_scenes()) names.emplace_back(s.name);
                           return names;
                         }()),
                         [](const auto& p) { return p.param; });

// With probe_interval the probes sample between the output times, and only they: a row of
// probes.csv at every probe time, the diagnostics and frames at their own interval.
TEST(RunOutput, ProbesSampleAtTheirOwnInterval) {
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_probe_interval";
  std::filesystem::remove_all(dir);
  const Scene scene = parse_scene(std::string(find_builtin_scene("dam_break")->yaml), "dam_break",
                                  {"resolution=10", "end_time=0.02", "output_interval=0.01", "probe_interval=0.002"});
  const RunResult result = run_scene(scene, {dir, true, false, nullptr});
  ASSERT_TRUE(result.stable) << result.diagnosis;
  const auto rows = [&](const char* file) {
    std::ifstream in(dir / file);
    std::vector<double> times;
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) times.push_back(std::stod(line.substr(0, line.find(','))));
    return times;
  };
  const std::vector<double> probes = rows("probes.csv"), table = rows("diagnostics.csv");
  ASSERT_EQ(probes.size(), 11u);
  for (std::size_t k = 0; k < probes.size(); ++k) EXPECT_NEAR(probes[k], 0.002 * static_cast<double>(k), 1e-12);
  EXPECT_EQ(table.size(), 3u);
  EXPECT_THROW(parse_scene(std::string(find_builtin_scene("dam_break")->yaml), "dam_break", {"probe_interval=0.02"}),
               SceneError);  // finer than the output interval only
  std::filesystem::remove_all(dir);
}

// The files a user looks at, written by a short dam break, and `sph compare` reading them back.
TEST(RunOutput, WritesSeriesTableSummaryPicturesAndComparison) {
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_smoke_output";
  std::filesystem::remove_all(dir);
  const Scene scene = parse_scene(std::string(find_builtin_scene("dam_break")->yaml), "dam_break",
                                  {"resolution=10", "end_time=0.02", "pictures=[0.01, 0.02]"});
  const RunResult result = run_scene(scene, {dir, true, false, nullptr});
  ASSERT_TRUE(result.stable) << result.diagnosis;
  for (const char* file : {"particles.pvd", "particles_000000.vtp", "particles_000002.vtp", "diagnostics.csv",
                           "summary.json", "pressure_t0.010.png", "pressure_t0.020.png", "pictures.png",
                           "dam_break_validation.csv", "martin_moyce_front.csv"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / file)) << file;
  std::ifstream csv(dir / "diagnostics.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* column : {"t", "steps", "dt", "fluid_particles", "front_x", "column_height", "mass", "kinetic_energy",
                             "potential_energy", "max_density_error", "min_pair_distance_over_dp", "wall_penetrations"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  // The conservation and stability plot, drawn when gnuplot is installed (scripts/install-deps.sh).
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "diagnostics.gp"));
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "diagnostics.png"));
    EXPECT_EQ(result.summary["diagnostics_plot"].asString(), "diagnostics.png");
  }
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {  // the analysis' own comparison, with the run
    for (const char* plot : {"front.png", "height.png"}) EXPECT_TRUE(std::filesystem::is_regular_file(dir / plot)) << plot;
  }
  EXPECT_FALSE(result.summary.isMember("movie"));  // off unless asked for
  // Where the time went: the step's parts and the output, shares of the wall time.
  const Json::Value& shares = result.summary["time_shares"];
  double total = 0.0;
  for (const std::string& part : shares.getMemberNames()) total += shares[part].asDouble();
  EXPECT_NEAR(total, 1.0, 0.02) << shares.toStyledString();  // "other" is the rest, so they add up unless timed twice
  for (const char* part : {"neighbours", "pair_state", "density", "forces", "integrate", "time_step", "shift", "output"})
    EXPECT_GT(shares[part].asDouble(), 0.0) << part;
  EXPECT_FALSE(shares.isMember("pilot_density"));  // a part the scene does not run is not listed
  const std::string table = comparison_table({dir, dir});
  EXPECT_NE(table.find("| sph2d_smoke_output | wendland | verlet | 200 | yes |"), std::string::npos) << table;
  compose_pictures({dir, dir}, "pressure_t0.020.png", dir / "both.png");
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "both.png"));
  std::filesystem::remove_all(dir);
}

// The movie has a frame at every output time; several fields make one picture; a field the store
// does not have is refused before the run starts.
TEST(RunOutput, MovieFramesAndPicturesOfSeveralFields) {
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_movie_output";
  std::filesystem::remove_all(dir);
  const std::string yaml(find_builtin_scene("dam_break")->yaml);
  const Scene scene = parse_scene(yaml, "dam_break", {"resolution=10", "end_time=0.03", "vtk=off", "movie=on",
                                                      "pictures=[0.02]", "picture_field=[pressure, speed]"});
  const RunResult result = run_scene(scene, {dir, true, false, nullptr});
  ASSERT_TRUE(result.stable) << result.diagnosis;
  EXPECT_EQ(result.summary["movie"]["frames"].asUInt64(), 4u);  // t = 0, 0.01, 0.02, 0.03
  EXPECT_EQ(io::gif_frame_count(dir / "movie.gif"), 4u);
  const Json::Value& picture = result.summary["pictures"][0];
  EXPECT_EQ(picture["file"].asString(), "pressure-speed_t0.020.png");
  const io::RgbImage both = io::read_png(dir / picture["file"].asString());
  EXPECT_EQ(both.width, 900 + 16 + 900);
  for (const char* field : {"pressure", "speed"}) {
    const Json::Value& range = picture["fields"][field];
    EXPECT_LT(range["colour_min"].asDouble(), range["colour_max"].asDouble()) << field;
    EXPECT_NEAR(range["below_range"].asDouble() + range["above_range"].asDouble(), 0.02, 0.01) << field;
  }
  const Scene bad = parse_scene(yaml, "dam_break", {"resolution=10", "picture_field=vorticity"});
  try {
    run_scene(bad, {dir / "bad", true, false, nullptr});
    ADD_FAILURE() << "a field the store does not have was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("'picture_field': no field 'vorticity'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));  // refused before anything is written
  std::filesystem::remove_all(dir);
}

// However many picture times a scene asks for, the sheet shows at most 12 (4 rows of 3,
// the first and the last among them), and its memory is in the estimate `sph check` prints.
TEST(RunOutput, PictureSheetIsBoundedAndEstimated) {
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_picture_sheet";
  std::filesystem::remove_all(dir);
  std::string times = "pictures=[0.01";
  for (int k = 2; k <= 20; ++k) times += ", " + std::to_string(0.01 * k);
  const std::string yaml(find_builtin_scene("dam_break")->yaml);
  const Scene scene = parse_scene(yaml, "dam_break", {"resolution=6", "vtk=off", "end_time=0.2", times + "]"});
  const RunResult result = run_scene(scene, {dir, true, false, nullptr});
  ASSERT_EQ(result.summary["pictures"].size(), 20u);
  const io::RgbImage one = io::read_png(dir / result.summary["pictures"][0]["file"].asString());
  const io::RgbImage sheet = io::read_png(dir / "pictures.png");
  EXPECT_LT(sheet.height, 5 * one.height);  // 4 rows, not 7
  EXPECT_LT(sheet.width, 4 * one.width);
  EXPECT_EQ(sheet_pictures(20), (std::vector<unsigned>{0, 1, 3, 5, 6, 8, 10, 12, 13, 15, 17, 19}));
  const RunEstimate twenty = estimate_run(scene);
  EXPECT_GT(twenty.picture_bytes, 3.0 * 12 * one.width * one.height * 3);  // pictures, sheet and its PNG
  EXPECT_EQ(estimate_run(parse_scene(yaml, "dam_break", {"resolution=6", "end_time=1", times + ", 0.5, 0.9]"})).picture_bytes,
            twenty.picture_bytes);
  std::filesystem::remove_all(dir);
}

// An interrupted run keeps its plots, its movie and its summary.
TEST(RunOutput, InterruptedRunWritesItsPlotsAndMovie) {
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_interrupted_output";
  std::filesystem::remove_all(dir);
  const Scene scene = parse_scene(std::string(find_builtin_scene("dam_break")->yaml), "dam_break",
                                  {"resolution=10", "vtk=off", "movie=on"});
  const std::atomic<bool> stop{true};  // as a signal handler leaves it: stops before the first step
  const RunResult result = run_scene(scene, {dir, true, false, &stop});
  EXPECT_TRUE(result.interrupted);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "summary.json"));
  EXPECT_EQ(io::gif_frame_count(dir / "movie.gif"), 1u);
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    for (const char* plot : {"diagnostics.png", "probes.png"}) EXPECT_TRUE(std::filesystem::is_regular_file(dir / plot)) << plot;
  }
  std::filesystem::remove_all(dir);
}

// scene_as_run.yaml, the scene with its overrides and defaults written in, reproduces the run
// bitwise: the same diagnostics.csv, byte for byte.
TEST(RunOutput, SceneAsRunReproducesTheRun) {
  for (const auto& [name, sets] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"dam_break", {"resolution=10", "end_time=0.03", "vtk=off", "kernel=cubic"}},
           {"tank_drain", {"resolution=80", "end_time=0.02", "vtk=off", "shifting=on"}}}) {
    const auto dir = std::filesystem::temp_directory_path() / ("sph2d_as_run_" + name);
    std::filesystem::remove_all(dir);
    run_scene(parse_scene(std::string(find_builtin_scene(name)->yaml), name, sets), {dir / "first", true, false, nullptr});
    auto read = [](const std::filesystem::path& file) {
      std::ifstream in(file, std::ios::binary);
      return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    const std::string as_run = read(dir / "first" / "scene_as_run.yaml");
    ASSERT_NE(as_run.find("smoothing_length:"), std::string::npos) << as_run;  // a default, written in
    run_scene(parse_scene(as_run, "scene_as_run.yaml"), {dir / "again", true, false, nullptr});
    const std::string first = read(dir / "first" / "diagnostics.csv"), again = read(dir / "again" / "diagnostics.csv");
    EXPECT_GT(first.size(), 500u);
    EXPECT_EQ(first, again) << name;
    const std::string twice = read(dir / "again" / "scene_as_run.yaml");
    EXPECT_EQ(twice.substr(twice.find('\n')), as_run.substr(as_run.find('\n')));  // a fixed point (below its comment)
    std::filesystem::remove_all(dir);
  }
}

// The estimate that refuses a run too big for the machine before a particle is made: close to
// the built counts, and naming the key behind the size.
TEST(RunEstimate, CountsAndRefusals) {
  const std::string yaml(find_builtin_scene("dam_break")->yaml);
  const Scene scene = parse_scene(yaml, "dam_break");
  const RunEstimate e = estimate_run(scene);
  BuiltScene built = build_scene(scene);
  EXPECT_NEAR(e.fluid_particles, static_cast<double>(built.particles.count(ParticleKind::fluid)), 1e-6);  // 3200 exactly
  EXPECT_NEAR(e.wall_particles / static_cast<double>(built.particles.count(ParticleKind::wall)), 1.0, 0.02);
  EXPECT_EQ(e.frames, 101);
  EXPECT_NEAR(e.neighbours, 21.2, 0.1);  // pi (2 x 1.3)^2: the Wendland kernel's reach
  RunEstimate huge = e;  // 2e8 particles, as --set resolution=1e4 asks for
  huge.fluid_particles *= 62500;
  huge.memory_bytes *= 62500;
  huge.memory_recomputed *= 62500;
  EXPECT_THROW(refuse_if_too_big(huge, 24e9, 1e12), SceneError);
  // Between the stored and the recomputed estimate, pair_data is what to change.
  EXPECT_LT(e.memory_recomputed - e.picture_bytes, 0.75 * (e.memory_bytes - e.picture_bytes));
  try {
    refuse_if_too_big(e, 0.5 * (e.memory_bytes + e.memory_recomputed), 1e12);
    ADD_FAILURE() << "a run that fits only recomputed was accepted";
  } catch (const SceneError& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind("'pair_data': the run would need about", 0), 0u) << what;
    EXPECT_NE(what.find("with pair_data: recompute and neighbour_skin: 0 it would need about"), std::string::npos) << what;
  }
  EXPECT_THROW(refuse_if_too_big(e, 24e9, 1e6), SceneError);  // 53 MB of output, 1 MB allowed
  EXPECT_NO_THROW(refuse_if_too_big(e, 24e9, 1e9));
  // The parser refuses it at once (before its checks fill the regions), naming the key and the
  // parameter behind it; so does every command that reads the scene. (2e10 particles: 14 TB.)
  try {
    parse_scene(yaml, "dam_break", {"resolution=1e5"});
    ADD_FAILURE() << "2e10 particles accepted";
  } catch (const SceneError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("'dp': the run would need about 1.91e+04 GB"), std::string::npos) << what;
    EXPECT_NE(what.find("resolution = 1e5 = 100000 (--set)"), std::string::npos) << what;
  }
}

// The hand-written example of docs/guide/scenes.md, read from its file as `sph run` reads it.
TEST(HandWrittenScene, DocsExampleRuns) {
  std::ifstream file(SPH_SOURCE_DIR "/docs/examples/baffle.yaml");
  ASSERT_TRUE(file) << "docs/examples/baffle.yaml";
  const std::string yaml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const Scene scene = parse_scene(yaml, "baffle.yaml", {"end_time=0.005"});
  const RunResult result = run_scene(scene, {"", false, false, nullptr});
  EXPECT_TRUE(result.stable) << result.diagnosis;
  EXPECT_EQ(result.summary["fluid_particles"].asUInt64(), 30u * 40u);  // 0.15 x 0.2 at dp = 0.005
  EXPECT_EQ(result.summary["stability"]["mass_balance_error"].asDouble(), 0.0);
}

}  // namespace
}  // namespace sph
