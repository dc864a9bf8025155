#pragma once
// Structure-of-arrays particle store: one contiguous std::vector per named field.
//
// Core fields are always present. Optional fields (time derivatives, integrator state, strain
// rate...) are allocated only when the solver's passes ask for them (enable()); a disabled field
// stays empty and costs nothing. Every operation that changes the particle set (add, remove,
// reorder, resize) goes through for_each_field(), so all fields always move together.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace sph {

namespace io {
class Archive;
}

// outlet: an outflow layer's particle (the paper's drain); buffer: an open boundary's
// (boundary/open_boundaries.hpp).
enum class ParticleKind : std::uint8_t { fluid = 0, wall = 1, outlet = 2, buffer = 3 };
inline std::string_view to_string(ParticleKind kind) {
  switch (kind) {
    case ParticleKind::fluid: return "fluid";
    case ParticleKind::wall: return "wall";
    case ParticleKind::outlet: return "outlet";
    case ParticleKind::buffer: return "buffer";
  }
  return "?";
}

// Optional fields; each one a member of ParticleStore below.
enum class OptionalField : std::uint8_t {
  acceleration,   // ax, ay
  density_rate,   // drho_dt
  strain_rate,    // eps_xx, eps_xy, eps_yy (the sums under eq. 16)
  staggered,      // vx_half, vy_half, rho_half: leapfrog's half-step velocity and density (eq. 19)
  staggered_smoothing_length,  // h_half: leapfrog's half-step h, when h is integrated by (26)
  reference_smoothing_length,  // h0: the h that (24), (27) scale (the initial h, alpha^level h after splits)
  shift,          // shift_x, shift_y: this step's particle-shifting displacement
  viscous_velocity,  // viscous_vx, viscous_vy: the velocity the viscous terms see (a wall's ghost velocity, boundary/walls.hpp)
  time_bin,       // bin, dt_previous: local time stepping's bin (a step of dt / 2^bin) and the particle's last step
  step_start,     // rho_start, h_start: the density and h at the start of the particle's own step (binned Verlet's midpoint update)
  count
};

// One particle's core values, for building scenes and tests; the store itself is SoA.
struct Particle {
  double x = 0, y = 0, vx = 0, vy = 0, rho = 0, p = 0, m = 0, h = 0;
  ParticleKind kind = ParticleKind::fluid;
  std::uint8_t level = 0;
};

// The spacing a particle stands for: the side of the square holding its volume at rest,
// sqrt(m / rho0) (the scene's dp on a square lattice, 0.93 dp on a hexagonal one, halved by each
// split).
inline double particle_spacing(double mass, double rho0) { return std::sqrt(mass / rho0); }

class ParticleStore {
 public:
  // Core fields.
  std::vector<double> x, y;         // position [m]
  std::vector<double> vx, vy;       // velocity [m/s]
  std::vector<double> rho;          // density [kg/m^3]
  std::vector<double> p;            // pressure [Pa]
  std::vector<double> m;            // mass [kg]
  std::vector<double> h;            // smoothing length [m]
  std::vector<ParticleKind> kind;
  std::vector<std::uint8_t> level;  // refinement level (0 = never split)
  std::vector<std::uint64_t> id;    // stable identity, unique over the store's lifetime

  // Optional fields (empty unless enabled).
  std::vector<double> ax, ay;
  std::vector<double> drho_dt;
  std::vector<double> eps_xx, eps_xy, eps_yy;
  std::vector<double> vx_half, vy_half, rho_half;
  std::vector<double> h_half;
  std::vector<double> h0;
  std::vector<double> shift_x, shift_y;
  std::vector<double> viscous_vx, viscous_vy;
  std::vector<std::uint8_t> bin;
  std::vector<double> dt_previous;
  std::vector<double> rho_start, h_start;

