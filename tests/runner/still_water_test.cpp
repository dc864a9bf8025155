// Water at rest with a refined zone stays at rest: the hydrostatic scene with the default's
// methods (Wendland, delta-SPH, shifting) to t = 2 s, refined inside the water and on the floor,
// against the same tank unrefined. The targets: the largest speed at most twice the unrefined
// run's, the pressure error at most 1.5 times. With h jumping at the zone's edge
// (transition: 0) they fail many times over.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sph/runner/run.hpp"
#include "sph/scene/builtin_scenes.hpp"

namespace sph {
namespace {

struct StillWater {
  double peak_speed, pressure_error_at_end, largest_pressure_error, late_pressure_error;  // the last: over the second half
};

StillWater at_rest(const std::vector<std::string>& refinement, Json::Value* summary = nullptr) {
  std::vector<std::string> sets = {"resolution=12", "end_time=2", "kernel=wendland", "density_diffusion=on", "shifting=on"};
  sets.insert(sets.end(), refinement.begin(), refinement.end());
  const Scene scene = parse_scene(std::string(find_builtin_scene("hydrostatic")->yaml), "hydrostatic", sets);
  const RunResult r = run_scene(scene, {std::filesystem::path(), false, false, nullptr});
  EXPECT_TRUE(r.diagnosis.empty()) << r.diagnosis;
  if (summary) *summary = r.summary;
  const Json::Value& v = r.summary["validation"];
  return {v["max_speed_over_sqrt_gH"]["max_over_time"].asDouble(), v["pressure_error_l2"]["final"].asDouble(),
          v["pressure_error_l2"]["max_over_time"].asDouble(), v["pressure_error_l2"]["mean_over_second_half"].asDouble()};
}

TEST(StillWater, ARefinedZoneKeepsTheTankAtRest) {
  const StillWater unrefined = at_rest({});
  ASSERT_GT(unrefined.peak_speed, 0.0);
  for (const std::string zone : {"[{rectangle: [0.05, 0.1, 0.15, 0.2]}]", "[{rectangle: [0, 0, 0.2, 0.1]}]"}) {
    const StillWater refined = at_rest({"refinement.zones=" + zone});
    EXPECT_LE(refined.peak_speed, 2.0 * unrefined.peak_speed) << zone;
    EXPECT_LE(refined.pressure_error_at_end, 1.5 * unrefined.pressure_error_at_end) << zone;
    EXPECT_LE(refined.largest_pressure_error, 1.5 * unrefined.largest_pressure_error) << zone;
  }
  const StillWater jump = at_rest({"refinement.zones=[{rectangle: [0.05, 0.1, 0.15, 0.2]}]", "refinement.transition=0"});
  EXPECT_GT(jump.peak_speed, 5.0 * unrefined.peak_speed);
  EXPECT_GT(jump.pressure_error_at_end, 5.0 * unrefined.pressure_error_at_end);
}

// Time bins on a floor zone whose band (4 spacings) reaches the fine h, so that the fine particles
// take half the coarse ones' step: the tank stays as still as the same run without bins, within
// 1.1 times its peak speed, its largest pressure error and its mean pressure error over the second
// second (the target is no worse; measured at resolution 12 1.09, 1.00 and 1.00 times under
// leapfrog, 0.91, 0.99 and 1.07 under Verlet). The error's last sample swings between 0.024 and
// 0.029 from one output to the next: not compared.
class StillWaterInBins : public ::testing::TestWithParam<std::string> {};

INSTANTIATE_TEST_SUITE_P(BothSchemes, StillWaterInBins, ::testing::Values("leapfrog", "verlet"),
                         [](const auto& p) { return p.param; });

TEST_P(StillWaterInBins, TimeBinsKeepARefinedTankAtRest) {
  const std::vector<std::string> zone = {"refinement.zones=[{rectangle: [0, 0, 0.2, 0.1]}]", "refinement.transition=4",
                                         "integrator=" + GetParam()};
  std::vector<std::string> binned = zone;
  binned.push_back("time_bins=on");
  const StillWater without = at_rest(zone);
  Json::Value summary;
  const StillWater with = at_rest(binned, &summary);
  EXPECT_GT(summary["time_bins"]["sub_steps"].asUInt64(), summary["steps"].asUInt64()) << "two bins or more were used";
  EXPECT_LE(with.peak_speed, 1.1 * without.peak_speed);
  EXPECT_LE(with.largest_pressure_error, 1.1 * without.largest_pressure_error);
  EXPECT_LE(with.late_pressure_error, 1.1 * without.late_pressure_error);
}

}  // namespace
}  // namespace sph
