#include "sph/scene/builtin_scenes.hpp"

namespace sph {

namespace {

// Martin & Moyce (1952) n^2 = 2: a column of width L and height 2L released at t = 0 at one end
// of a tank of length 4L; the paper's Fig. 3 at 3200 fluid particles (40 x 80).
constexpr std::string_view dam_break_yaml = R"(# Dam break: a water column of width L and height 2L collapses into a tank of length 4L.
name: dam_break
description: Martin & Moyce (1952) dam break (n^2 = 2), the paper's Fig. 3 scene.
parameters:
  L: 0.146                 # column width [m] (Martin & Moyce: a = 2.25 in = 0.057 m; the scale drops out)
  column_height: 2*L       # Martin & Moyce's n^2 = 2
  tank_length: 4*L
  tank_height: 6*L         # high enough that the run-up on the far wall stays inside
  resolution: 40           # fluid particles across the column: 40 x 80 = 3200
  g: 9.81
dp: L/resolution
h_over_dp: auto            # 1.3 (Gaussian, cubic, Wendland); 2.6 for LIQ, whose support is h
kernel: gaussian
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
)";

const std::vector<BuiltinScene> scenes = {
    {"dam_break", "water column of width L, height 2L collapsing in a 4L tank (Martin & Moyce 1952)", dam_break_yaml},
};

}  // namespace

const std::vector<BuiltinScene>& builtin_scenes() { return scenes; }

std::optional<BuiltinScene> find_builtin_scene(std::string_view name) {
  for (const BuiltinScene& s : scenes)
    if (s.name == name) return s;
  return std::nullopt;
}

}  // namespace sph
