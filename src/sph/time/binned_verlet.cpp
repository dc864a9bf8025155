// Position Verlet (36) in time bins (time/verlet.cpp, each particle over its own step). A particle
// in bin k steps tau = dt / 2^k and is evaluated once a step, at its midpoint, an odd multiple of
// tau / 2. The coarse step is cut into 2^(depth+1) events of dt / 2^(depth+1): event e is the
// midpoint of exactly one bin, k = depth - (the trailing zero bits of e), and the end of the steps
// of every finer bin. Over the interval up to each event
//   every fluid particle drifts, x += v dt / 2^(depth+1): exact, since a particle's velocity
//   changes only at its own kick;
//   every density (and h by (26)) drifts with its last rate: after the particle's midpoint this is
//   (36)'s second half, rho^{n+1} = rho^{n+1/2} + tau/2 Drho(x^{n+1/2}, v^{n+1}); before it, the
//   prediction rho^n + (t - t^n) Drho that its neighbours' sums see;
// and at the event
//   the finer bins end their step: they move into a finer bin if their rates ask for a shorter
//   step (wake), and start the next from rho^n, h^n = their state;
//   the midpoint's bin is searched and evaluated as (36) does: Drho at rho^n, rho^{n+1/2} = rho^n +
//   tau/2 Drho, the forces, the kick v += tau a, the density rate of the kicked velocity; then it
//   is shifted over tau with the midpoint's pairs. (36) shifts with the same pairs after its second
//   drift: the same displacement, applied half a step earlier, which spares a search of every
//   step's end. (36) reads every particle's v^n and rho^n for the first density rate, v^n and
//   rho^{n+1/2} for the forces, v^{n+1} for the second density rate: so the other bins' particles
//   are read at the midpoint bin's step start, then (densities) at the event, then (velocities)
//   at its step's end, each velocity from its step's value (a velocity changes only at a kick, so
//   that value is of its step's start before its midpoint and of its end after) and its last
//   acceleration, each density from its last rate. Read at the event, a neighbour's velocity
//   would be off by up to half its step times its acceleration: first order.
// At the coarse step's last event every step ends: the particles are listed (the next step's bins
// and splitting's criteria read the lists), then the particle set changes and the density filter
// runs. A bin that holds no particle is not searched at its midpoints. Each particle steps (36),
// reading its neighbours' exact positions and their velocities and densities extrapolated
// linearly to the times (36) reads them at. One bin is the Verlet step itself.
#include <algorithm>
#include <bit>

#include "sph/particles/parallel.hpp"
#include "sph/time/particle_updates.hpp"
#include "sph/time/scheme.hpp"

