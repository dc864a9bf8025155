// A small tank drained through a bottom slot by an outflow layer (docs/reports/tank_drain.md): the mass
// balance at every output time, and the outflow rate against rho0 V b.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "sph/runner/run.hpp"
#include "sph/scene/scene.hpp"

namespace sph {
namespace {

// 800 fluid particles, 5 cm of water over a 1 cm slot (4 spacings); V = 0.3 m/s, whose contracted
// jet (V / 0.61) needs 1.3 cm of head: what the surface can drive without tension.
const std::string small_drain = R"(name: small_drain
parameters: {W: 0.1, H: 0.05, hole: 0.01, V: 0.3, dp: 0.0025}
dp: dp
kernel: wendland
density_diffusion: on
shifting: on
c0: 10
viscosity: 1.0e-3
gravity: [0, -9.81]
end_time: 0.3
vtk: off
fluid:
  - rectangle: [0, 0, W, H]
walls:
  - segment: [[0, 0], [W/2 - hole/2, 0]]
  - segment: [[W/2 + hole/2, 0], [W, 0]]
  - segment: [[W, 0], [W, 2*H]]
  - segment: [[0, 2*H], [0, 0]]
outlets:
  - {name: drain, rectangle: [W/2 - hole/2, -3*dp, W/2 + hole/2, 0], velocity: [0, -V], ramp: 0.02}
analysis: {type: tank_drain, intake: [W/2 - hole/2, 0, W/2 + hole/2, 2*dp]}
)";

TEST(TankDrain, MassBalanceClosesAndTheOutflowIsRhoVb) {
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_small_drain";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const RunResult result = run_scene(parse_scene(small_drain, "small_drain.yaml"), {dir, true, false, nullptr});
  ASSERT_TRUE(result.stable) << result.diagnosis;

  // mass + drained_mass - initial mass, at every output time: round-off only (a few ulps of 5 kg).
  std::ifstream csv(dir / "diagnostics.csv");
  std::string line;
  std::getline(csv, line);
  std::size_t column = 0;
  for (std::stringstream header(line); std::getline(header, line, ',') && line != "mass_balance_error";) ++column;
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t k = 0; k <= column; ++k) std::getline(row, cell, ',');
    EXPECT_LE(std::abs(std::stod(cell)), 1e-14 * 5.0) << "row " << rows;
    ++rows;
  }
  EXPECT_EQ(rows, 31u);  // t = 0, 0.01, ..., 0.3
  EXPECT_GT(result.summary["drained_mass"].asDouble(), 0.5);  // about 0.85 kg per metre of depth by t = 0.3 s

  // After the ramp: rho0 V b = 3 kg/s per metre within the analysis' 5 % (measured: 0.969).
  const Json::Value& v = result.summary["validation"];
  EXPECT_NEAR(v["expected_rate"].asDouble(), 3.0, 1e-12);
  EXPECT_NEAR(v["outflow_rate_over_expected"].asDouble(), 1.0, 0.05);
  EXPECT_FALSE(v.isMember("starved_at"));  // the head drives the jet throughout
  EXPECT_TRUE(v["fed_outflow_rate_within_tolerance"].asBool());
  // The jet fills the layer as far as it contracts: Kirchhoff's 0.61 for a sharp-edged slot; a
  // slot 4 spacings wide gives it only roughly.
  EXPECT_NEAR(v["mean_layer_fill"].asDouble(), 0.61, 0.1);
  EXPECT_FALSE(v["broke_through"].asBool());  // 4.1 cm of water left over the slot
  std::filesystem::remove_all(dir);
}

// The stop after the breakthrough and the pictures counted from it, on an intake put where the
// gas is from the start (above the surface).
TEST(TankDrain, StopsAStatedTimeAfterTheBreakthroughWithItsPictures) {
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_small_drain_breakthrough";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Scene scene = parse_scene(small_drain, "small_drain.yaml",
                                  {"analysis.intake=[0.04, 0.045, 0.06, 0.06]", "analysis.after_breakthrough=0.02",
                                   "analysis.pictures_after_breakthrough=[0, 0.01]"});
  const RunResult result = run_scene(scene, {dir, true, false, nullptr});
  EXPECT_DOUBLE_EQ(result.summary["validation"]["breakthrough_time"].asDouble(), 0.0);
  EXPECT_NEAR(result.summary["sim_time"].asDouble(), 0.02, 1e-12);
  EXPECT_NE(result.ended_by.find("0.02 s after the gas broke through to the intake at t = 0 s"), std::string::npos)
      << result.ended_by;
  EXPECT_EQ(result.diagnosis, "");  // a run that has what it asks for has not failed
  const Json::Value& pictures = result.summary["pictures"];
  ASSERT_EQ(pictures.size(), 2u);
  EXPECT_DOUBLE_EQ(pictures[0]["time"].asDouble(), 0.0);
  EXPECT_NEAR(pictures[1]["time"].asDouble(), 0.01, 1e-12);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / pictures[1]["file"].asString()));
  std::filesystem::remove_all(dir);
}

