#include "sph/scene/builtin_scenes.hpp"

#include <filesystem>

#include "sph/io/file_output.hpp"
#include "sph/scene/scene.hpp"

namespace sph {

namespace {

// Martin & Moyce (1952) n^2 = 2: a column of width L and height 2L released at t = 0 at one end
// of a tank of length 4L; the paper's Fig. 3 at 3200 fluid particles (40 x 80). Two built-ins
// share it: dam_break with the methods the stability study chose (docs/reports/stability.md), and
// dam_break_paper with the paper's (Gaussian kernel, nothing added), which pairs its particles.
constexpr std::string_view dam_break_geometry = R"(parameters:
  L: 0.146                 # column width [m] (Martin & Moyce: a = 2.25 in = 0.057 m; the scale drops out)
  column_height: 2*L       # Martin & Moyce's n^2 = 2
  tank_length: 4*L
  tank_height: 6*L         # high enough that the run-up on the far wall stays inside
  resolution: 40           # fluid particles across the column: 40 x 80 = 3200
  g: 9.81
dp: L/resolution
h_over_dp: auto            # 1.3 for every kernel (the compact ones reach 2h, the Gaussian 3h)
liq_x_s: 0.3
integrator: verlet
density: continuity
neighbour_search: linked_cells
rho0: 1000
c0: 20*sqrt(g*column_height)   # 20 x the largest free-fall speed scale: density varies by ~0.25%
gamma: 7
viscosity: 1.0e-3          # water [Pa s]
artificial_viscosity: 0
gravity: [0, -g]
time_step: adaptive
cfl: 0.2
end_time: 1.0
output_interval: 0.01
pictures: [0.1, 0.2, 0.3, 0.4, 0.6, 0.8]
picture_field: pressure
fluid:
  - rectangle: [0, 0, L, column_height]
    pressure: hydrostatic
walls:
  - tank: [0, 0, tank_length, tank_height]
    layers: 3
    top: open
analysis: dam_break
probes:                    # gauge pressure on the far wall, a smoothing length off it
  - {name: far_wall_p_0.1L, pressure: [tank_length - 1.3*L/resolution, 0.1*L]}
  - {name: far_wall_p_0.3L, pressure: [tank_length - 1.3*L/resolution, 0.3*L]}
  - {name: far_wall_p_0.6L, pressure: [tank_length - 1.3*L/resolution, 0.6*L]}
)";

const std::string dam_break_yaml = std::string(R"(# Dam break: a water column of width L and height 2L collapses into a tank of length 4L.
name: dam_break
description: Martin & Moyce (1952) dam break (n^2 = 2), the paper's Fig. 3 scene, with the study's methods.
# The stability study's choice (docs/reports/stability.md): no stability limit broken at 800 - 51200
# particles, the front as close to Martin & Moyce as any, 1.4 - 1.7x faster than the Gaussian.
kernel: wendland
density_diffusion: on      # delta-SPH (Fourtakas et al. 2019 form): smooths the pressure noise
shifting: on               # particle shifting (Lind et al. 2012): keeps the lattice from pairing
)") + std::string(dam_break_geometry);

const std::string dam_break_paper_yaml = std::string(R"(# Dam break: a water column of width L and height 2L collapses into a tank of length 4L.
name: dam_break_paper
description: Martin & Moyce (1952) dam break (n^2 = 2), the paper's Fig. 3 configuration (Gaussian kernel, nothing added).
kernel: gaussian
)") + std::string(dam_break_geometry);

// The paper's second scene: a flat tank drained through a hole in its bottom, with a plate over
// the hole (a fuel tank's intake). The paper gives no dimensions (docs/reports/tank_drain.md says why
// these are a realistic laboratory model): a 24 cm wide tank with 6 cm of water, a 2 cm drain,
// and a 6 cm plate 12 mm above it; 14160 fluid particles (the paper's run had 15000), with the
// paper's methods (Gaussian, Verlet, AKDE). The run stops 0.2 s after the gas breaks through.
constexpr std::string_view tank_drain_yaml = R"yaml(# Tank draining past a plate over its drain.
name: tank_drain
description: Flat tank drained at a constant velocity through a bottom hole under a plate (the paper's Fig. 4 scene).
parameters:
  W: 0.24                  # tank width [m]
  H: 0.06                  # water depth at t = 0 [m]
  tank_height: 0.1         # height of the tank's side walls [m]
  hole: 0.02               # drain width [m]
  plate_width: 0.06        # [m]
  plate_thickness: 0.004   # [m]
  plate_gap: 0.012         # height of the plate's underside above the bottom [m]
  V: 0.5                   # outflow velocity through the drain [m/s]
  ramp: 0.05               # V grows linearly from 0 over this time [s] (0: at once)
  resolution: 240          # particles across the width: 240 x 60, less the plate's 240
  g: 9.81
  dp: W/resolution
checks:
  - {positive: V, message: "V: the outflow velocity must be > 0"}
  - {positive: W - hole, message: "hole: the drain must be narrower than the tank (W)"}
  - {positive: tank_height - H, message: "H: the water must not be deeper than the tank (tank_height)"}
  - {positive: plate_gap, message: "plate_gap: the plate must stand above the bottom"}
  - {positive: W - plate_width, message: "plate_width: the plate must be narrower than the tank (W)"}
  - {positive: H - plate_gap - plate_thickness, message: "H: the water must cover the plate"}
dp: dp
h_over_dp: auto
kernel: gaussian
integrator: verlet
density: continuity
smoothing_length: akde
neighbour_search: linked_cells
c0: 15                     # 10 x the fastest flow expected (the contracted jet into the drain, 1.5 m/s at most)
viscosity: 1.0e-3
artificial_viscosity: 0
gravity: [0, -g]
end_time: 1.5
output_interval: 0.01
pictures: [0.1, 0.3, 0.5, 0.7, 0.9, 1.1]
picture_field: pressure
fluid:
  - rectangle: [0, 0, W, H]
    pressure: hydrostatic
    except:
      - rectangle: [W/2 - plate_width/2, plate_gap, W/2 + plate_width/2, plate_gap + plate_thickness]
walls:
  # the bottom, drawn left to right (walls lie on the right of the direction: below), with the hole
  - name: bottom_left
    segment: [[0, 0], [W/2 - hole/2, 0]]
  - name: bottom_right
    segment: [[W/2 + hole/2, 0], [W, 0]]
  # the sides, drawn so that the wall is outside
  - name: right
    segment: [[W, 0], [W, tank_height]]
  - name: left
    segment: [[0, tank_height], [0, 0]]
  - name: plate
    plate: [W/2 - plate_width/2, plate_gap, W/2 + plate_width/2, plate_gap + plate_thickness]
outlets:
  - name: drain
    rectangle: [W/2 - hole/2, -3*dp, W/2 + hole/2, 0]
    velocity: [0, -V]
    ramp: ramp
analysis:
  type: tank_drain
  intake: [W/2 - hole/2, 0, W/2 + hole/2, plate_gap]   # the drain's mouth under the plate
  watch: [W/2 - plate_width/2, 0, W/2 + plate_width/2, plate_gap]   # under the plate
  after_breakthrough: 0.2  # [s]; the run stops then
  pictures_after_breakthrough: [0, 0.1, 0.2]   # time counted from the breakthrough, as the paper's Fig. 4
probes:
  - {name: level_at_wall, level: 2*dp}
  - {name: level_over_plate, level: W/2}
  - {name: level_at_plate_edge, level: W/2 + plate_width/2 + 2*dp}
  - {name: outflow, flow: [[W/2 - hole/2, 0], [W/2 + hole/2, 0]]}   # drawn left to right: positive downwards
  - {name: p_under_plate, pressure: [W/2, plate_gap/2]}
  - {name: p_bottom_at_wall, pressure: [2*dp, 2*dp]}
)yaml";

// Taylor-Green vortex in the periodic unit box at Re = U L / nu = 100.
constexpr std::string_view taylor_green_yaml = R"(# Taylor-Green vortex: decay of the largest speed as U exp(-8 pi^2 t / Re).
name: taylor_green
description: Taylor-Green vortex in a periodic unit box, Re = 100.
parameters:
  U: 1.0
  L: 1.0
  Re: 100
  resolution: 50
  rho: 1000
dp: L/resolution
kernel: gaussian
integrator: verlet
rho0: rho
c0: 10*U
viscosity: rho*U*L/Re
gravity: [0, 0]
end_time: 1.0
output_interval: 0.02
pictures: [0, 0.5, 1.0]
picture_field: vx
fluid:
  - rectangle: [0, 0, L, L]
    velocity: [-U*cos(2*pi*x/L)*sin(2*pi*y/L), U*sin(2*pi*x/L)*cos(2*pi*y/L)]
    pressure: -rho*U^2/4*(cos(4*pi*x/L) + cos(4*pi*y/L))
domain:
  box: [0, 0, L, L]
  periodic: xy
analysis:
  type: taylor_green
  U: U
)";

