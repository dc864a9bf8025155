// The dam-break measures and the comparison with Martin & Moyce (1952).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sph/diagnostics/dam_break.hpp"
#include "sph/particles/particle_store.hpp"

namespace sph {
namespace {

constexpr double dp = 0.01;
const DamBreakGeometry geometry{0.1, 0.2, 0.0, 0.0, 0.4};

// A block of fluid particles nx x ny on the lattice dp, its first column `gap` from the back wall.
ParticleStore block(int nx, int ny, double gap) {
  ParticleStore s;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) s.add(Particle{gap + i * dp, (j + 0.5) * dp, 0, 0, 1000, 0, 0.1, 0.013});
  s.add(Particle{-0.5 * dp, 0.5, 0, 0, 1000, 0, 0.1, 0.013, ParticleKind::wall});  // walls do not count
  return s;
}

TEST(DamBreakMeasure, FrontAndHeightAreTheFluidsEdges) {
  const DamBreakState d = measure_dam_break(block(10, 20, 0.5 * dp), geometry, dp);
  EXPECT_NEAR(d.front_x, 0.1, 1e-12);
  EXPECT_NEAR(d.column_height, 0.2, 1e-12);
}

// Dynamic boundary particles hold the fluid 1-2 dp off the wall: the height is still the first
// column's; neither a splash further out nor one low particle nearer the wall changes it.
TEST(DamBreakMeasure, HeightFollowsTheFirstColumnAcrossAWallGap) {
  ParticleStore s = block(10, 20, 2.5 * dp);
  s.add(Particle{12.5 * dp, 0.35, 0, 0, 1000, 0, 0.1, 0.013});
  s.add(Particle{1.0 * dp, 0.5 * dp, 0, 0, 1000, 0, 0.1, 0.013});
  EXPECT_NEAR(measure_dam_break(s, geometry, dp).column_height, 0.2, 1e-12);
}

std::vector<ExperimentPoint> as_vector(std::span<const ExperimentPoint> points) { return {points.begin(), points.end()}; }

TEST(DamBreakComparison, TheExperimentAgainstItselfAndAgainstAnOffset) {
  std::vector<double> T, Z, Z_offset;
  for (const ExperimentPoint& e : martin_moyce_front()) {
    T.push_back(e.time);
    Z.push_back(e.value);
    Z_offset.push_back(e.value + 0.1);
  }
  const auto n = martin_moyce_front().size();
  const Comparison same = compare(T, Z, martin_moyce_front());
  EXPECT_EQ(same.points, n);
  EXPECT_NEAR(same.rms, 0.0, 1e-12);
  const Comparison offset = compare(T, Z_offset, martin_moyce_front());
  EXPECT_NEAR(offset.rms, 0.1, 1e-12);
  EXPECT_NEAR(offset.max, 0.1, 1e-12);
  // Points past the end of the tank (Z > 3) are left out.
  const Comparison short_tank = compare(T, Z, martin_moyce_front(), 0.0, 3.0);
  EXPECT_LT(short_tank.points, n);
  EXPECT_GT(short_tank.points, 0u);
}

// A simulation released 0.3 later than the experiment: best_delay finds the shift back.
TEST(DamBreakComparison, BestDelayRecoversAKnownShift) {
  const auto experiment = as_vector(martin_moyce_front());
  std::vector<double> T, Z;
  for (double t = 0.0; t <= 3.6; t += 0.01) {
    T.push_back(t);
    // The experiment's curve, interpolated, reached 0.3 earlier in the simulation.
    const double te = t + 0.3;
    double z = experiment.front().value;
    for (std::size_t k = 1; k < experiment.size(); ++k)
      if (te <= experiment[k].time) {
        const double w = (te - experiment[k - 1].time) / (experiment[k].time - experiment[k - 1].time);
        z = (1 - w) * experiment[k - 1].value + w * experiment[k].value;
        break;
      } else {
        z = experiment[k].value;
      }
    Z.push_back(std::max(z, 1.0));
  }
  EXPECT_GT(compare(T, Z, martin_moyce_front()).rms, 0.1);
  const Comparison best = best_delay(T, Z, martin_moyce_front(), 0.5);
  EXPECT_NEAR(best.delay, 0.3, 0.0051);
  EXPECT_LT(best.rms, 0.01);
}

// The reflected wave: the column height stays comparable for tank_length / sqrt(g * 2L) after the
// front reaches the far wall (0.4 / sqrt(9.81 * 0.2) = 0.2856 s).
TEST(DamBreakComparison, HeightWindowEndsWhenTheReflectionCanBeBack) {
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3}, far{0.1, 0.3, 0.385, 0.39}, near{0.1, 0.2, 0.3, 0.35};
  EXPECT_NEAR(back_wall_undisturbed_until(t, far, geometry, dp, 9.81), 0.2 + 0.4 / std::sqrt(9.81 * 0.2), 1e-12);
  EXPECT_EQ(back_wall_undisturbed_until(t, near, geometry, dp, 9.81), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace sph
