<!--
  The simulator alone: simulator_node + robot_state_publisher, headless.
    roslaunch pioneer_tracking simulator.launch world:=corridor
  Topics (relative to `ns`): RosAria/cmd_vel in; RosAria/pose, scan, base_pose_ground_truth,
  obstacles, collisions, /clock out. See the README, "simulator_node".
-->
<launch>
  <!-- a world in config/worlds (room, corridor, empty), or world_file:=/path/to/world.yaml -->
  <arg name="world" default="room"/>
  <arg name="world_file" default="$(find pioneer_tracking)/config/worlds/$(arg world).yaml"/>
  <!-- (world_file:="" keeps the scenario's own world) -->
  <!-- optional scenario file: plant, profile, laser, seed, initial state (and its own world) -->
  <arg name="scenario" default=""/>
  <!-- KEY=VALUE assignments merged into the scenario file, e.g. "['robot.theta=loaded']" -->
  <arg name="overrides" default="[]"/>
  <!-- realtime | factor (rate_factor x real time) | fast | lockstep (waits for each command) -->
  <arg name="pace" default="realtime"/>
  <arg name="rate_factor" default="10.0"/>
  <!-- lockstep: wall seconds to wait for the controller's command before stepping on -->
  <arg name="lockstep_timeout" default="1.0"/>
  <!-- sim seconds to run, then stop (0: until killed; -1: the scenario's duration) -->
  <arg name="duration" default="0"/>
  <!-- when set: write truth.csv and summary.json (tracking metrics) there at the end -->
  <arg name="results_dir" default=""/>
  <arg name="profile" default=""/>
  <arg name="plant" default=""/>
  <!-- paper | default: replaces the scenario's controller.preset ("": the file's) -->
  <arg name="preset" default=""/>
  <arg name="seed" default="-1"/>
  <arg name="ns" default="/"/>
  <!-- lockstep: topics that must have a subscriber before t = 0, e.g. "[base_pose_ground_truth]" -->
  <arg name="wait_for" default="[]"/>
  <!-- the launch ends when the simulator does (false: a test reads its results first) -->
  <arg name="required" default="true"/>

  <!-- The simulator is the clock: everything in this launch runs on sim time. -->
  <param name="/use_sim_time" value="true"/>

  <group ns="$(arg ns)">
    <param name="robot_description" textfile="$(find pioneer_tracking)/urdf/pioneer3dx.urdf"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
    <node pkg="pioneer_tracking" type="simulator_node" name="simulator" output="screen"
          required="$(arg required)">
      <param name="world" value="$(arg world_file)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <rosparam param="scenario_overrides" subst_value="true">$(arg overrides)</rosparam>
      <param name="pace" value="$(arg pace)"/>
      <param name="rate_factor" value="$(arg rate_factor)"/>
      <param name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
      <param name="duration" value="$(arg duration)"/>
      <param name="profile" value="$(arg profile)"/>
      <param name="plant" value="$(arg plant)"/>
      <param name="scenario_preset" value="$(arg preset)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="results_dir" value="$(arg results_dir)"/>
      <rosparam param="wait_for" subst_value="true">$(arg wait_for)</rosparam>
    </node>
  </group>
</launch>
