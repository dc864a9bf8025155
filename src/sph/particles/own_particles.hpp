#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "sph/particles/particle_store.hpp"

namespace sph {

// Which of a store's particles are the solver's own: in a run over processes the first `count`
// (the rest are copies of other processes' particles, a halo), and what the solver asks of the
// other processes. What reduces over every particle (AKDE's mean, an outflow layer's fill, the
// time bins' costs) reads only these and sums; what changes the particle set (outlets, inlets)
// changes only these, and new ids are agreed over the processes. Without processes every hook is
// empty and each call is the serial one.
struct OwnParticles {
  std::size_t count = std::numeric_limits<std::size_t>::max();  // every particle
  std::function<void(std::span<double>)> sum;                   // each value summed over the processes, in place
  std::function<double(double)> max;                            // the largest over the processes
  std::function<std::vector<std::uint64_t>(std::span<const std::uint64_t>)> concatenate;  // in process order
  // The halo's entries of a per-particle value set to their owners' (a sweep's time bins).
  std::function<void(std::vector<std::uint8_t>&)> share;
  // Between the sub-steps of time bins: the halo's copies take their owners' every field, or the
  // halo is chosen again (and `count` set) where the own particles moved too far; true then (the
  // store renumbered).
  std::function<bool(ParticleStore&, std::size_t&)> refresh;

  std::size_t of(std::size_t n) const { return std::min(count, n); }
  double total(double value) const {
    if (sum) sum(std::span(&value, 1));
    return value;
  }
  void total(std::span<double> values) const {
    if (sum) sum(values);
  }
  double largest(double value) const { return max ? max(value) : value; }
  std::vector<std::uint64_t> every(std::span<const std::uint64_t> values) const {
    return concatenate ? concatenate(values) : std::vector<std::uint64_t>(values.begin(), values.end());
  }
  void share_with_halo(std::vector<std::uint8_t>& values) const {
    if (share) share(values);
  }
};

}  // namespace sph
