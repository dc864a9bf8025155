// Leapfrog (19) in time bins (the hierarchical kick-drift-kick of Gadget-2, Springel 2005, in the
// staggered form of time/leapfrog.cpp). A coarse step of dt is 2^depth sub-steps of delta; a
// particle in bin k has a step tau = dt / 2^k, and at each sub-step
//   the particles that start a step are kicked:   v^{n+1/2} = v^{n-1/2} + tau_bar a^n  (likewise rho, h),
//   tau_bar = (tau_previous + tau) / 2 as in (19);
//   every fluid particle drifts:                  x += delta v^{n+1/2};
//   those that started are shifted, over tau;
//   every particle is predicted at the sub-step's end from its own rates,
//     v = v^{n+1/2} + (t - t^n - tau / 2) a^n      (likewise rho, h),
//   which is leapfrog's own prediction for those whose step ends there, and for the others the
//   state their neighbours' sums see;
//   the particles whose step ends are searched and evaluated: their rates a^{n+1}, Drho^{n+1},
//   from the predicted state of all. The others' rates stay as their last evaluation left them.
// Every particle's steps end together at the coarse step's end, where the particle set may change
// and the search is of all; a particle whose new rates ask for a shorter step than its bin's is
// moved into a finer bin there and then (wake). The scheme is leapfrog (19) for each particle,
// second order, with its neighbours' state interpolated at first order in their step (the
// prediction) between their own evaluations. One bin is exactly leapfrog (19), stage for stage.
#include "sph/time/particle_updates.hpp"
#include "sph/time/scheme.hpp"

#include <array>
#include <cmath>

#include "sph/particles/parallel.hpp"

namespace sph {

void Scheme::leapfrog_in_bins(ParticleStore& s, double t, const BinChoice& bins, std::size_t step, StepServices& services,
                              StepProfile& profile) {
  using detail::floored_density;
  using detail::moves;
  using detail::smoothing_length_rate;
  using detail::start_half_steps;
  const bool density = options_.continuity, smoothing_length = options_.integrate_smoothing_length;
  const double floor = options_.wall_density_floor;
  const std::size_t sub_steps = std::size_t{1} << bins.depth;
  const double delta = std::ldexp(bins.dt, -bins.depth);
  const auto integrate = [&](auto&& f) { profile.time(StepProfile::integrate, f); };
  // A bin's step and its sub-steps less one (a power of two's mask), per bin rather than per particle.
  const std::array<double, most_time_bins> bin_step = bin_steps(bins);
  std::array<std::size_t, most_time_bins> bin_mask{};
  for (int k = 0; k <= bins.depth; ++k) bin_mask[static_cast<std::size_t>(k)] = (std::size_t{1} << (bins.depth - k)) - 1;
  integrate([&] {
    if (!started_) start_half_steps(s, smoothing_length);
    started_ = true;
  });
  for (std::size_t sub = 0; sub < sub_steps; ++sub) {
    const bool last = sub + 1 == sub_steps;
    // Over processes the halo takes its owners' state (their bins among it); a halo chosen again
    // renumbered the store, and the particles starting a step are listed again for the shift.
    const bool renumbered = sub > 0 && services.refresh_halo();
    integrate([&] {
      particle_step_.resize(s.size());
      ending_.resize(s.size());
      parallel_for_particles(s.size(), [&](std::size_t i) {
        particle_step_[i] = bin_step[s.bin[i]];
        ending_[i] = (sub & bin_mask[s.bin[i]]) == 0;
      });
    });
    if (renumbered && options_.shifting) services.search_listed(ending_);
    integrate([&] {
      parallel_for_particles(s.size(), [&](std::size_t i) {
        if (!ending_[i]) return;  // not starting a step
        const double tau = particle_step_[i], tau_bar = 0.5 * (s.dt_previous[i] + tau);
        s.dt_previous[i] = tau;
        if (density) {
          if (smoothing_length) s.h_half[i] += tau_bar * smoothing_length_rate(s, i);
          s.rho_half[i] = floored_density(s, i, s.rho_half[i] + tau_bar * s.drho_dt[i], floor);
        }
        if (!moves(s, i)) return;
        s.vx_half[i] += tau_bar * s.ax[i];
        s.vy_half[i] += tau_bar * s.ay[i];
      });
      parallel_for_particles(s.size(), [&](std::size_t i) {
        if (!moves(s, i)) return;
        s.x[i] += delta * s.vx_half[i];
        s.y[i] += delta * s.vy_half[i];
      });
      services.move_boundaries(t + static_cast<double>(sub) * delta, t + static_cast<double>(sub + 1) * delta);
    });
    if (options_.shifting) profile.time(StepProfile::shift, [&] { services.shift_each(particle_step_); });
    integrate([&] {
      parallel_for_particles(s.size(), [&](std::size_t i) {
        const std::size_t mask = bin_mask[s.bin[i]], into = (sub + 1) & mask;  // sub-steps into the particle's step
        ending_[i] = into == 0;
        const double ahead = static_cast<double>(into == 0 ? mask + 1 : into) * delta - 0.5 * particle_step_[i];
        if (density) {
          if (smoothing_length) s.h[i] = s.h_half[i] + ahead * smoothing_length_rate(s, i);
          s.rho[i] = floored_density(s, i, s.rho_half[i] + ahead * s.drho_dt[i], floor);
        }
        if (!moves(s, i)) return;
        s.vx[i] = s.vx_half[i] + ahead * s.ax[i];
        s.vy[i] = s.vy_half[i] + ahead * s.ay[i];
      });
    });
    if (last) {
      profile.time(StepProfile::change_particles, [&] { services.change_particles(); });
      services.search(false);
      const int filter = options_.density_filter_interval;
      if (filter > 0 && (step + 1) % static_cast<std::size_t>(filter) == 0)
        profile.time(StepProfile::density_filter, [&] { services.evaluate(PassGroup::density_filter); });
    } else {
      services.search_listed(ending_);
    }
    profile.time(StepProfile::density, [&] { services.evaluate(PassGroup::density); });
    profile.time(StepProfile::forces, [&] { services.evaluate(PassGroup::forces); });
    if (!last) profile.time(StepProfile::time_step, [&] { wake(s, bins, ending_, services); });
  }
}

// A particle whose step has just ended and whose new rates ask for a shorter one moves at once
// into the finest bin it needs (at most the coarse step's depth), as Saitoh & Makino (2009) wake
// a particle struck between the bins' settings; a finer bin's steps end wherever its old bin's
// do, so it stays in step. The neighbour rule waits for the next coarse step.
void Scheme::wake(ParticleStore& s, const BinChoice& bins, std::span<const std::uint8_t> ended, const StepServices& services) {
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (!ended[i] || s.bin[i] >= bins.depth) return;
    const double own = services.own_time_step(i);
    if (own >= particle_step_[i]) return;
    int k = s.bin[i];
    while (k < bins.depth && std::ldexp(bins.dt, -k) > own) ++k;
    s.bin[i] = static_cast<std::uint8_t>(k);
  });
}

}  // namespace sph
