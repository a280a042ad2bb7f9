<!--
  Calibration in one command: the robot drives a safe excitation (speed steps and turns, forward
  only) inside a small box ahead of it, with the laser's stop zone active; θ and the actuation
  latency are identified from the run, and a trusted result is written to `output`, the file the
  tracker applies at its next start (tracker.launch / robot.launch calibration:=, same default).
  On the robot (the drivers as in robot.launch; docs/robot.md "Calibration in one command"):
    roslaunch pioneer_tracking calibrate.launch with_rosaria:=true port:=/dev/ttyUSB0 \
        with_laser:=true laser_port:=/dev/ttyUSB1
  Against our simulator (sim time, lockstep; the plant of scenario_file):
    roslaunch pioneer_tracking calibrate.launch sim:=true scenario:=calibrate_fast
  The launch ends when the calibration does (report in the log; the run's log beside output).
-->
<launch>
  <arg name="sim" default="false"/>
  <!-- sim:=true: the simulated robot's scenario (its plant, profile and world; not its
       trajectory) -->
  <arg name="scenario" default="calibrate_fast"/>
  <arg name="scenario_file" default="$(find pioneer_tracking)/config/scenarios/$(arg scenario).yaml"/>
  <arg name="overrides" default="[]"/>
  <arg name="profile" default=""/>
  <arg name="seed" default="-1"/>
  <arg name="pace" default="lockstep"/>
  <!-- where a trusted result goes (an untrusted one writes nothing) and the run's log
       ("": calibration_log.csv beside output) -->
  <arg name="output" default="$(env HOME)/.ros/pioneer_tracking/calibration.yaml"/>
  <arg name="log" default=""/>
  <!-- [s] the robot stands this long after odometry and a scan have come, then moves -->
  <arg name="start_delay" default="3"/>
  <!-- [s] of excitation; [m] the box's side (it begins at the robot and extends ahead of it) -->
  <arg name="duration" default="90"/>
  <arg name="box_size" default="1.5"/>
  <!-- [m] a laser return this close ahead of the robot's front stops the run -->
  <arg name="stop_distance" default="0.3"/>
  <!-- the launch ends with the calibration (false: a test goes on after it) -->
  <arg name="required" default="true"/>
  <!-- the robot's drivers, as in robot.launch (sim:=false) -->
  <arg name="with_rosaria" default="false"/>
  <arg name="port" default="/dev/ttyUSB0"/>
  <arg name="rosaria" default="RosAria"/>
  <arg name="pose_topic" default="$(arg rosaria)/pose"/>
  <arg name="cmd_vel_topic" default="$(arg rosaria)/cmd_vel"/>
  <!-- calibrate at the set-point ramps you will track with (the identified θ includes them) -->
  <arg name="trans_accel" default="2.5"/>
  <arg name="trans_decel" default="2.5"/>
  <arg name="rot_accel" default="5.0"/>
  <arg name="rot_decel" default="5.0"/>
  <arg name="with_laser" default="false"/>
  <arg name="laser_port" default="/dev/ttyUSB1"/>
  <arg name="laser_baud" default="38400"/>
  <arg name="scan_topic" default="scan"/>
  <arg name="laser_frame" default="laser"/>

  <group if="$(arg sim)">
    <include file="$(find pioneer_tracking)/launch/simulator.launch">
      <arg name="world_file" value=""/>
      <arg name="scenario" value="$(arg scenario_file)"/>
      <arg name="overrides" value="$(arg overrides)"/>
      <arg name="pace" value="$(arg pace)"/>
      <arg name="profile" value="$(arg profile)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="duration" value="0"/>
      <arg name="required" value="false"/>
    </include>
  </group>

  <group unless="$(arg sim)">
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
  </group>

  <node pkg="pioneer_tracking" type="calibrate_node" name="calibrate" output="screen"
        required="$(arg required)">
    <remap from="RosAria/pose" to="$(arg pose_topic)"/>
    <remap from="RosAria/cmd_vel" to="$(arg cmd_vel_topic)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
    <rosparam command="load" file="$(find pioneer_tracking)/config/calibrate.yaml"/>
    <param name="output" value="$(arg output)"/>
    <param name="log" value="$(arg log)"/>
    <param name="start_delay" type="double" value="$(arg start_delay)"/>
    <param name="stop_distance" type="double" value="$(arg stop_distance)"/>
    <param name="excitation/duration" type="double" value="$(arg duration)"/>
    <param name="excitation/box_size" type="double" value="$(arg box_size)"/>
  </node>
</launch>
