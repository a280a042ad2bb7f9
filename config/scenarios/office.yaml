# The paper's office experiment (Figs. 16-17): people walking, u_max 0.4 m/s, u_ref 0.32 m/s; its
# figure of merit: no collision. The office is ours (config/worlds/office.yaml): the robot
# drives a loop (8 x 4 m, 1 m-radius corners; config/trajectories/office.csv) round a column,
# between desks, crossing the paths of three people.
# Format reference: docs/scenario_format.md.
name: office
description: "Paper Figs. 16-17: office with walking people, u_max 0.4, u_ref 0.32 m/s"
trajectory:
  type: csv
  file: ../trajectories/office.csv
duration: 140.0
robot:
  theta: auto
  a: 0.2
  u_max: 0.4
  omega_max: 1.0471975511965976
  initial: {x: -3.0, y: -2.0, psi: 0.0, u: 0.0, omega: 0.0}
profile:
  name: lab
controller:
  preset: default
  theta: nominal
  period: 0.1
world:
  file: ../worlds/office.yaml
