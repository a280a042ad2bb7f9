<!--
  The lab robot: the tracker on a real Pioneer 3-DX behind RosAria, with a SICK LMS200.
    roslaunch pioneer_tracking robot.launch with_rosaria:=true port:=/dev/ttyUSB0 \
        with_laser:=true laser_port:=/dev/ttyUSB1 scenario_file:=/path/scenario.yaml
  with_rosaria / with_laser start the drivers here (they are not in Debian: build RosAria against
  AriaCoda and sicktoolbox_wrapper from source, see the README); leave them false when the
  drivers run elsewhere (another launch, the robot's own PC, a simulator of the robot): then
  only the tracker and robot_state_publisher start, and `rosaria` (or pose_topic / cmd_vel_topic)
  and `scan_topic` name the driver's topics, `laser_frame` the frame its scans are stamped in.
  What a lab changes: scenario_file (a relative path is taken from the directory roslaunch was
  started in), overrides (KEY=VALUE into the scenario), overlay (e.g. the theta.yaml of
  pioneer_tracking_identify: it applies on top of the scenario), calibration (the file
  calibrate.launch writes; applied when it exists, "": none), anchor_at_robot, auto_start
  (false: the robot moves after `rosservice call /tracker/start`).
  No sim time here: /use_sim_time is false on the robot. docs/robot.md.
-->
<launch>
  <arg name="with_rosaria" default="false"/>
  <arg name="port" default="/dev/ttyUSB0"/>
  <!-- the RosAria node's name: its topics are /NAME/pose, /NAME/cmd_vel -->
  <arg name="rosaria" default="RosAria"/>
  <arg name="pose_topic" default="$(arg rosaria)/pose"/>
  <arg name="cmd_vel_topic" default="$(arg rosaria)/cmd_vel"/>
  <!-- RosAria's set-point ramps (m/s², rad/s²). The identified model (theta) asks for up to
       uc/theta1 ≈ 2.5 m/s² from rest; the firmware's usual 0.3 m/s² would make the robot follow
       an 8x slower response than the model the controller compensates. See the README. -->
  <arg name="trans_accel" default="2.5"/>
  <arg name="trans_decel" default="2.5"/>
  <arg name="rot_accel" default="5.0"/>
  <arg name="rot_decel" default="5.0"/>
  <arg name="with_laser" default="false"/>
  <arg name="laser_port" default="/dev/ttyUSB1"/>
  <arg name="laser_baud" default="38400"/>
  <!-- the laser driver's topic and the frame_id of its scans (the URDF's laser link is "laser") -->
  <arg name="scan_topic" default="scan"/>
  <arg name="laser_frame" default="laser"/>
  <arg name="scenario_file" default=""/>
  <!-- KEY=VALUE assignments merged into the scenario, e.g. "['controller.u_max=0.3']" -->
  <arg name="overrides" default="[]"/>
  <!-- "" keeps the scenario's controller.preset; the shipped scenarios use default (never
       reversing). paper reverses (the paper's symmetric limits): for simulation only. -->
  <arg name="preset" default=""/>
  <arg name="overlay" default=""/>
  <!-- the robot's calibration (calibrate.launch): θ and latency, applied when the file exists -->
  <arg name="calibration" default="$(env HOME)/.ros/pioneer_tracking/calibration.yaml"/>
  <!-- the trajectory starts at the robot, wherever the odometry frame put it -->
  <arg name="anchor_at_robot" default="true"/>
  <!-- false: the robot moves only after `rosservice call /tracker/start` (check first, then
       start); true: as soon as odometry and a scan have come -->
  <arg name="auto_start" default="false"/>
  <arg name="nodelet" default="false"/>

  <param name="/use_sim_time" value="false"/>
  <param name="robot_description" textfile="$(find pioneer_tracking)/urdf/pioneer3dx.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <group if="$(arg with_rosaria)">
    <node pkg="rosaria" type="RosAria" name="$(arg rosaria)" output="screen" required="true">
      <param name="port" value="$(arg port)"/>
      <param name="trans_accel" value="$(arg trans_accel)"/>
      <param name="trans_decel" value="$(arg trans_decel)"/>
      <param name="rot_accel" value="$(arg rot_accel)"/>
      <param name="rot_decel" value="$(arg rot_decel)"/>
    </node>
    <!-- the motors are off after connecting: switch them on once RosAria offers the service -->
    <node pkg="rosservice" type="rosservice" name="enable_motors"
          args="call --wait /$(arg rosaria)/enable_motors"/>
  </group>

  <group if="$(arg with_laser)">
    <node pkg="sicktoolbox_wrapper" type="sicklms" name="sicklms" output="screen">
      <param name="port" value="$(arg laser_port)"/>
      <param name="baud" value="$(arg laser_baud)"/>
      <param name="frame_id" value="$(arg laser_frame)"/>
      <remap from="scan" to="$(arg scan_topic)"/>
    </node>
  </group>

  <!-- (roslaunch ignores <remap> inside <include>: the topic names go in as arguments) -->
  <include file="$(find pioneer_tracking)/launch/tracker.launch">
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="overrides" value="$(arg overrides)"/>
    <arg name="preset" value="$(arg preset)"/>
    <arg name="overlay" value="$(arg overlay)"/>
    <arg name="calibration" value="$(arg calibration)"/>
    <arg name="nodelet" value="$(arg nodelet)"/>
    <arg name="pose_topic" value="$(arg pose_topic)"/>
    <arg name="cmd_vel_topic" value="$(arg cmd_vel_topic)"/>
    <arg name="scan_topic" value="$(arg scan_topic)"/>
    <arg name="laser_frame" value="$(arg laser_frame)"/>
    <arg name="anchor_at_robot" value="$(arg anchor_at_robot)"/>
    <arg name="start_on_odometry" value="$(arg auto_start)"/>
  </include>
</launch>
