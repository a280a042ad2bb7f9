<!--
  Two robots in one world: one simulator_node (one core Simulator, one /clock, lockstep waits for
  both trackers), and per robot a namespace with its URDF, robot_state_publisher (tf_prefix) and
  tracker:
    roslaunch pioneer_tracking sim.launch scenario_set:=two_robots
    roslaunch pioneer_tracking sim_multi.launch scenario_set:=two_robots   (the same)
  `scenario_set` names config/scenarios/NAME/ holding robot_0.yaml and robot_1.yaml (or give
  scenario_0 / scenario_1). Topics /robot_N/RosAria/cmd_vel, /robot_N/RosAria/pose, /robot_N/scan,
  /robot_N/base_pose_ground_truth, /robot_N/joint_states, /robot_N/collisions, /robot_N/tracker/*;
  frames robot_N/odom, robot_N/base_link, robot_N/laser under a common map. See the README,
  "Several robots".
-->
<launch>
  <arg name="scenario_set" default="two_robots"/>
  <arg name="scenario_dir" default="$(find pioneer_tracking)/config/scenarios/$(arg scenario_set)"/>
  <arg name="scenario_0" default="$(arg scenario_dir)/robot_0.yaml"/>
  <arg name="scenario_1" default="$(arg scenario_dir)/robot_1.yaml"/>
  <arg name="pace" default="lockstep"/>
  <arg name="lockstep_timeout" default="1.0"/>
  <arg name="profile" default=""/>
  <arg name="plant" default=""/>
  <arg name="seed" default="-1"/>
  <!-- sim seconds; -1: the longest scenario's duration; 0: until killed -->
  <arg name="duration" default="-1"/>
  <!-- when set: DIR/robot_0/{truth.csv,summary.json}, DIR/robot_1/... -->
  <arg name="results_dir" default=""/>
  <arg name="nodelet" default="false"/>
  <arg name="overlay" default=""/>
  <!-- lockstep: wait for these subscribers (on every robot's topic) before t = 0 -->
  <arg name="wait_for" default="[]"/>
  <!-- paper | default: replaces every scenario's controller.preset ("": each file's) -->
  <arg name="preset" default=""/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="pioneer_tracking" type="simulator_node" name="simulator" output="screen"
        required="true">
    <rosparam param="robots">[robot_0, robot_1]</rosparam>
    <param name="robot_0/scenario" value="$(arg scenario_0)"/>
    <param name="robot_1/scenario" value="$(arg scenario_1)"/>
    <param name="pace" value="$(arg pace)"/>
    <param name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="profile" value="$(arg profile)"/>
    <param name="plant" value="$(arg plant)"/>
    <param name="scenario_preset" value="$(arg preset)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <rosparam param="wait_for" subst_value="true">$(arg wait_for)</rosparam>
  </node>

  <group ns="robot_0">
    <param name="robot_description" textfile="$(find pioneer_tracking)/urdf/pioneer3dx.urdf"/>
    <!-- Debian's robot_state_publisher 1.15.2 has tf_prefix again (ros/robot_state_publisher#169):
         robot_0/base_link -> robot_0/laser etc. from the unprefixed URDF -->
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <param name="tf_prefix" value="robot_0"/>
    </node>
    <include file="$(find pioneer_tracking)/launch/tracker.launch">
      <arg name="scenario_file" value="$(arg scenario_0)"/>
      <arg name="nodelet" value="$(arg nodelet)"/>
      <arg name="overlay" value="$(arg overlay)"/>
      <arg name="calibration" value=""/>
      <arg name="preset" value="$(arg preset)"/>
      <arg name="tf_prefix" value="robot_0"/>
    </include>
  </group>

  <group ns="robot_1">
    <param name="robot_description" textfile="$(find pioneer_tracking)/urdf/pioneer3dx.urdf"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <param name="tf_prefix" value="robot_1"/>
    </node>
    <include file="$(find pioneer_tracking)/launch/tracker.launch">
      <arg name="scenario_file" value="$(arg scenario_1)"/>
      <arg name="nodelet" value="$(arg nodelet)"/>
      <arg name="overlay" value="$(arg overlay)"/>
      <arg name="calibration" value=""/>
      <arg name="preset" value="$(arg preset)"/>
      <arg name="tf_prefix" value="robot_1"/>
    </include>
  </group>
</launch>