// Water at rest in a tank (also tests/solver).
constexpr std::string_view hydrostatic_yaml = R"(# Hydrostatic tank: pressure against rho0 g (H - y), spurious motion over a long time.
name: hydrostatic
description: Water at rest in a tank; it should stay at rest.
parameters:
  H: 0.4
  W: 0.2
  resolution: 20           # particles across the width
  g: 9.81
dp: W/resolution
kernel: gaussian
integrator: verlet
c0: 20*sqrt(g*H)
viscosity: 1.0e-3
gravity: [0, -g]
end_time: 2.0
output_interval: 0.02
pictures: [2.0]
fluid:
  - rectangle: [0, 0, W, H]
walls:
  - tank: [0, 0, W, 1.5*H]
analysis: hydrostatic
)";

// Start-up of plane Poiseuille flow (Morris, Fox & Zhu 1997): plates 1 mm apart, nu = 1e-6,
// body force F = 1e-4 m/s^2, steady peak F L^2 / (8 nu) = 1.25e-5 m/s, Re = 0.0125.
constexpr std::string_view poiseuille_yaml = R"(# Poiseuille flow start-up between two plates, periodic along the flow.
name: poiseuille
description: Plane Poiseuille flow from rest, Morris, Fox & Zhu (1997).
parameters:
  L: 1.0e-3                # plate distance [m]
  F: 1.0e-4                # body force [m/s^2]
  nu: 1.0e-6
  rho: 1000
  resolution: 40           # particles across the channel
  dp: L/resolution
  length: 24*dp            # periodic length
