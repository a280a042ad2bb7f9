# A person crossing the robot's line from the left (+y) to the right, 3.5 m ahead of the start, at up to
# 0.3 m/s (a smooth back-and-forth over 6 m, in its middle at t = 10 s, when the robot is about
# 1 m away): the modified force field's dynamic rule makes the robot pass *behind* the person
# (Section 4.2). The rostests avoidance_crossing_left / _right run it in ROS.
# Format reference: docs/scenario_format.md.
name: crossing_left
description: "A person crossing the line from the left at 0.3 m/s"
trajectory:
  type: line
  start: [0.0, 0.0]
  end: [8.0, 0.0]
  speed: 0.3
duration: 60.0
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
  name: crossing_left
  obstacles:
    - name: person
      type: circle
      radius: 0.2
      # phase (rad of the pingpong's cosine): in the middle of the 6 m at t = 10 s
      path: {type: pingpong, points: [[3.5, 3.0], [3.5, -3.0]], speed: 0.3, phase: 0.5708}
