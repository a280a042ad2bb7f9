<!--
  Simulator + tracker + robot_state_publisher, headless, on sim time:
    roslaunch pioneer_tracking sim.launch scenario:=circle
  `scenario` names config/scenarios/NAME.yaml (world, trajectory, profile, controller); the run
  ends when the trajectory does (duration:=-1) and, with results_dir set, the simulator writes the
  ground truth (truth.csv) and the tracking summary (summary.json) there.
  Two robots in one world, each with its own tracker (launch/sim_multi.launch; docs/multi_robot.md):
    roslaunch pioneer_tracking sim.launch scenario_set:=two_robots
  `scenario_set` names config/scenarios/NAME/ with robot_0.yaml and robot_1.yaml; it replaces
  `scenario` (rviz, dump and record are for the single robot).
-->
<launch>
  <arg name="scenario" default="circle"/>
  <arg name="scenario_file" default="$(find pioneer_tracking)/config/scenarios/$(arg scenario).yaml"/>
  <!-- KEY=VALUE assignments merged into the scenario file for the simulator and the tracker alike,
       as the runner's set option: overrides:="['avoidance.method=dwa', 'controller.k_x=0.8']" -->
  <arg name="overrides" default="[]"/>
  <arg name="pace" default="lockstep"/>
  <arg name="lockstep_timeout" default="1.0"/>
  <arg name="profile" default=""/>
  <arg name="plant" default=""/>
  <!-- paper | default: replaces the scenario's controller.preset for the simulator and the tracker
       ("": the file's; the shipped scenarios use default, which never reverses). preset:=paper
       reproduces the paper's law as printed, with its symmetric limits |u| <= u_max (reversing). -->
  <arg name="preset" default=""/>
  <arg name="seed" default="-1"/>
  <!-- sim seconds; -1: the scenario's duration; 0: until killed -->
  <arg name="duration" default="-1"/>
  <arg name="results_dir" default=""/>
  <arg name="nodelet" default="false"/>
  <arg name="overlay" default=""/>
  <!-- a calibration file for the tracker (calibrate.launch sim:=true output:=FILE); "": none
       (a simulated run does not use the robot's ~/.ros calibration unless told) -->
  <arg name="calibration" default=""/>
  <!-- rviz:=true opens config/pioneer_tracking.rviz (needs a display; see scripts/rviz_dump.sh) -->
  <arg name="rviz" default="false"/>
  <!-- dump:=true: RViz headless (Xvfb, software GL), snapshots into dump_dir (rviz_end.png at the
       end, and every dump_every wall seconds when > 0); for a framed view use scripts/rviz_dump.sh -->
  <arg name="dump" default="false"/>
  <arg name="dump_dir" default="$(env HOME)/.ros/rviz_dump"/>
  <arg name="dump_every" default="0"/>
  <!-- record:=true writes a rosbag of what a run is judged by (see the README) -->
  <arg name="record" default="false"/>
  <arg name="bag" default="$(env HOME)/.ros/pioneer_tracking_$(arg scenario).bag"/>
  <!-- lockstep: wait for these subscribers before t = 0 (the recorder, when recording) -->
  <arg name="wait_for" default="$(eval '[base_pose_ground_truth]' if arg('record') else '[]')"/>
  <arg name="rviz_config" default="$(find pioneer_tracking)/config/pioneer_tracking.rviz"/>
  <!-- several robots: a directory config/scenarios/NAME/ (robot_0.yaml, robot_1.yaml) -->
  <arg name="scenario_set" default=""/>
  <!-- false: the launch goes on after the simulator ends (a test reads its results) -->
  <arg name="required" default="true"/>

  <include if="$(eval scenario_set != '')" file="$(find pioneer_tracking)/launch/sim_multi.launch">
    <arg name="scenario_set" value="$(arg scenario_set)"/>
    <arg name="pace" value="$(arg pace)"/>
    <arg name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="plant" value="$(arg plant)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="results_dir" value="$(arg results_dir)"/>
    <arg name="nodelet" value="$(arg nodelet)"/>
    <arg name="overlay" value="$(arg overlay)"/>
    <arg name="preset" value="$(arg preset)"/>
    <arg name="wait_for" value="$(arg wait_for)"/>
  </include>

  <group if="$(eval scenario_set == '')">
    <include file="$(find pioneer_tracking)/launch/simulator.launch">
      <arg name="world_file" value=""/>
      <arg name="scenario" value="$(arg scenario_file)"/>
      <arg name="overrides" value="$(arg overrides)"/>
      <arg name="pace" value="$(arg pace)"/>
      <arg name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
      <arg name="profile" value="$(arg profile)"/>
      <arg name="plant" value="$(arg plant)"/>
      <arg name="preset" value="$(arg preset)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="duration" value="$(arg duration)"/>
      <arg name="results_dir" value="$(arg results_dir)"/>
      <arg name="wait_for" value="$(arg wait_for)"/>
      <arg name="required" value="$(arg required)"/>
    </include>
    <include file="$(find pioneer_tracking)/launch/tracker.launch">
      <arg name="scenario_file" value="$(arg scenario_file)"/>
      <arg name="overrides" value="$(arg overrides)"/>
      <arg name="preset" value="$(arg preset)"/>
      <arg name="nodelet" value="$(arg nodelet)"/>
      <arg name="overlay" value="$(arg overlay)"/>
      <arg name="calibration" value="$(arg calibration)"/>
    </include>
    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
    <node if="$(arg dump)" pkg="rviz" type="rviz" name="rviz_dump" args="-d $(arg rviz_config)"
          launch-prefix="bash $(find pioneer_tracking)/scripts/rviz_headless.sh">
      <env name="PT_DUMP_DIR" value="$(arg dump_dir)"/>
      <env name="PT_DUMP_EVERY" value="$(arg dump_every)"/>
    </node>
    <node if="$(arg record)" pkg="rosbag" type="record" name="recorder"
          args="-O $(arg bag) /clock /tf /tf_static /RosAria/pose /RosAria/cmd_vel /scan
                /base_pose_ground_truth /tracker/status /collisions /obstacles /joint_states"/>
  </group>
</launch>
