#pragma once
// A time integrator advances the store across one step around a single evaluation of the rates
// (ax, ay, drho_dt):  predict(dt) -> [passes evaluate the rates] -> correct(dt).
// Fluid particles move; wall particles keep their position and velocity but their density follows
// the continuity rate (dynamic boundary particles, Crespo 2008), never below rho0: a wall below rho0
// would have negative pressure and suck fluid particles in (DualSPHysics clamps it the same way,
// "to prevent absorption of fluid particles by boundaries"). With density by summation (18) the
// passes set rho at every evaluation and the integrator leaves it alone.

#include <memory>
#include <string_view>

#include "sph/particles/particle_store.hpp"

namespace sph {

struct DensityIntegration {
  bool enabled = true;      // false with density by summation
  double wall_floor = 0.0;  // wall particles' density never drops below this (rho0)
};

// The new density of particle i: fluid as integrated, walls no lower than the floor.
inline double integrated_density(const ParticleStore& s, std::size_t i, double rho, const DensityIntegration& d) {
  return s.kind[i] == ParticleKind::fluid || rho >= d.wall_floor ? rho : d.wall_floor;
}

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string_view name() const = 0;
  // Allocates the fields the scheme keeps between steps.
  virtual void enable_fields(ParticleStore& store) const = 0;
  // Where in the step the rates are evaluated, as a fraction of dt (moving walls are put there).
  virtual double evaluation_point() const = 0;
  // Moves the store to the state at which this step's rates are evaluated.
  virtual void predict(ParticleStore& store, double dt) = 0;
  // Between the density rate and the pressure: a scheme that drifts the density before the kick
  // does it here, with the rate of the velocity at the start of the step.
  virtual void before_forces(ParticleStore&, double) {}
  // Advances to the end of the step with the rates just evaluated; afterwards x and v are the
  // state at the new time, and rho too unless drifts_density_after_kick().
  virtual void correct(ParticleStore& store, double dt) = 0;
  // Whether the scheme drifts the density again after the kick, with the density rate of the new
  // velocity (which the solver evaluates on the same pair table and passes to after_kick()).
  virtual bool drifts_density_after_kick() const { return false; }
  virtual void after_kick(ParticleStore&, double) {}
};

enum class IntegratorKind { leapfrog, verlet };
std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, DensityIntegration density = {});
// "leapfrog" or "verlet"; throws std::invalid_argument otherwise.
IntegratorKind parse_integrator(std::string_view name);
std::string_view to_string(IntegratorKind kind);

}  // namespace sph
