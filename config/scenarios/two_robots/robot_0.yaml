# Two robots side by side, robot_0 (sim.launch scenario_set:=two_robots; docs/multi_robot.md):
# the paper's circle (r = 0.6 m, u_ref = 0.4 m/s, three laps) around (0, 0), from its centre.
# robot_1 runs the same circle 2.4 m to the +x side, in phase, so the two robots keep 2.4 m
# between their axles all the time and each laser sees the other during half of each lap. The
# areas the two footprints sweep while tracking do not overlap (the outer rear corner reaches
# 0.96 m from the centre), so they cannot touch even if one of them stops, and neither comes
# within the other's force-field zone (D = 0.7 m): the pair tests the wiring, not the avoidance.
# The first robot's scenario gives what the robots share: world (empty), profile and seed.
# Format reference: docs/scenario_format.md.
name: two_robots_0
description: "Two robots: circle r = 0.6 m around (0, 0); robot_1 runs the same 2.4 m beside it"
seed: 1
trajectory:
  type: circle
  center: [0.0, 0.0]
  radius: 0.6
  angular_rate: 0.6667157742618339   # 38.2 deg/s
  phase: 0.0
  duration: 28.272251308900522       # three laps
robot:
  theta: auto
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976      # 60 deg/s
  initial: {x: 0.0, y: 0.0, psi: 0.0, u: 0.0, omega: 0.0}
profile:
  name: lab
controller:
  preset: default      # never reverses; the paper's law as printed: --preset paper / preset:=paper
  theta: nominal
  period: 0.1
  # The two-robot rostest replays this run in-process with the law alone (no TrackerCore); with
  # the latency estimator on, that replica and the ROS loop adopt the latency at different
  # samples and part by 46 mm (the single-robot loop tests, runner against ROS through
  # TrackerCore, agree with it on). Off here until the replica runs the tracker core.
  estimate_latency: false
metrics:
  reach_threshold: 0.05
