# Hydrostatic tank: pressure against rho0 g (H - y), spurious motion over a long time.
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