namespace sph {

void Scheme::verlet_in_bins(ParticleStore& s, double t, const BinChoice& bins, std::size_t step, StepServices& services,
                            StepProfile& profile) {
  using detail::floored_density;
  using detail::moves;
  using detail::smoothing_length_rate;
  if (bins.depth == 0) return run(stages_, s, t, bins.dt, step, services, profile);
  const bool smoothing_length = options_.integrate_smoothing_length;
  const double floor = options_.wall_density_floor;
  const unsigned events = 2u << bins.depth;
  const double interval = std::ldexp(bins.dt, -(bins.depth + 1));
  const std::array<double, most_time_bins> bin_step = bin_steps(bins);
  const auto integrate = [&](auto&& f) { profile.time(StepProfile::integrate, f); };
  const auto start_steps = [&](std::span<const std::uint8_t> starting) {
    parallel_for_particles(s.size(), [&](std::size_t i) {
      if (!starting.empty() && !starting[i]) return;
      s.rho_start[i] = s.rho[i];
      if (smoothing_length) s.h_start[i] = s.h[i];
    });
  };
  integrate([&] { start_steps({}); });
  for (unsigned e = 1; e <= events; ++e) {
    const bool last = e == events;
    // Over processes the halo takes its owners' state; every list below is searched anew.
    if (e > 1) services.refresh_halo();
    const int midpoint = last ? -1 : bins.depth - std::countr_zero(e);  // the bin at its step's midpoint
    integrate([&] {
      parallel_for_particles(s.size(), [&](std::size_t i) {
        if (smoothing_length) s.h[i] += interval * smoothing_length_rate(s, i);
        s.rho[i] = floored_density(s, i, s.rho[i] + interval * s.drho_dt[i], floor);
        if (!moves(s, i)) return;
        s.x[i] += interval * s.vx[i];
        s.y[i] += interval * s.vy[i];
      });
      services.move_boundaries(t + (e - 1) * interval, t + e * interval);
      particle_step_.resize(s.size());
      ending_.resize(s.size());
      midpoint_.resize(s.size());
      anchor_.resize(s.size());
      parallel_for_particles(s.size(), [&](std::size_t i) {
        particle_step_[i] = bin_step[s.bin[i]];
        ending_[i] = s.bin[i] > midpoint;
        midpoint_[i] = s.bin[i] == midpoint;
        const unsigned period = 2u << (bins.depth - s.bin[i]), into = e & (period - 1);  // events: its step's, and into it
        anchor_[i] = (2 * into <= period ? -static_cast<double>(into) : static_cast<double>(period - into)) * interval;
      });
    });
    if (last) {
      services.list_neighbours();
      profile.time(StepProfile::change_particles, [&] { services.change_particles(); });
      const int filter = options_.density_filter_interval;
      if (filter > 0 && (step + 1) % static_cast<std::size_t>(filter) == 0) {
        services.search(false);
        profile.time(StepProfile::density_filter, [&] { services.evaluate(PassGroup::density_filter); });
      }
      return;
    }
    profile.time(StepProfile::time_step, [&] { wake(s, bins, ending_, services); });
    integrate([&] {
      start_steps(ending_);
      // The midpoint's bin is evaluated from its step's start, as (36) evaluates Drho at rho^n.
      parallel_for_particles(s.size(), [&](std::size_t i) {
        if (!midpoint_[i]) return;
        s.rho[i] = s.rho_start[i];
        if (smoothing_length) s.h[i] = s.h_start[i];
      });
    });
    if (std::none_of(midpoint_.begin(), midpoint_.end(), [](std::uint8_t m) { return m != 0; })) continue;  // an empty bin
    const double half = 0.5 * bin_step[static_cast<std::size_t>(midpoint)];
    // The others as the midpoint's passes read them, `ahead` of the event: a fluid particle's
    // velocity from its step's value (that of its start before its midpoint, of its end after)
    // and its acceleration, and (`densities`) every density from its rate.
    const auto others_at = [&](double ahead, bool densities) {
      parallel_for_particles(s.size(), [&](std::size_t i) {
        if (midpoint_[i]) return;
        if (densities) s.rho[i] = floored_density(s, i, held_[i][2] + ahead * s.drho_dt[i], floor);
        if (!moves(s, i)) return;
        s.vx[i] = held_[i][0] + (ahead - anchor_[i]) * s.ax[i];
        s.vy[i] = held_[i][1] + (ahead - anchor_[i]) * s.ay[i];
      });
    };
    integrate([&] {
      held_.resize(s.size());
      parallel_for_particles(s.size(), [&](std::size_t i) { held_[i] = {s.vx[i], s.vy[i], s.rho[i]}; });
      others_at(-half, true);
    });
    services.search_listed(midpoint_);
    profile.time(StepProfile::density, [&] { services.evaluate(PassGroup::density); });
    integrate([&] {
      parallel_for_particles(s.size(), [&](std::size_t i) {
        if (!midpoint_[i]) {
          s.rho[i] = held_[i][2];
          return;
        }
        if (smoothing_length) s.h[i] += half * smoothing_length_rate(s, i);
        s.rho[i] = floored_density(s, i, s.rho[i] + half * s.drho_dt[i], floor);
      });
    });
    profile.time(StepProfile::forces, [&] { services.evaluate(PassGroup::forces); });
    integrate([&] {
      parallel_for_particles(s.size(), [&](std::size_t i) {
        if (!midpoint_[i] || !moves(s, i)) return;
        s.vx[i] += 2.0 * half * s.ax[i];
        s.vy[i] += 2.0 * half * s.ay[i];
      });
      others_at(half, false);
    });
    profile.time(StepProfile::density_rate, [&] { services.evaluate(PassGroup::density_rate); });
    integrate([&] {
      parallel_for_particles(s.size(), [&](std::size_t i) {
        if (midpoint_[i]) return;
        s.vx[i] = held_[i][0];
        s.vy[i] = held_[i][1];
      });
    });
    if (options_.shifting) profile.time(StepProfile::shift, [&] { services.shift_each(particle_step_); });
  }
}

}  // namespace sph
