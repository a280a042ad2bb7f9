# The paper's Fig. 6 set-up: a straight line at u_ref 0.4 m/s with a box on it, then a person
# crossing it: the robot turns left round the box, returns to the line, and passes *behind* the
# person. Our choices (the paper gives no coordinates): the line from (0, 0) to (12, 0) m, a 0.4 m
# box centred 5 cm right of it at x = 3 m, a person (0.4 m circle) crossing at x = 8 m from the
# right at up to 0.3 m/s (a smooth back-and-forth over 6 m, in the middle of it when the robot,
# slowed by the box, comes by).
# Format reference: docs/scenario_format.md.
name: line
description: "Paper Fig. 6: line at 0.4 m/s, a box on it at x = 3 m, a person crossing at x = 8 m"
trajectory:
  type: line
  start: [0.0, 0.0]
  end: [12.0, 0.0]
  speed: 0.4
duration: 60.0                       # the line takes 30 s; the rest is for the detours
robot:
  theta: auto
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976      # 60 deg/s
  initial: {x: 0.0, y: 0.0, psi: 0.0, u: 0.0, omega: 0.0}
profile:
  name: ideal
controller:
  preset: default
  theta: nominal
  period: 0.1
world:
  name: line
  obstacles:
    - {name: box, type: box, center: [3.0, -0.05], size: [0.4, 0.4]}
    - name: person
      type: circle
      radius: 0.2
      path: {type: pingpong, points: [[8.0, -3.0], [8.0, 3.0]], speed: 0.3, phase: 4.804}
