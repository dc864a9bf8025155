#pragma once
// Dam-break measurements and their comparison with Martin & Moyce (1952), Phil. Trans. R. Soc. A
// 244, n^2 = 2: Table 2, surge front Z = x/a against T = t sqrt(2g/a); Table 6, residual column
// height H = eta/(2a) at the back wall against tau = t sqrt(g/a). Here a = L, the column width.

#include <cstddef>
#include <span>
#include <vector>

#include "sph/particles/particle_store.hpp"

namespace sph {

struct DamBreakGeometry {
  double L;              // column width
  double column_height;  // 2L for Martin & Moyce's n^2 = 2
  double wall_x;         // the wall behind the column
  double floor_y;
  double tank_length;    // from wall_x; the front cannot pass it
};

struct DamBreakState {
  double front_x;        // largest x of the fluid from the back wall (particle edge: centre + dp/2)
  double column_height;  // fluid height at the back wall (highest particle within max(0.1 L, 3 dp), edge: + dp/2)
};

DamBreakState measure_dam_break(const ParticleStore& store, const DamBreakGeometry& geometry, double dp);

struct ExperimentPoint {
  double time;   // dimensionless: T for the front, tau for the height
  double value;  // Z or H
};
// Martin & Moyce's channel was long: the wave never came back. In our tank it hits the far wall and
// returns; the back wall hears of it no sooner than a shallow-water wave at the fastest speed the
// flow allows, sqrt(g * column_height), can cross the tank. The time (in the simulation's seconds)
// until which the column height is comparable with the experiment: infinite while the front has not
// come within 2 dp of the far wall.
double back_wall_undisturbed_until(std::span<const double> times, std::span<const double> front_x,
                                   const DamBreakGeometry& geometry, double dp, double gravity);

std::span<const ExperimentPoint> martin_moyce_front();   // Table 2
std::span<const ExperimentPoint> martin_moyce_height();  // Table 6

// RMS and largest |simulation - experiment| over the experimental points inside the simulated
// time range, the simulation interpolated linearly in time.
struct Comparison {
  double rms = 0.0, max = 0.0;
  std::size_t points = 0;
  double delay = 0.0;  // the time shift (in the experiment's dimensionless time) this was taken at
};

// sim_time and sim_value: the simulated series in the experiment's dimensionless variables.
// `delay` shifts the simulation later: compares sim(T - delay) with experiment(T), the column at
// rest before the release. Points after the simulated range, or with a value above `max_value`
// (past the end of our tank), are left out.
Comparison compare(std::span<const double> sim_time, std::span<const double> sim_value,
                   std::span<const ExperimentPoint> experiment, double delay = 0.0,
                   double max_value = 1e300);

// The single delay in [0, max_delay] that minimises the RMS difference (scanned in steps of 0.005).
Comparison best_delay(std::span<const double> sim_time, std::span<const double> sim_value,
                      std::span<const ExperimentPoint> experiment, double max_delay, double max_value = 1e300);

}  // namespace sph
