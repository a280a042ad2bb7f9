# An overlay as pioneer_tracking_identify writes it (robot_launch.test): an identified theta
# (none of the named sets), which the scenario's nominal theta must give way to.
controller:
  model:
    theta1: 0.3037
    theta2: 0.2768
    theta3: -0.0004018
    theta4: 0.9835
    theta5: 0.003818
    theta6: 1.0725