dp: dp
kernel: gaussian
integrator: verlet
rho0: rho
c0: 1.0e-2               # 800 x the peak speed; the time step is viscous-limited anyway
viscosity: rho*nu
gravity: [F, 0]
end_time: 1.0
output_interval: 0.01
fluid:
  - rectangle: [0, 0, length, L]
    pressure: zero
walls:
  - segment: [[0, 0], [length, 0]]
  - segment: [[length, L], [0, L]]
domain:
  box: [0, -4*dp, length, L + 4*dp]
  periodic: x
analysis: poiseuille
)";

// Start-up of plane Couette flow: the same channel, no body force, the upper plate set moving at
// U = 1.25e-5 m/s at t = 0 (the Poiseuille flow's peak, Re = 0.0125).
constexpr std::string_view couette_yaml = R"(# Couette flow start-up: the upper plate moves along the flow, periodic along it.
name: couette
description: Plane Couette flow from rest, against its series solution.
parameters:
  L: 1.0e-3                # plate distance [m]
  U: 1.25e-5               # the upper plate's speed [m/s]
  nu: 1.0e-6
  rho: 1000
  resolution: 40           # particles across the channel
  dp: L/resolution
  length: 24*dp            # periodic length
dp: dp
kernel: gaussian
integrator: verlet
rho0: rho
c0: 1.0e-2               # 800 x the plate's speed; the time step is viscous-limited anyway
viscosity: rho*nu
gravity: [0, 0]
end_time: 1.0
output_interval: 0.01
fluid:
  - rectangle: [0, 0, length, L]
    pressure: zero
walls:
  - segment: [[0, 0], [length, 0]]
  - segment: [[length, L], [0, L]]
    velocity: [U, 0]
domain:
  box: [0, -4*dp, length, L + 4*dp]
  periodic: x
analysis:
  type: couette
  U: U
)";

// Monaghan's (1994) elliptical drop: a circle of water of radius R, no walls, no gravity, started
// with the velocity (-A0 x, A0 y) and the pressure of that flow, stretches into an ellipse whose
// semi-axes follow an ODE (analytic_solutions.hpp); to his t = 0.0076 s, b = 1.94 R.
constexpr std::string_view elliptical_drop_yaml = R"(# Elliptical drop: a circular drop stretched by its initial velocity into an ellipse.
name: elliptical_drop
description: A circular drop with the velocity (-A0 x, A0 y) stretches into an ellipse (Monaghan 1994), against its ODE.
parameters:
  R: 1.0                   # the drop's radius [m]
  A0: 100                  # the initial strain rate [1/s]: the rim moves at A0 R
  rho: 1000
  resolution: 40           # particles across the radius
dp: R/resolution
kernel: gaussian
integrator: verlet
rho0: rho
c0: 14*A0*R              # Monaghan's 1400 m/s: the density varies by about 0.5 %
viscosity: 0
artificial_viscosity: 0
gravity: [0, 0]
end_time: 0.0076
output_interval: 0.0002
pictures: [0, 0.0076]
picture_field: pressure
fluid:
  - circle: {centre: [0, 0], radius: R}
    velocity: [-A0*x, A0*y]
    pressure: rho*A0^2/2*(R^2 - x^2 - y^2)
domain:
  box: [-1.5*R, -2.5*R, 1.5*R, 2.5*R]
analysis:
  type: elliptical_drop
  A0: A0
)";

