// Open boundaries (boundary/open_boundaries.hpp): the extrapolation's consistency, the exchange
// of particles at each face, and the channel that runs on what its inlet feeds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sph/boundary/open_boundaries.hpp"
#include "sph/runner/run.hpp"
#include "sph/scene/builtin_scenes.hpp"

namespace sph {
namespace {

constexpr double dp = 0.01, h = 1.3 * dp, rho0 = 1000.0;

// Fluid on [0, 0.3] x [0, 0.2] and an inlet's zone [-4 dp, 0] x [0, 0.2] (flow +x) on one
// square lattice.
ParticleStore inlet_and_fluid() {
  std::vector<Particle> particles;
  for (int i = -4; i < 30; ++i)
    for (int j = 0; j < 20; ++j)
      particles.push_back(Particle{(i + 0.5) * dp, (j + 0.5) * dp, 0.0, 0.0, rho0, 0.0, rho0 * dp * dp, h,
                                   i < 0 ? ParticleKind::buffer : ParticleKind::fluid, 0});
  ParticleStore s;
  s.add(particles);
  return s;
}

OpeningOptions inlet(std::function<std::array<double, 2>(double, double, double)> velocity) {
  OpeningOptions o;
  o.name = "inlet";
  o.kind = OpeningKind::inlet;
  o.region = {-4 * dp, 0.0, 0.0, 0.2};
  o.flow = parse_flow_direction("+x");
  o.velocity = std::move(velocity);
  return o;
}

// The first-order corrected extrapolation reproduces a linear field exactly (to round-off) where
// the mirror point's support lies in the fluid: the density rho0 + 30 x + 20 y at each buffer
// particle away from the block's top and bottom, and its velocity where that is extrapolated.
TEST(OpenBoundaries, ExtrapolationIsExactForALinearField) {
  ParticleStore s = inlet_and_fluid();
  const auto linear = [](double x, double y) { return rho0 + 30.0 * x + 20.0 * y; };
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == ParticleKind::fluid) {
      s.rho[i] = linear(s.x[i], s.y[i]);
      s.vx[i] = 0.1 + 2.0 * s.x[i] - 1.0 * s.y[i];
    }
  OpeningOptions o = inlet(nullptr);
  o.pressure = nullptr;
  o.velocity = nullptr;  // both extrapolated
  OpenBoundaries openings({o}, WendlandC2{}, TaitEquationOfState{rho0, 10.0, 7.0, 0.0});
  openings.move(s, 0.0, 0.0);
  std::size_t checked = 0;
  const double reach = 2.0 * h;  // Wendland's support
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != ParticleKind::buffer || s.y[i] < reach || s.y[i] > 0.2 - reach) continue;
    EXPECT_NEAR(s.rho[i], linear(s.x[i], s.y[i]), 1e-9 * rho0) << "at (" << s.x[i] << ", " << s.y[i] << ")";
    EXPECT_NEAR(s.vx[i], 0.1 + 2.0 * s.x[i] - 1.0 * s.y[i], 1e-10);
    ++checked;
  }
  EXPECT_EQ(checked, 4u * 14u);  // 4 columns, the 14 rows 2h or more from the top and bottom
}

// A buffer particle that crosses the inlet's face becomes fluid with its mass counted, and leaves
// a copy one zone depth behind it with a new id: the zone keeps its particles on the lattice.
TEST(OpenBoundaries, InletRefillsItsZoneAndCountsWhatEnters) {
  ParticleStore s = inlet_and_fluid();
  const std::size_t n = s.size(), buffers = s.count(ParticleKind::buffer);
  OpenBoundaries openings({inlet([](double, double, double) { return std::array<double, 2>{0.5, 0.0}; })}, WendlandC2{},
                          TaitEquationOfState{rho0, 10.0, 7.0, 0.0});
  openings.move(s, 0.0, 0.0);  // the buffers take the prescribed velocity
  openings.move(s, 0.0, 0.01);  // 0.5 m/s for 0.01 s: half a spacing; the front column crosses x = 0
  OwnParticles every;
  EXPECT_TRUE(openings.exchange(s, every));
  EXPECT_EQ(s.size(), n + 20);
  EXPECT_EQ(s.count(ParticleKind::buffer), buffers);
  EXPECT_EQ(openings.flows()[0].particles_in, 20u);
  EXPECT_DOUBLE_EQ(openings.mass_in(), 20 * rho0 * dp * dp);
  for (std::size_t i = n; i < s.size(); ++i) {
    EXPECT_EQ(s.kind[i], ParticleKind::buffer);
    EXPECT_NEAR(s.x[i], -4.0 * dp, 1e-12);  // the crossed particle's place (x = 0), one zone depth back
    EXPECT_GE(s.id[i], n);
  }
}

