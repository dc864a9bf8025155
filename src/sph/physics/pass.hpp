#pragma once
// A pass is one step of the force evaluation (density, pressure, rates, forces...). The solver
// holds an ordered list of them built once from the scene; a disabled option is simply not in the
// list. Options a pass depends on are template parameters, bound when it is made.

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/particle_store.hpp"
#include "sph/physics/pair_traversal.hpp"

namespace sph {

// Which of a store's particles are the solver's own: in a run over processes the first `count`
// (the rest are copies of other processes' particles, a halo), `sum` adds a value over the
// processes and `concatenate` joins their lists in process order. What reduces over every
// particle (AKDE's mean, an outflow layer's fill) reads only these and sums; what changes the
// particle set (outlets, inlets) changes only these, and new ids are agreed over the processes.
struct OwnParticles {
  std::size_t count = std::numeric_limits<std::size_t>::max();  // every particle
  std::function<double(double)> sum;                            // none: one process
  std::function<std::vector<std::uint64_t>(std::span<const std::uint64_t>)> concatenate;
  std::size_t of(std::size_t n) const { return std::min(count, n); }
  double total(double value) const { return sum ? sum(value) : value; }
  std::vector<std::uint64_t> every(std::span<const std::uint64_t> values) const {
    return concatenate ? concatenate(values) : std::vector<std::uint64_t>(values.begin(), values.end());
  }
};

class Pass {
 public:
  virtual ~Pass() = default;
  virtual std::string_view name() const = 0;
  virtual void run(ParticleStore& store, const NeighbourList& neighbours) = 0;
  // The kernel columns the pass reads from its pairs; the search keeps what their union needs.
  virtual PairColumns columns() const { return {}; }
  // Whether it reads its neighbours' values (a pair pass), or only the particle's own.
  virtual bool reads_neighbours() const { return true; }
};

}  // namespace sph
