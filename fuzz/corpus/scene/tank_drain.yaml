# Tank draining past a plate over its drain.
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