// One process of several: its own particles are the lower half (rows below y = 0.1), the upper
// half a halo of copies. It changes only its own: the 10 own buffer particles of the front column
// become fluid, their refills go after the own particles and before the halo, the count of its
// own follows; the halo's crossing particles stay as they were (their owner changes them). The
// refills' ids are the next ids in the order of their sources' ids over every process (here the
// other process's sources are the halo's crossing particles), as a serial run numbers them.
TEST(OpenBoundaries, AProcessRefillsItsOwnParticlesBeforeItsHaloWithIdsAgreedOverTheProcesses) {
  ParticleStore s = inlet_and_fluid();
  std::vector<std::uint32_t> order;
  for (const bool lower : {true, false})
    for (std::uint32_t i = 0; i < s.size(); ++i)
      if ((s.y[i] < 0.1) == lower) order.push_back(i);
  s.reorder(order);
  const std::size_t n = s.size(), own_count = n / 2;
  std::vector<std::uint64_t> halo_ids(s.id.begin() + own_count, s.id.end()), others_sources;
  for (std::size_t i = own_count; i < n; ++i)
    if (s.kind[i] == ParticleKind::buffer && s.x[i] > -dp) others_sources.push_back(s.id[i]);
  ASSERT_EQ(others_sources.size(), 10u);
  OwnParticles own;
  own.count = own_count;
  own.concatenate = [&](std::span<const std::uint64_t> mine) {
    std::vector<std::uint64_t> all = others_sources;
    all.insert(all.end(), mine.begin(), mine.end());
    return all;
  };
  OpenBoundaries openings({inlet([](double, double, double) { return std::array<double, 2>{0.5, 0.0}; })}, WendlandC2{},
                          TaitEquationOfState{rho0, 10.0, 7.0, 0.0});
  openings.move(s, 0.0, 0.0);
  openings.move(s, 0.0, 0.01);
  const std::uint64_t next = s.next_id();
  EXPECT_TRUE(openings.exchange(s, own));
  EXPECT_EQ(s.size(), n + 10);
  EXPECT_EQ(own.count, own_count + 10);
  EXPECT_EQ(s.next_id(), next + 20);  // every process's refills numbered alike
  EXPECT_EQ(std::vector<std::uint64_t>(s.id.begin() + static_cast<std::ptrdiff_t>(own.count), s.id.end()), halo_ids);
  EXPECT_EQ(openings.flows()[0].particles_in, 10u);
  std::vector<std::uint64_t> all_sources = others_sources;
  for (std::size_t i = 0; i < own_count; ++i)
    if (s.kind[i] == ParticleKind::fluid && s.x[i] < 0.5 * dp) all_sources.push_back(s.id[i]);
  std::sort(all_sources.begin(), all_sources.end());
  ASSERT_EQ(all_sources.size(), 20u);
  for (std::size_t i = own_count; i < own.count; ++i) {
    EXPECT_EQ(s.kind[i], ParticleKind::buffer);
    EXPECT_LT(s.y[i], 0.1);
    EXPECT_NEAR(s.x[i], -4.0 * dp, 1e-12);
    // The source of a refill sits one zone depth ahead of it, in the same row.
    std::uint64_t source = 0;
    for (std::size_t j = 0; j < own_count; ++j)
      if (std::abs(s.x[j] - (s.x[i] + 4.0 * dp)) < 0.5 * dp && std::abs(s.y[j] - s.y[i]) < 0.5 * dp) source = s.id[j];
    const auto rank = std::lower_bound(all_sources.begin(), all_sources.end(), source) - all_sources.begin();
    EXPECT_EQ(s.id[i], next + static_cast<std::uint64_t>(rank));
  }
  for (std::size_t i = own.count; i < s.size(); ++i) {
    if (std::find(others_sources.begin(), others_sources.end(), s.id[i]) != others_sources.end()) {
      EXPECT_EQ(s.kind[i], ParticleKind::buffer) << "a halo particle was changed";
    }
  }
}

