// Monaghan's (1994) elliptical drop: the ODE of its semi-axes, and a coarse run against it.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/diagnostics/analytic_solutions.hpp"
#include "sph/runner/run.hpp"
#include "sph/scene/builtin_scenes.hpp"
#include "sph/scene/scene.hpp"

namespace sph {
namespace {

// The drop is free and incompressible: its kinetic energy, rho f^2 (a^2 + b^2) pi a b / 4, is
// kept, so f^2 (a^2 + b^2) stays 2 A0^2 (f = a'/a by central differences); a b stays R^2.
TEST(EllipticalDrop, KeepsItsKineticEnergyAndArea) {
  const EllipticalDrop drop{100.0};
  const double dt = 1e-6;
  for (const double t : {0.001, 0.004, 0.0076, 0.02}) {
    const auto [a, b] = drop.semi_axes(t);
    const double f = (drop.semi_axes(t + dt)[0] - drop.semi_axes(t - dt)[0]) / (2.0 * dt) / a;
    EXPECT_NEAR(f * f * (a * a + b * b) / (2.0 * 100.0 * 100.0), 1.0, 1e-8) << "t = " << t;
    EXPECT_NEAR(a * b, 1.0, 1e-12);
  }
  // Monaghan's end time: the major semi-axis 1.9445 R (an RK4 integration in steps of 1e-7 s).
  EXPECT_NEAR(drop.semi_axes(0.0076)[1], 1.944517190716, 1e-9);
}

// At 10 particles across the radius (316), the paper's configuration: the major semi-axis within
// 0.5 % of the ODE's at t = 0.0076 s (measured: 0.17 %), the minor within 2 % (1.3 %); c0 = 14 A0 R
// alone keeps about 0.5 % of compressibility in the minor one.
TEST(EllipticalDrop, ACoarseDropFollowsTheOde) {
  const Scene scene = parse_scene(std::string(find_builtin_scene("elliptical_drop")->yaml), "elliptical_drop", {"resolution=10"});
  const RunResult result = run_scene(scene, {"", false, false, nullptr});
  const Json::Value& v = result.summary["validation"];
  EXPECT_DOUBLE_EQ(v["semi_major_axis_error"]["final_time"].asDouble(), 0.0076);
  EXPECT_LT(std::abs(v["semi_major_axis_error"]["final"].asDouble()), 0.005);
  EXPECT_LT(std::abs(v["semi_minor_axis_error"]["final"].asDouble()), 0.02);
}

}  // namespace
}  // namespace sph
