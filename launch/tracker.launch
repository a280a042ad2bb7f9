<!--
  The tracker alone (on the robot, or beside a simulator):
    roslaunch pioneer_tracking tracker.launch scenario_file:=/path/scenario.yaml
  Parameters: config/tracker.yaml (every one, with default, range and meaning), then
  scenario_file (its trajectory, controller and avoidance sections replace the controller/ and
  avoidance/ parameters), then the optional `overlay` file, loaded under ~overlay/: its keys
  (e.g. controller/model/theta1..6 from pioneer_tracking_identify) apply last, with or without a
  scenario. The robot's calibration file (calibrate.launch writes it; default
  ~/.ros/pioneer_tracking/calibration.yaml) applies before the overlay when it exists:
  calibration:="" uses none. nodelet:=true runs the same class as a nodelet in `manager` (started here unless
  start_manager:=false, e.g. to share a driver's manager).
  The topics: pose_topic (odometry in), cmd_vel_topic (commands out), scan_topic (the laser in);
  e.g. a RosAria node called robot: pose_topic:=robot/pose cmd_vel_topic:=robot/cmd_vel.
  tf_prefix:=robot_0 makes the tracker's frames robot_0/odom, robot_0/base_link, robot_0/laser
  (several robots: include this file inside the robot's <group ns>; docs/multi_robot.md).
-->
<launch>
  <arg name="scenario_file" default=""/>
  <!-- KEY=VALUE assignments merged into the scenario file, e.g. "['avoidance.method=dwa']" -->
  <arg name="overrides" default="[]"/>
  <!-- paper | default: replaces the scenario's controller.preset ("": the file's) -->
  <arg name="preset" default=""/>
  <arg name="overlay" default=""/>
  <!-- the robot's calibration (θ, latency) when the file exists; "": none -->
  <arg name="calibration" default="$(env HOME)/.ros/pioneer_tracking/calibration.yaml"/>
  <arg name="pose_topic" default="RosAria/pose"/>
  <arg name="cmd_vel_topic" default="RosAria/cmd_vel"/>
  <arg name="scan_topic" default="scan"/>
  <!-- the frame the scans are stamped in (the URDF's laser mount stands in until tf has it) -->
  <arg name="laser_frame" default="laser"/>
  <!-- true: the trajectory is shifted to start at the robot (a robot's odometry frame starts
       wherever the driver started; the scenario's robot.initial means nothing there) -->
  <arg name="anchor_at_robot" default="false"/>
  <!-- true: the trajectory starts at the first odometry once a scan has come; false: at the
       first one after `rosservice call /tracker/start` -->
  <arg name="start_on_odometry" default="true"/>
  <arg name="nodelet" default="false"/>
  <arg name="manager" default="tracker_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="tf_prefix" default=""/>

  <node unless="$(arg nodelet)" pkg="pioneer_tracking" type="tracker_node" name="tracker"
        output="screen">
    <remap from="RosAria/pose" to="$(arg pose_topic)"/>
    <remap from="RosAria/cmd_vel" to="$(arg cmd_vel_topic)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
    <rosparam command="load" file="$(find pioneer_tracking)/config/tracker.yaml"/>
    <param name="scenario" value="$(arg scenario_file)"/>
    <param name="scenario_preset" value="$(arg preset)"/>
    <rosparam param="scenario_overrides" subst_value="true">$(arg overrides)</rosparam>
    <param name="anchor_at_robot" value="$(arg anchor_at_robot)"/>
    <param name="start_on_odometry" value="$(arg start_on_odometry)"/>
    <param name="calibration" value="$(arg calibration)"/>
    <param if="$(eval tf_prefix == '')" name="laser_frame" value="$(arg laser_frame)"/>
    <param if="$(eval tf_prefix != '')" name="frame" value="$(arg tf_prefix)/odom"/>
    <param if="$(eval tf_prefix != '')" name="base_frame" value="$(arg tf_prefix)/base_link"/>
    <param if="$(eval tf_prefix != '')" name="laser_frame" value="$(arg tf_prefix)/$(arg laser_frame)"/>
    <rosparam if="$(eval overlay != '')" ns="overlay" command="load" file="$(arg overlay)"/>
  </node>

  <group if="$(arg nodelet)">
    <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)"
          args="manager" output="screen"/>
    <node pkg="nodelet" type="nodelet" name="tracker" output="screen"
          args="load pioneer_tracking/TrackerNodelet $(arg manager)">
      <remap from="RosAria/pose" to="$(arg pose_topic)"/>
      <remap from="RosAria/cmd_vel" to="$(arg cmd_vel_topic)"/>
      <remap from="scan" to="$(arg scan_topic)"/>
      <rosparam command="load" file="$(find pioneer_tracking)/config/tracker.yaml"/>
      <param name="scenario" value="$(arg scenario_file)"/>
      <param name="scenario_preset" value="$(arg preset)"/>
      <rosparam param="scenario_overrides" subst_value="true">$(arg overrides)</rosparam>
      <param name="anchor_at_robot" value="$(arg anchor_at_robot)"/>
      <param name="start_on_odometry" value="$(arg start_on_odometry)"/>
      <param name="calibration" value="$(arg calibration)"/>
      <param if="$(eval tf_prefix == '')" name="laser_frame" value="$(arg laser_frame)"/>
      <param if="$(eval tf_prefix != '')" name="frame" value="$(arg tf_prefix)/odom"/>
      <param if="$(eval tf_prefix != '')" name="base_frame" value="$(arg tf_prefix)/base_link"/>
      <param if="$(eval tf_prefix != '')" name="laser_frame" value="$(arg tf_prefix)/$(arg laser_frame)"/>
      <rosparam if="$(eval overlay != '')" ns="overlay" command="load" file="$(arg overlay)"/>
    </node>
  </group>
</launch>
