<!-- One row of the fault table (docs/faults.md): simulator (lockstep, sim time, the circle under
     the lab profile) -> fault_injector -> tracker_node, checked by test_fault_rows, which also relays the odometry to the injector and the commands to the
     robot (so it knows which observation each command answers). Included by
     the test/ros/fault_*.test files, one per row. -->
<launch>
  <env name="ROS_HOSTNAME" value="localhost"/>
  <arg name="row"/>
  <arg name="faults" doc="fault_injector ~faults, e.g. ['pose:drop:8:10']"/>
  <arg name="expect" doc="stop | ride_through | recover | watchdog"/>
  <arg name="start"/>
  <arg name="end"/>
  <arg name="timeout" default="0.3" doc="[s] the tracker's timeout for this input"/>
  <arg name="stop_within" default="0.7" doc="[s] after start, the commands are zero"/>
  <include file="$(find pioneer_tracking)/launch/simulator.launch">
    <arg name="world_file" value=""/>
    <arg name="scenario" value="$(find pioneer_tracking)/config/scenarios/circle.yaml"/>
    <arg name="pace" value="lockstep"/>
    <!-- the tracker is silent during some faults: the simulator steps on after 0.2 s (wall) -->
    <arg name="lockstep_timeout" value="0.2"/>
    <arg name="profile" value="lab"/>
    <arg name="seed" value="3"/>
    <arg name="wait_for" value="[base_pose_ground_truth]"/>
  </include>
  <node pkg="pioneer_tracking" type="fault_injector" name="fault_injector" output="screen">
    <rosparam param="faults" subst_value="true">$(arg faults)</rosparam>
    <remap from="in/pose" to="checker/pose"/>
    <remap from="in/scan" to="scan"/>
    <remap from="out/pose" to="relay/pose"/>
    <remap from="out/scan" to="relay/scan"/>
  </node>
  <node pkg="pioneer_tracking" type="tracker_node" name="tracker" output="screen">
    <rosparam command="load" file="$(find pioneer_tracking)/config/tracker.yaml"/>
    <param name="scenario" value="$(find pioneer_tracking)/config/scenarios/circle.yaml"/>
    <remap from="RosAria/pose" to="relay/pose"/>
    <remap from="scan" to="relay/scan"/>
    <remap from="RosAria/cmd_vel" to="relay/cmd_vel"/>
  </node>
  <test test-name="fault_$(arg row)" pkg="pioneer_tracking" type="test_fault_rows" time-limit="240">
    <param name="expect" value="$(arg expect)"/>
    <param name="start" value="$(arg start)"/>
    <param name="end" value="$(arg end)"/>
    <param name="timeout" value="$(arg timeout)"/>
    <param name="stop_within" value="$(arg stop_within)"/>
  </test>
</launch>