// The same tank drained through an open boundary's outlet zone instead of the layer, its velocity
// prescribed (the pressure extrapolated): the analysis reads the zone, judges it by the fluid's
// pressure at its face, and the mass that left is the zone's to round-off.
TEST(TankDrain, AnOutletZoneIsReadByTheAnalysis) {
  const std::string zone = "open_boundaries=[{name: drain, outlet: [W/2 - hole/2, -4*dp, W/2 + hole/2, 0], flow: -y, "
                           "velocity: [0, '-V*min(t/0.02, 1)']}]";
  const RunResult result = run_scene(parse_scene(small_drain, "small_drain.yaml", {"outlets=[]", zone}), {"", false, false, nullptr});
  ASSERT_TRUE(result.stable) << result.diagnosis;
  const Json::Value& v = result.summary["validation"];
  // From 0.05 s, after the ramp: rho0 V b = 3 kg/s per metre, the trapezoidal mean of a constant.
  EXPECT_NEAR(v["expected_rate"].asDouble(), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(v["outflow_rate_from"].asDouble(), 0.05);
  // The buffers move at V whatever the fluid fills, so the zone carries at most rho0 V b; the fluid
  // follows it in part (measured 0.80 here, 4 spacings across the slot; the share rises with them,
  // docs/reports/tank_drain.md#the-drain-as-an-open-boundary).
  EXPECT_GT(v["outflow_rate_over_expected"].asDouble(), 0.7);
  EXPECT_LT(v["outflow_rate_over_expected"].asDouble(), 1.0);
  // 5 cm of head over a jet at 0.3 m/s: the pressure at the face stays well above zero (the
  // hydrostatic 490 Pa less the jet's rho0 V^2 / 2 = 45 Pa), so the drain never starves.
  EXPECT_FALSE(v.isMember("starved_at"));
  EXPECT_GT(v["mean_drain_pressure"].asDouble(), 200.0);
  EXPECT_FALSE(v.isMember("mean_layer_fill"));
  // What drained went out through the zone.
  EXPECT_GT(result.summary["drained_mass"].asDouble(), 0.5);
  EXPECT_DOUBLE_EQ(result.summary["openings"]["drain"]["mass_out"].asDouble(), result.summary["drained_mass"].asDouble());
}

// A pressure outlet prescribes no rate: the analysis gives the outflow and no share of one.
TEST(TankDrain, APressureOutletHasNoExpectedRate) {
  const std::string zone = "open_boundaries=[{name: drain, outlet: [W/2 - hole/2, -4*dp, W/2 + hole/2, 0], flow: -y, pressure: 0}]";
  const RunResult result = run_scene(parse_scene(small_drain, "small_drain.yaml", {"outlets=[]", zone, "end_time=0.1"}),
                                     {"", false, false, nullptr});
  ASSERT_TRUE(result.stable) << result.diagnosis;
  const Json::Value& v = result.summary["validation"];
  EXPECT_GT(v["outflow_rate"].asDouble(), 0.0);
  EXPECT_FALSE(v.isMember("expected_rate"));
  EXPECT_FALSE(v.isMember("outflow_rate_over_expected"));
  EXPECT_FALSE(v.isMember("fed_outflow_rate_within_tolerance"));
}

TEST(TankDrain, TheDrainIsNamedOrFound) {
  const auto refusal = [](const std::vector<std::string>& sets) {
    try {
      parse_scene(small_drain, "small_drain.yaml", sets);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal({"analysis.drain=sump"}).find("no outlet with a velocity and no open boundary's outlet is named 'sump'"),
            std::string::npos);
  EXPECT_NE(refusal({"outlets=[]"}).find("an outlet with a velocity or an open boundary's outlet"), std::string::npos);
  EXPECT_EQ(refusal({"analysis.drain=drain"}), "");
}

// docs/examples/tank_bare_drain.yaml, read from its file as `sph run` reads it.
TEST(TankDrain, BareDrainExampleRuns) {
  std::ifstream file(SPH_SOURCE_DIR "/docs/examples/tank_bare_drain.yaml");
  ASSERT_TRUE(file) << "docs/examples/tank_bare_drain.yaml";
  const std::string yaml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const Scene scene = parse_scene(yaml, "tank_bare_drain.yaml", {"resolution=60", "end_time=0.005"});
  const RunResult result = run_scene(scene, {"", false, false, nullptr});
  EXPECT_TRUE(result.stable) << result.diagnosis;
  EXPECT_EQ(result.summary["fluid_particles"].asUInt64(), 60u * 15u);  // 0.24 x 0.06 at dp = 4 mm
}

}  // namespace
}  // namespace sph
