# The paper's circle (Section 3.3, Fig. 3): x = r cos(w t), y = r sin(w t), r = 0.6 m,
# u_ref = 0.4 m/s, w_r = 38.2 deg/s, To = 0.1 s, x0 = 0 (the controlled point starts at the
# centre, 0.6 m from the reference). Paper's figure of merit: max error 20 mm (experiment).
# Format reference: docs/scenario_format.md.
name: circle
description: "Paper Fig. 3: circle r = 0.6 m at 0.4 m/s from x0 = 0"
trajectory:
  type: circle
  center: [0.0, 0.0]
  radius: 0.6
  angular_rate: 0.6667157742618339   # 38.2 deg/s
  phase: 0.0
  duration: 28.272251308900522       # three laps
robot:
  theta: auto          # the profile decides: ideal -> nominal, lab -> laser
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976      # 60 deg/s
  initial: {x: 0.0, y: 0.0, psi: 0.0, u: 0.0, omega: 0.0}
profile:
  name: ideal
controller:
  preset: default      # never reverses; the paper's law as printed: --preset paper / preset:=paper
  theta: nominal
  period: 0.1
metrics:
  reach_threshold: 0.05
