#include "sph/diagnostics/dam_break.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sph {

namespace {

// Martin & Moyce (1952) Table 2 (n^2 = 2, a = 2.25 in), as in ../shared/validation/
// mm1952_n2eq2_front_table2.csv (read from TormodLandet/Ocellaris scripts/plot_dam_break.py at
// 44fd559f). The (0, 1) row is the initial condition, not a measurement, and is left out here.
constexpr std::array<ExperimentPoint, 15> front_table = {{
    {0.41, 1.11}, {0.84, 1.22}, {1.19, 1.44}, {1.43, 1.67}, {1.63, 1.89}, {1.83, 2.11}, {1.98, 2.33}, {2.2, 2.56},
    {2.32, 2.78}, {2.51, 3.0}, {2.65, 3.22}, {2.83, 3.44}, {2.98, 3.67}, {3.11, 3.89}, {3.33, 4.11},
}};

// Table 6, ../shared/validation/mm1952_n2eq2_height_table6.csv; time axis tau = t sqrt(g/a).
constexpr std::array<ExperimentPoint, 17> height_table = {{
    {0.56, 0.94}, {0.77, 0.89}, {0.93, 0.83}, {1.08, 0.78}, {1.28, 0.72}, {1.46, 0.67}, {1.66, 0.61}, {1.84, 0.56},
    {2.0, 0.5}, {2.21, 0.44}, {2.45, 0.39}, {2.7, 0.33}, {3.06, 0.28}, {3.44, 0.22}, {4.2, 0.17}, {5.25, 0.11},
    {7.4, 0.06},
}};

}  // namespace

std::span<const ExperimentPoint> martin_moyce_front() { return front_table; }
std::span<const ExperimentPoint> martin_moyce_height() { return height_table; }

DamBreakState measure_dam_break(const ParticleStore& s, const DamBreakGeometry& g, double dp) {
  DamBreakState state{0.0, 0.0};
  // The height in a band along the wall as wide as 0.1 L (at least 3 dp): the boundary particles'
  // pressure holds the fluid 1-2 dp off the wall, so a band of 1 dp empties; and a band anchored at
  // the fluid particle nearest the wall jumps down whenever one low particle comes closer. The
  // surface falls away from the wall, so the highest particle in the band is the one at the wall.
  const double band = std::max(0.1 * g.L, 3.0 * dp);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != ParticleKind::fluid) continue;
    const double x = s.x[i] - g.wall_x;
    state.front_x = std::max(state.front_x, x + 0.5 * dp);
    if (x < band) state.column_height = std::max(state.column_height, s.y[i] - g.floor_y + 0.5 * dp);
  }
  return state;
}

double back_wall_undisturbed_until(std::span<const double> times, std::span<const double> front_x,
                                   const DamBreakGeometry& g, double dp, double gravity) {
  for (std::size_t k = 0; k < times.size(); ++k)
    if (front_x[k] >= g.tank_length - 2.0 * dp)
      return times[k] + g.tank_length / std::sqrt(gravity * g.column_height);
  return std::numeric_limits<double>::infinity();
}

Comparison compare(std::span<const double> sim_time, std::span<const double> sim_value,
                   std::span<const ExperimentPoint> experiment, double delay, double max_value) {
  Comparison c;
  c.delay = delay;
  if (sim_time.size() < 2) return c;
  double sum2 = 0.0;
  for (const ExperimentPoint& e : experiment) {
    // Before the simulation starts the column stands still: a delay means a later release.
    const double t = std::max(e.time - delay, sim_time.front());
    if (t > sim_time.back() || e.value > max_value) continue;
    const auto upper = std::upper_bound(sim_time.begin(), sim_time.end(), t);
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(upper - sim_time.begin()), sim_time.size() - 1);
    const double t0 = sim_time[k - 1], t1 = sim_time[k];
    const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
    const double value = (1.0 - w) * sim_value[k - 1] + w * sim_value[k];
    const double diff = value - e.value;
    sum2 += diff * diff;
    c.max = std::max(c.max, std::abs(diff));
    ++c.points;
  }
  c.rms = c.points ? std::sqrt(sum2 / static_cast<double>(c.points)) : 0.0;
  return c;
}

Comparison best_delay(std::span<const double> sim_time, std::span<const double> sim_value,
                      std::span<const ExperimentPoint> experiment, double max_delay, double max_value) {
  Comparison best = compare(sim_time, sim_value, experiment, 0.0, max_value);
  for (int k = 1; k * 0.005 <= max_delay + 1e-12; ++k) {
    const Comparison c = compare(sim_time, sim_value, experiment, k * 0.005, max_value);
    if (c.rms < best.rms) best = c;
  }
  return best;
}

}  // namespace sph
