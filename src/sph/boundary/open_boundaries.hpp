#pragma once
// Open boundaries: buffer zones at an opening, where the fluid enters or leaves the domain
// (Tafuni, Dominguez, Vacondio & Crespo 2018; the same idea as Federico et al. 2012 and
// Vacondio et al. 2012). A zone is a rectangle several kernel radii deep along the flow, filled
// with buffer particles (ParticleKind::buffer) on the fluid's lattice. They give the fluid near
// the opening a full kernel support, with the state the scene prescribes there or the one
// extrapolated from the fluid, and they move with their own velocity, not by the forces.
//   inlet   buffer particles that cross the zone's inner face become fluid, and each leaves a copy
//           one zone depth behind it, so the zone stays filled on its lattice. Fluid that flows
//           back into the zone, or buffer that leaves it at the far side, is removed.
//   outlet  fluid that crosses the inner face becomes buffer; buffer past the far face is removed,
//           and buffer that flows back over the inner face becomes fluid again.
// Each quantity is prescribed (a function of x, y and t) or extrapolated: at a buffer particle b,
// the fluid's value and gradient at b's mirror point g across the inner face, by the first-order
// corrected interpolation (Liu & Liu 2006; Tafuni et al. 2018, eq. 19 - 21),
//   sum_j V_j [W, W dx, W dy; Wx, Wx dx, Wx dy; Wy, Wy dx, Wy dy]_gj [f, fx, fy]^T
//     = sum_j V_j f_j [W, Wx, Wy]_gj^T,        dx = x_j - x_g, V_j = m_j / rho_j,
// then f_b = f_g + (x_b - x_g) . grad f. Where the matrix is near singular (det < 1e-3, a support
// the fluid fills only partly) the Shepard value sum V f W / sum V W is taken, without gradient;
// with no fluid in reach the buffer keeps its value.
// Mass: what crosses each opening, both ways, is counted per opening (exact: a particle's mass
// is counted when it changes kind or is removed).

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sph/geometry/shapes.hpp"
#include "sph/kernels/kernels.hpp"
#include "sph/particles/cell_grid.hpp"
#include "sph/particles/particle_store.hpp"
#include "sph/physics/equation_of_state.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

namespace io {
class Archive;
}

enum class OpeningKind { inlet, outlet };
std::string_view to_string(OpeningKind kind);

// The direction the fluid crosses an opening in: along +x, -x, +y or -y.
struct FlowDirection {
  int axis = 0;   // 0: x, 1: y
  int sign = 1;   // +1 or -1
};
// "+x", "-x", "+y" or "-y"; throws std::invalid_argument otherwise.
FlowDirection parse_flow_direction(std::string_view text);

struct OpeningOptions {
  std::string name;
  OpeningKind kind = OpeningKind::inlet;
  Rectangle region;  // the buffer zone
  FlowDirection flow;
  // Prescribed, of (x, y, t); none: extrapolated from the fluid. The pressure is relative to the
  // EOS's background, as the scene's pressures are.
  std::function<std::array<double, 2>(double x, double y, double t)> velocity;
  std::function<double(double x, double y, double t)> pressure;
};

// What crossed one opening so far, both ways [kg/m and particles].
struct OpeningFlow {
  long double mass_in = 0.0, mass_out = 0.0;  // into the fluid, out of it
  std::size_t particles_in = 0, particles_out = 0;
};

class OpenBoundaries {
 public:
  OpenBoundaries(std::vector<OpeningOptions> openings, Kernel kernel, TaitEquationOfState eos);

  bool empty() const { return openings_.empty(); }
  // Moves the buffer particles from t0 to t1 with their velocity, then sets their velocity and
  // density to those of t1, prescribed or extrapolated.
  void move(ParticleStore& store, double t0, double t1);
  // The crossings at time t: kinds changed, inlets refilled, buffer past its zone removed, of the
  // own particles (their count follows; a refill goes before the halo). A refill's id is agreed
  // over the processes: the next ids, in the order of the ids of the particles it copies.
  // Returns whether the set of particles changed (the neighbour list is then rebuilt).
  bool exchange(ParticleStore& store, OwnParticles& own);
  // How far from a buffer particle its state reads the fluid, at smoothing length h: its mirror
  // point (at most 1.5 zone depths past the inner face) and a support around it; 0 if every
  // opening prescribes both quantities.
  double reach(double h) const;

  const std::vector<OpeningOptions>& openings() const { return openings_; }
  const std::vector<OpeningFlow>& flows() const { return flows_; }
  double mass_in() const;
  double mass_out() const;
  // `flows`, when given, are saved for this boundary's own (a run over processes' sums).
  void persist(io::Archive& archive, const std::vector<OpeningFlow>* flows = nullptr);

 private:
  // The opening a buffer particle at p belongs to (its zone, half a zone deep either way along
  // the flow), or -1.
  int opening_of(double x, double y) const;
  // The opening whose zone holds p, or -1.
  int zone_holding(double x, double y) const;
  void set_state(ParticleStore& store, double t);

  std::vector<OpeningOptions> openings_;
  Kernel kernel_;
  TaitEquationOfState eos_;
  std::vector<OpeningFlow> flows_;
  CellGrid grid_;
  std::vector<std::uint8_t> remove_flag_;
  std::vector<std::uint32_t> copies_;      // the inlet particles that became fluid this step
  std::vector<std::size_t> copy_openings_;  // and their openings
};

}  // namespace sph
