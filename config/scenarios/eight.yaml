# The paper's eight (Section 3.3, Fig. 4): x = r sin(w t), y = r cos(w t / 2), r = 0.8 m,
# u_ref up to 0.3 m/s, w_r = 21.49 deg/s, To = 0.1 s, x0 = (0.5 m, 0, 0) for the controlled
# point. Paper's figure of merit: max error 60 mm "in the sharp turning parts" (experiment).
# Format reference: docs/scenario_format.md.
name: eight
description: "Paper Fig. 4: eight r = 0.8 m, w_r = 21.49 deg/s, from x0 = (0.5 m, 0, 0)"
trajectory:
  type: eight
  center: [0.0, 0.0]
  radius: 0.8
  angular_rate: 0.3750712562535814   # 21.49 deg/s
  duration: 67.00791065611912        # two eights
robot:
  theta: auto
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976      # 60 deg/s
  initial: {x: 0.5, y: 0.0, psi: 0.0, u: 0.0, omega: 0.0}
profile:
  name: ideal
controller:
  preset: default      # never reverses; the paper's law as printed: --preset paper / preset:=paper
  theta: nominal
  period: 0.1
metrics:
  reach_threshold: 0.05
