# The paper's Fig. 10 set-up: a straight line from (-2, -2) m into a V-shaped obstacle, a local
# minimum for a plain potential field; the distn escape (+-pi/2) gets the robot out. Our choices
# (the paper gives no coordinates): the line to (2.5, 2.5) m at 0.3 m/s; the V's vertex on the line
# at (0.5, 0.5) m, opening toward the robot, arms 1.4 m (on the robot's right) and 1.0 m (left)
# at 35 degrees either side of the line.
# Format reference: docs/scenario_format.md.
name: vshape
description: "Paper Fig. 10: line from (-2,-2) m into a V-shaped obstacle"
trajectory:
  type: line
  start: [-2.0, -2.0]
  end: [2.5, 2.5]
  speed: 0.3
duration: 80.0                       # the line takes 21 s; the rest is for the escape
robot:
  theta: auto
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976      # 60 deg/s
  initial: {x: -2.0, y: -2.0, psi: 0.7853981633974483, u: 0.0, omega: 0.0}
profile:
  name: ideal
controller:
  preset: default
  theta: nominal
  period: 0.1
world:
  name: vshape
  obstacles:
    # from the vertex (0.5, 0.5) back along 225 deg -/+ 35 deg
    - {name: v_right, type: segment, points: [[0.5, 0.5], [0.2569, -0.8788]]}
    - {name: v_left, type: segment, points: [[0.5, 0.5], [-0.4848, 0.3264]]}
