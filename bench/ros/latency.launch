<!--
  The ROS end-to-end latency benchmark (scripts/bench_ros.sh runs it; wall time, not sim time):
  the probe (pioneer_tracking/LatencyProbe, src/ros/latency_probe.cpp) simulates the robot and
  measures odometry published -> cmd_vel received.
    mode:=node     tracker_node as its own process, the probe as another (nodelet standalone)
    mode:=nodelet  TrackerNodelet and the probe in one nodelet manager (intra-process)
    relay:=true    no tracker: a relay answers each odometry at once (the transport's share)
    overrides:="['controller.method=nmpc']"  scenario KEY=VALUE overrides for the tracker
  The run ends when the probe has its cycles (it is required: roslaunch then stops the rest).
-->
<launch>
  <arg name="mode" default="node"/>
  <arg name="relay" default="false"/>
  <arg name="cycles" default="2000"/>
  <arg name="warmup" default="20"/>
  <arg name="rate" default="10"/>
  <arg name="output" default=""/>
  <arg name="overrides" default="[]"/>
  <arg name="manager_prefix" default=""/>
  <arg name="scenario_file" default="$(find pioneer_tracking)/bench/ros/latency.yaml"/>
  <param name="/use_sim_time" value="false"/>
  <param name="robot_description" textfile="$(find pioneer_tracking)/urdf/pioneer3dx.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <group if="$(eval mode == 'node')">
    <node pkg="nodelet" type="nodelet" name="probe" args="standalone pioneer_tracking/LatencyProbe"
          required="true" output="screen">
      <param name="scenario" value="$(arg scenario_file)"/>
      <param name="cycles" value="$(arg cycles)"/>
      <param name="warmup" value="$(arg warmup)"/>
      <param name="rate" value="$(arg rate)"/>
      <param name="output" value="$(arg output)"/>
    </node>
    <node if="$(arg relay)" pkg="nodelet" type="nodelet" name="relay"
          args="standalone pioneer_tracking/LatencyProbe">
      <param name="relay" value="true"/>
    </node>
    <node unless="$(arg relay)" pkg="pioneer_tracking" type="tracker_node" name="tracker">
      <rosparam command="load" file="$(find pioneer_tracking)/config/tracker.yaml"/>
      <param name="scenario" value="$(arg scenario_file)"/>
      <rosparam param="scenario_overrides" subst_value="true">$(arg overrides)</rosparam>
    </node>
  </group>

  <group if="$(eval mode == 'nodelet')">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" required="true"
          output="screen" launch-prefix="$(arg manager_prefix)"/>
    <node pkg="nodelet" type="nodelet" name="probe" args="load pioneer_tracking/LatencyProbe manager">
      <param name="scenario" value="$(arg scenario_file)"/>
      <param name="cycles" value="$(arg cycles)"/>
      <param name="warmup" value="$(arg warmup)"/>
      <param name="rate" value="$(arg rate)"/>
      <param name="output" value="$(arg output)"/>
    </node>
    <node if="$(arg relay)" pkg="nodelet" type="nodelet" name="relay"
          args="load pioneer_tracking/LatencyProbe manager">
      <param name="relay" value="true"/>
    </node>
    <node unless="$(arg relay)" pkg="nodelet" type="nodelet" name="tracker"
          args="load pioneer_tracking/TrackerNodelet manager">
      <rosparam command="load" file="$(find pioneer_tracking)/config/tracker.yaml"/>
      <param name="scenario" value="$(arg scenario_file)"/>
      <rosparam param="scenario_overrides" subst_value="true">$(arg overrides)</rosparam>
    </node>
  </group>
</launch>
