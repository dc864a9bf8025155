# Poiseuille flow start-up between two plates, periodic along the flow.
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
