# The paper's corridor experiments (Figs. 13-15, Table II) at u_ref = 0.3 m/s (paper: max error 87 mm
# outside avoidance): halls and corridors at least 2.5 m wide, 3 boxes, 2 moving robots, d 0.3 m,
# D 0.7 m, a 0.2 m, u_max 0.6 m/s, omega_max 60 deg/s. The map is ours (config/worlds/corridor.yaml;
# the paper's is unknown): an L-shaped corridor, the path along its middle with a 2 m-radius
# corner (config/trajectories/corridor_030.csv).
# Format reference: docs/scenario_format.md.
name: corridor_030
description: "Paper Figs. 13-15: L-corridor, 3 boxes, 2 moving Pioneers, u_ref 0.3 m/s"
trajectory:
  type: csv
  file: ../trajectories/corridor_030.csv
duration: 130.5
robot:
  theta: auto
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976
  initial: {x: -1.0, y: 0.0, psi: 0.0, u: 0.0, omega: 0.0}
profile:
  name: lab
controller:
  preset: default
  theta: nominal
  period: 0.1
world:
  file: ../worlds/corridor.yaml
