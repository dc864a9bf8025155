#pragma once
// What the pair terms of the momentum and density-rate passes have in common. A term is a small
// value type (SWIFT's iact functions, PySPH's equations are the models):
//   name                       for the pass list ("pressure", "continuity")
//   columns                    the kernel columns it reads from the pair (pair_traversal.hpp)
//   resize(n), prepare(s, i)   its per-particle factors, once per particle per evaluation
//   add(s, pair, sum)          a pure pair function: reads the pair and both particles, adds to sum
// The passes (momentum.hpp, rates.hpp) are assembled at compile time from the enabled terms and
// traverse the pairs once; a term a scene does not enable is not in its pass.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "sph/particles/particle_store.hpp"
#include "sph/physics/integer_power.hpp"
#include "sph/physics/pair_traversal.hpp"

namespace sph {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

// The sums a density-rate pass gathers for particle i.
struct RateSums {
  double drho = 0.0;                                // drho_i/dt
  double sxx = 0.0, sxy = 0.0, syx = 0.0, syy = 0.0;  // s_ab = sum_j V_j v_ji^b dW/dx^a
};

// Where a rates term writes: the density rate is stored once from the sum of all terms.
enum class RateOutput { density_rate, strain_rate };

// For terms without per-particle factors.
struct NoParticleFactors {
  void resize(std::size_t) {}
  void prepare(const ParticleStore&, std::size_t) {}
};

// A pass's name with its terms: "momentum(pressure, newtonian_stress)".
template <class... Terms>
std::string pass_name(std::string_view pass) {
  std::string name(pass);
  name += '(';
  ((name += Terms::name, name += ", "), ...);
  name.resize(name.size() - 2);
  return name + ')';
}

}  // namespace sph
