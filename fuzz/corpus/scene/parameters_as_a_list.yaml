# Poiseuille flow start-up between two plates, periodic along the flow.
name: poiseuille
description: Plane Poiseuille flow from rest, Morris, Fox & # The ÿÿÿÿ drain without its plate: the dip of the free surface over tegrator: verlet
density: continuity
smoothing_length: akde
c0: 15
viscosity: 1.0e-3
gravity: [0, -g]
end_time: 1.5
output_interval: 0.01
pictures: [0.3, 0.6, 0.9]
fluid:
  Zhu (1997).
parameters:
 - L