# A calibration file as calibrate_node writes it (test_param_faults: read without a scenario).
controller:
  latency: 0.3
  latency_max: 0.3
  model:
    theta1: 0.0991158
    theta2: 0.0997273
    theta3: 0.00235886
    theta4: 1.00398
    theta5: -0.0153856
    theta6: 1.09248
calibration:
  latency_samples: 3
  period: 0.1
  trusted: true
  summary: "latency 3 samples (clear), theta1 0.0991 s (+-4 %), theta2 0.0997 s (+-1 %): trusted"
  source: "calibrate_node (config/scenarios/calibrate_fast.yaml in the simulator)"
  written: "2026-12-17T03:27:31Z"
