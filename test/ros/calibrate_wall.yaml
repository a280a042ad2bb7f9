# calibrate_obstacle.test: the calibration plant (calibrate_fast.yaml) with a wall across the box
# the calibration drives in, 1.2 m ahead of the robot's centre: the stop zone must stop the run.
name: calibrate_wall
description: "calibrate_fast with a wall inside the calibration box"
trajectory:
  type: circle
robot:
  theta: {theta1: 0.1, theta2: 0.1, theta3: -0.00093603, theta4: 0.99629, theta5: -0.0037256,
          theta6: 1.0915}
profile:
  name: lab
  latency_samples: 3
world:
  name: wall
  obstacles:
    - {name: wall, type: segment, points: [[1.0, -1.5], [1.0, 1.5]]}
