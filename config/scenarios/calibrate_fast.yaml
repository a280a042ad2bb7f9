# A robot that is not the paper's, for calibration against the simulator
# (`roslaunch pioneer_tracking calibrate.launch sim:=true`): theta1 = theta2 = 0.1 s instead of
# the identified 0.241 / 0.242 s (a driver that ramps its set-points fast), 3 samples of actuation
# latency (tracker -> driver -> robot -> odometry), lab odometry noise, free space. A calibration
# should find these; the tracker then follows the circle with them.
# Format reference: docs/scenario_format.md.
name: calibrate_fast
description: "theta1 = theta2 = 0.1 s, 3 samples of latency, lab noise, free space (calibration)"
trajectory:
  type: circle
  center: [0.0, 0.0]
  radius: 0.6
  angular_rate: 0.6667157742618339   # 38.2 deg/s
  duration: 28.272251308900522       # three laps
robot:
  theta: {theta1: 0.1, theta2: 0.1, theta3: -0.00093603, theta4: 0.99629, theta5: -0.0037256,
          theta6: 1.0915}
profile:
  name: lab
  latency_samples: 3
controller:
  preset: default
  theta: nominal
world:
  file: ../worlds/empty.yaml