// A channel fed for ever: an inlet at the left at the mean velocity U (ramped up over 0.2 s), an
// outlet at the right at zero pressure, plates 1 cm apart and 5 cm long. Re = U H / nu = 10, so
// the uniform inflow develops into the parabola u = 6 U y (H - y) / H^2 within about 0.6 H.
constexpr std::string_view channel_yaml = R"(# A channel with an inlet and an outlet: it runs as long as one asks.
name: channel
description: Plane channel flow between an inlet at velocity U and an outlet at zero pressure.
parameters:
  H: 0.01                  # plate distance [m]
  length: 5*H              # the fluid between the openings [m]
  U: 0.01                  # mean inflow velocity [m/s]
  nu: 1.0e-5
  rho: 1000
  resolution: 20           # particles across the channel
  dp: H/resolution
  zone: 4*dp               # the buffer zones' depth (a kernel radius or more)
dp: dp
kernel: wendland
integrator: verlet
rho0: rho
c0: 50*U                 # the viscous pressure drop, 12 mu U length / H^2 = 0.6 Pa, is 0.24 % of rho c0^2
viscosity: rho*nu
viscous_form: morris
wall_model: adami
shifting: on             # without it the fluid clumps at the outlet, where the pressure is near zero (validation.md)
gravity: [0, 0]
end_time: 10.0           # two passages of the fluid through the channel
output_interval: 0.1
pictures: [10.0]
picture_field: vx
fluid:
  - rectangle: [0, 0, length, H]
    pressure: zero
walls:
  - segment: [[-zone, 0], [length + zone, 0]]
  - segment: [[length + zone, H], [-zone, H]]
open_boundaries:
  - name: inlet
    inlet: [-zone, 0, 0, H]
    flow: +x
    velocity: [U*(1 - exp(-t/0.2)), 0]
  - name: outlet
    outlet: [length, 0, length + zone, H]
    flow: +x
    pressure: 0
domain:
  box: [-zone, -4*dp, length + zone, H + 4*dp]
probes:
  - {name: flow_in, flow: [[0, 0], [0, H]]}                       # drawn upwards: positive along +x
  - {name: flow_middle, flow: [[length/2, 0], [length/2, H]]}
  - {name: flow_out, flow: [[length - 2*dp, 0], [length - 2*dp, H]]}
  - {name: p_in, pressure: [2*dp, H/2]}
  - {name: p_middle, pressure: [length/2, H/2]}
  - {name: p_downstream, pressure: [0.8*length, H/2]}   # with p_middle: the developed flow's gradient
  - {name: u_centre, vx: [0.8*length, H/2]}             # developed: 1.5 U
)";

const std::vector<BuiltinScene> scenes = {
    {"dam_break", "water column of width L, height 2L collapsing in a 4L tank (Martin & Moyce 1952)", dam_break_yaml},
    {"dam_break_paper", "the same with the paper's configuration: Gaussian kernel, Verlet, no stability method",
     dam_break_paper_yaml},
    {"tank_drain", "tank drained at constant velocity through a bottom hole under a plate (the paper's Fig. 4)",
     tank_drain_yaml},
    {"taylor_green", "Taylor-Green vortex, periodic unit box, Re = 100 (decay against exp(-8 pi^2 t/Re))",
     taylor_green_yaml},
    {"hydrostatic", "water at rest in a tank (pressure against rho g (H - y), spurious speeds)", hydrostatic_yaml},
    {"poiseuille", "plane Poiseuille flow start-up (Morris, Fox & Zhu 1997 series)", poiseuille_yaml},
    {"couette", "plane Couette flow start-up, the upper plate moving (series solution)", couette_yaml},
    {"elliptical_drop", "a circular drop stretched into an ellipse (Monaghan 1994, against the ODE of its semi-axes)", elliptical_drop_yaml},
    {"channel", "plane channel between an inlet and an outlet (open boundaries), Re = 10", channel_yaml},
};

}  // namespace

const std::vector<BuiltinScene>& builtin_scenes() { return scenes; }

std::optional<BuiltinScene> find_builtin_scene(std::string_view name) {
  for (const BuiltinScene& s : scenes)
    if (s.name == name) return s;
  return std::nullopt;
}

SceneText load_scene_text(const std::string& scene) {
  constexpr std::uint64_t largest_scene_file = 16ull << 20;  // scenes are kilobytes; a long polygon, megabytes
  if (std::filesystem::is_regular_file(scene)) {
    try {
      return {io::read_file(scene, largest_scene_file, io::Links::follow), scene};
    } catch (const std::runtime_error& e) {
      throw SceneError(scene + ": " + e.what());
    }
  }
  if (auto builtin = find_builtin_scene(scene)) return {std::string(builtin->yaml), std::string(builtin->name)};
  throw SceneError("'" + scene + "' is neither a scene file nor a built-in scene (sph scenes lists them)");
}

}  // namespace sph
