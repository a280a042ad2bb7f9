<?xml version="1.0"?>
<!--
  Pioneer 3-DX with a SICK LMS200: the single source of the robot's geometry for the simulator
  (footprint, laser mount, wheel separation; read through urdfdom by include/pioneer_tracking/io/
  robot_description.hpp) and for robot_state_publisher / RViz.

  Dimensions (interfaces.md, from ARIA's p3dx-sh.p): body 0.511 m long (0.210 m ahead of the
  wheel axle, 0.301 m behind), 0.425 m wide; wheels of radius 0.0975 m (195 mm tyres), 0.33 m
  apart; caster behind; the LMS200 0.02 m ahead of the axle centre. base_link is the wheel-axle
  centre on the ground plane's projection at wheel-axle height, x forward (REP 103), the frame
  RosAria's odometry reports. Plain URDF: Debian has no xacro.
-->
<robot name="pioneer3dx">
  <material name="red"><color rgba="0.75 0.1 0.1 1.0"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1.0"/></material>
  <material name="blue"><color rgba="0.1 0.2 0.7 1.0"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="-0.0455 0 0.0975" rpy="0 0 0"/>
      <geometry><box size="0.511 0.425 0.237"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="-0.0455 0 0.0975" rpy="0 0 0"/>
      <geometry><box size="0.511 0.425 0.237"/></geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0975" length="0.05"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0975" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.165 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="right_wheel">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0975" length="0.05"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0975" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.165 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="caster">
    <visual>
      <geometry><sphere radius="0.0375"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster"/>
    <origin xyz="-0.2 0 -0.06" rpy="0 0 0"/>
  </joint>

  <link name="laser">
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.156 0.155 0.185"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser"/>
    <origin xyz="0.02 0 0.31" rpy="0 0 0"/>
  </joint>
</robot>