  std::size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }

  // Allocates an optional field (zero-filled) for all current and future particles.
  void enable(OptionalField field);
  bool enabled(OptionalField field) const { return enabled_[static_cast<std::size_t>(field)]; }

  // Appends particles; each gets a fresh id. Optional fields of new particles are zero.
  void add(std::span<const Particle> particles);
  void add(const Particle& particle) { add(std::span<const Particle>(&particle, 1)); }

  // Appends a whole copy (every field, the id too) of particle sources[k] for each k, in that
  // order, in parallel; returns the index of the first copy. Splitting then sets what differs.
  std::size_t append_copies(std::span<const std::uint32_t> sources);
  // `count` fresh, consecutive ids, the first a multiple of `align`; returns the first.
  std::uint64_t take_ids(std::size_t count, std::uint64_t align = 1);
  // The next id add() or take_ids() would give; a restart sets it, so that ids stay unique.
  std::uint64_t next_id() const { return next_id_; }
  void set_next_id(std::uint64_t next) { next_id_ = next; }

  // Removes the particles whose flag is nonzero, compacting in place; survivors keep their order.
  // Returns the number removed.
  std::size_t remove_if_flagged(std::span<const std::uint8_t> remove_flag);

  // Reorders every field so that new index i holds the particle that was at order[i].
  // `order` must be a permutation of 0..size()-1.
  void reorder(std::span<const std::uint32_t> order);

  // Number of particles of one kind.
  std::size_t count(ParticleKind k) const;

  // Saves every allocated field and the next id, or replaces the store with the archive's.
  void persist(io::Archive& archive);

  // Calls f(name, vector) for every allocated field, core first. The names are the ones
  // the writers use.
  template <class F>
  void for_each_field(F&& f) {
    for_each_field_impl(*this, f);
  }
  template <class F>
  void for_each_field(F&& f) const {
    for_each_field_impl(*this, f);
  }

 private:
  template <class Self, class F>
  static void for_each_field_impl(Self& s, F& f) {
    f(std::string_view("x"), s.x);
    f(std::string_view("y"), s.y);
    f(std::string_view("vx"), s.vx);
    f(std::string_view("vy"), s.vy);
    f(std::string_view("rho"), s.rho);
    f(std::string_view("p"), s.p);
    f(std::string_view("m"), s.m);
    f(std::string_view("h"), s.h);
    f(std::string_view("kind"), s.kind);
    f(std::string_view("level"), s.level);
    f(std::string_view("id"), s.id);
    if (s.enabled(OptionalField::acceleration)) {
      f(std::string_view("ax"), s.ax);
      f(std::string_view("ay"), s.ay);
    }
    if (s.enabled(OptionalField::density_rate)) f(std::string_view("drho_dt"), s.drho_dt);
    if (s.enabled(OptionalField::strain_rate)) {
      f(std::string_view("eps_xx"), s.eps_xx);
      f(std::string_view("eps_xy"), s.eps_xy);
      f(std::string_view("eps_yy"), s.eps_yy);
    }
    if (s.enabled(OptionalField::staggered)) {
      f(std::string_view("vx_half"), s.vx_half);
      f(std::string_view("vy_half"), s.vy_half);
      f(std::string_view("rho_half"), s.rho_half);
    }
    if (s.enabled(OptionalField::staggered_smoothing_length)) f(std::string_view("h_half"), s.h_half);
    if (s.enabled(OptionalField::reference_smoothing_length)) f(std::string_view("h0"), s.h0);
    if (s.enabled(OptionalField::shift)) {
      f(std::string_view("shift_x"), s.shift_x);
      f(std::string_view("shift_y"), s.shift_y);
    }
    if (s.enabled(OptionalField::viscous_velocity)) {
      f(std::string_view("viscous_vx"), s.viscous_vx);
      f(std::string_view("viscous_vy"), s.viscous_vy);
    }
    if (s.enabled(OptionalField::time_bin)) {
      f(std::string_view("time_bin"), s.bin);
      f(std::string_view("dt_previous"), s.dt_previous);
    }
    if (s.enabled(OptionalField::step_start)) {
      f(std::string_view("rho_start"), s.rho_start);
      f(std::string_view("h_start"), s.h_start);
    }
  }

  bool enabled_[static_cast<std::size_t>(OptionalField::count)] = {};
  std::uint64_t next_id_ = 0;
  // reorder()'s gather buffer, shared by the fields of every type (8 B a particle, not a buffer
  // a type): each field is gathered into it and copied back.
  std::vector<std::byte> scratch_;
};

}  // namespace sph
