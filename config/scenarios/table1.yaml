# The paper's Fig. 9 / Table I set-up: a straight line from (0, 0) to (5.5, 5.5) m with one
# static obstacle on it at (2.5, 2.5) m, u_max 0.6 m/s, sigma 0.2. The paper varies (c_f, rho):
#   (0.99, 0.467) (0.99, 0.167) (0.85, 0.167) (0.85, 0.937) (0.23, 0.167), cover distance
#   8.630 8.484 8.078 8.243 7.716 m, only the last collides.
# Not in the paper, our choices: the obstacle is a 0.3 m cylinder (a bin); u_ref 0.4 m/s (Fig. 6's);
# the robot starts on the line, heading along it. Run one row with e.g.
#   pioneer_tracking_run table1.yaml --set avoidance.c_f=0.23 --set avoidance.rho=0.167
# Format reference: docs/scenario_format.md.
name: table1
description: "Paper Fig. 9 / Table I: line (0,0)->(5.5,5.5) m, obstacle at (2.5,2.5) m"
trajectory:
  type: line
  start: [0.0, 0.0]
  end: [5.5, 5.5]
  speed: 0.4
duration: 45.0                       # the line takes 19.4 s; the rest is for the detour
robot:
  theta: auto
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976      # 60 deg/s
  initial: {x: 0.0, y: 0.0, psi: 0.7853981633974483, u: 0.0, omega: 0.0}
profile:
  name: ideal
controller:
  preset: default
  theta: nominal
  period: 0.1
avoidance:
  c_f: 0.99
  rho: 0.467
  sigma: 0.2
world:
  name: table1
  obstacles:
    - {name: bin, type: circle, center: [2.5, 2.5], radius: 0.15}
