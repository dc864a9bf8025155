# Taylor-Green vortex: decay of the largest speed as U exp(-8 pi^2 t / Re).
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