// The channel: an inlet at U (ramped), an outlet at zero pressure, 20 particles across, to
// t = 3 s (the fluid has passed 60 % of the channel). What enters is the inflow's integral
// rho0 H U (t - 0.2 (1 - exp(-t / 0.2))) to within one column of particles (the face is crossed a
// column at a time); the mass in, out and in the channel balance to round-off. From t = 1.5 s on
// (the start-up's sound waves have passed), the flow through the middle is rho0 U H within 5 % (a weakly compressible fluid whose density
// varies by 0.24 %, read by a kernel-wide probe), the pressure falls along the developed flow at
// Poiseuille's 12 mu U / H^2 within 20 % (the pressure probes' noise, a few 0.01 Pa in 0.18), and
// the centre-line velocity near the outlet is Poiseuille's 1.5 U within 2 % (20 particles across).
TEST(OpenBoundaries, ChannelRunsOnWhatItsInletFeedsIt) {
  const double T = 3.0;
  const auto dir = std::filesystem::temp_directory_path() / "sph2d_open_channel";
  std::filesystem::remove_all(dir);
  const Scene scene = parse_scene(std::string(find_builtin_scene("channel")->yaml), "channel",
                                  {"end_time=" + std::to_string(T), "output_interval=0.1", "vtk=off", "pictures=[]"});
  const RunResult r = run_scene(scene, {dir, true, false, nullptr});
  ASSERT_TRUE(r.diagnosis.empty()) << r.diagnosis;
  const double H = 0.01, U = 0.01, mu = 0.01, length = 0.05, column = rho0 * H * (H / 20);
  const Json::Value& in = r.summary["openings"]["inlet"];
  EXPECT_NEAR(in["mass_in"].asDouble(), rho0 * H * U * (T - 0.2 * (1.0 - std::exp(-T / 0.2))), column);
  EXPECT_NEAR(r.summary["stability"]["mass_balance_error"].asDouble(), 0.0, 1e-12);
  EXPECT_GT(r.summary["openings"]["outlet"]["mass_out"].asDouble(), 0.5 * in["mass_in"].asDouble());

  std::ifstream probes(dir / "probes.csv");
  std::string line;
  std::getline(probes, line);
  ASSERT_EQ(line, "t,flow_in,flow_middle,flow_out,p_in,p_middle,p_downstream,u_centre");
  double drop = 0.0, centre = 0.0;
  int rows = 0;
  while (std::getline(probes, line)) {
    std::vector<double> v;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    if (v[0] < 1.5 - 1e-9) continue;
    EXPECT_NEAR(v[2], rho0 * U * H, 0.05 * rho0 * U * H) << "at t = " << v[0];
    drop += v[5] - v[6];
    centre += v[7];
    ++rows;
  }
  ASSERT_EQ(rows, 16);
  const double poiseuille = 12.0 * mu * U / (H * H) * 0.3 * length;
  EXPECT_NEAR(drop / rows, poiseuille, 0.2 * poiseuille);
  EXPECT_NEAR(centre / rows, 1.5 * U, 0.02 * 1.5 * U);
  std::filesystem::remove_all(dir);
}

// The channel's openings with every stability method, the other integrator, the other wall model,
// summation density, splitting (a zone beside the outlet with merging, and near the outlet's
// zone, where daughters cross into it) and time bins over that refinement, under either
// integrator: each runs stable, what entered is the inflow's integral to within a column, and the
// mass balances to round-off.
class ChannelWith : public ::testing::TestWithParam<std::vector<std::string>> {};

TEST_P(ChannelWith, OpeningsKeepTheirBalance) {
  const double T = 0.5;
  std::vector<std::string> sets = {"resolution=10", "end_time=0.5", "output_interval=0.05", "vtk=off", "pictures=[]"};
  for (const std::string& s : GetParam()) sets.push_back(s);
  const Scene scene = parse_scene(std::string(find_builtin_scene("channel")->yaml), "channel", sets);
  const RunResult r = run_scene(scene, {"", false, false, nullptr});
  ASSERT_TRUE(r.diagnosis.empty()) << r.diagnosis;
  EXPECT_NEAR(r.summary["sim_time"].asDouble(), T, 1e-12);
  const double H = 0.01, U = 0.01, column = rho0 * H * (H / 10);
  EXPECT_NEAR(r.summary["openings"]["inlet"]["mass_in"].asDouble(), rho0 * H * U * (T - 0.2 * (1.0 - std::exp(-T / 0.2))), column);
  EXPECT_NEAR(r.summary["stability"]["mass_balance_error"].asDouble(), 0.0, 1e-12);
  EXPECT_GT(r.summary["openings"]["outlet"]["mass_out"].asDouble(), 0.0);
  if (r.summary.isMember("refinement")) {
    EXPECT_GT(r.summary["refinement"]["split_particles"].asUInt64(), 0u);
  }
  if (r.summary.isMember("time_bins")) {
    EXPECT_GT(r.summary["time_bins"]["sub_steps"].asUInt64(), r.summary["steps"].asUInt64()) << "two bins or more were used";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Openings, ChannelWith,
    ::testing::Values(std::vector<std::string>{"shifting=off"}, std::vector<std::string>{"artificial_pressure=on"},
                      std::vector<std::string>{"repulsion.beta=0.01"}, std::vector<std::string>{"smoothing_length=akde"},
                      std::vector<std::string>{"smoothing_length=density"}, std::vector<std::string>{"smoothing_length=mass"},
                      std::vector<std::string>{"smoothing_length=rate"}, std::vector<std::string>{"density_diffusion=on"},
                      std::vector<std::string>{"shepard_filter=on"}, std::vector<std::string>{"integrator=leapfrog"},
                      std::vector<std::string>{"wall_model=dynamic", "viscous_form=stress"},
                      std::vector<std::string>{"density=summation"},
                      std::vector<std::string>{"refinement.zones=[{rectangle: [0.03, 0, 0.045, 0.01]}]", "refinement.merge=on"},
                      std::vector<std::string>{"refinement.near=[{opening: outlet, distance: 0.002}]"},
                      std::vector<std::string>{"time_bins=on", "integrator=leapfrog",
                                               "refinement.near=[{opening: outlet, distance: 0.002}]", "refinement.transition=4"},
                      std::vector<std::string>{"time_bins=on", "refinement.near=[{opening: outlet, distance: 0.002}]",
                                               "refinement.transition=4"}));

}  // namespace
}  // namespace sph
