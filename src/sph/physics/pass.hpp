#pragma once
// A pass is one step of the force evaluation (density, pressure, rates, forces...). The solver
// holds an ordered list of them built once from the scene; a disabled option is simply not in the
// list. Options a pass depends on are template parameters, bound when it is made.

#include <string_view>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/own_particles.hpp"
#include "sph/particles/particle_store.hpp"
#include "sph/physics/pair_traversal.hpp"

namespace sph {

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
