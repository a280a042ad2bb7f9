# The paper's eight on a loaded robot behind a jittering driver (latency 100 +- 20 ms), tracked by
# the paper's law without reversing, with latency compensation (100 ms) and online identification
# of theta (what the README's latency table measures).
# The controller starts from the nominal theta; the plant is the loaded one.
#   roslaunch pioneer_tracking sim.launch scenario:=eight_adaptive
#   pioneer_tracking_run config/scenarios/eight_adaptive.yaml
name: eight_adaptive
description: "Paper Fig. 4 eight, loaded plant, lab_jitter, latency compensation + online theta"
trajectory:
  type: eight
  center: [0.0, 0.0]
  radius: 0.8
  angular_rate: 0.3750712562535814   # 21.49 deg/s
  duration: 100.51186598417868       # three eights
robot:
  theta: loaded
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976      # 60 deg/s
  initial: {x: 0.5, y: 0.0, psi: 0.0, u: 0.0, omega: 0.0}
  laser: {enabled: false}
profile:
  name: lab_jitter
controller:
  preset: paper            # the paper's law (the online theta's own demonstration) ...
  allow_reverse: false     # ... without reversing, as every shipped scenario
  theta: nominal
  period: 0.1
  latency: 0.1
  adaptive: true
metrics:
  reach_threshold: 0.05
