# A calibration file spoiled by hand (theta1 negative): the tracker refuses it with one line.
controller:
  latency: 0.3
  model: {theta1: -0.1, theta2: 0.1, theta3: 0.0, theta4: 1.0, theta5: 0.0, theta6: 1.09}
