<?xml version="1.0"?>
<!--
  Pioneer 3-DX with a SICK LMS200: the single source of the robot's geometry for the simulator
  and the tracker (footprint, laser mount, wheel separation and radius; read through urdfdom by
  include/pioneer_tracking/io/robot_description.hpp) and for robot_state_publisher / RViz.

  Geometry (from ARIA's p3dx-sh.p): the footprint is base_link's <collision> box,
  0.511 m long (0.210 m ahead of the wheel axle, 0.301 m behind), 0.425 m wide; wheels of radius
  0.0975 m (195 mm tyres), 0.33 m apart (the wheel joints, the wheels' <collision> cylinders); the
  LMS200's scan centre 0.02 m ahead of the axle centre, 0.31 m above it (the laser joint). These
  are what the code reads; nothing else here is geometry for it.
  The <visual> elements only draw the robot (RViz): the red chassis between the wheels under a
  red top plate notched for the tyres, black bumpers front and rear (together spanning the footprint's length), two
  black tyres on grey hubs, the rear caster wheel in its fork, and the blue LMS200 on its bracket
  on the top plate, its black scanning window at the scan plane. Heights: the ground is 0.0975 m
  below base_link, the top plate 0.237 m above the ground.
  base_link is the wheel-axle centre at wheel-axle height, x forward (REP 103), the frame
  RosAria's odometry reports. Plain URDF: Debian has no xacro.
-->
<robot name="pioneer3dx">
  <material name="red"><color rgba="0.78 0.08 0.08 1.0"/></material>
  <material name="dark_red"><color rgba="0.55 0.05 0.05 1.0"/></material>
  <material name="black"><color rgba="0.08 0.08 0.08 1.0"/></material>
  <material name="grey"><color rgba="0.55 0.55 0.58 1.0"/></material>
  <material name="sick_blue"><color rgba="0.22 0.42 0.72 1.0"/></material>

  <link name="base_link">
    <!-- chassis between the wheels: x -0.24..0.15, 0.26 wide, 0.06 above the ground to the plate -->
    <visual>
      <origin xyz="-0.045 0 0.0400" rpy="0 0 0"/>
      <geometry><box size="0.39 0.26 0.155"/></geometry>
      <material name="dark_red"/>
    </visual>
    <!-- top plate, its top 0.237 m above the ground: 0.38 wide ahead of and behind the wheels
         (x 0.105..0.18, -0.27..-0.105), 0.27 wide between them (the notches the tyres show in) -->
    <visual>
      <origin xyz="0.1425 0 0.1295" rpy="0 0 0"/>
      <geometry><box size="0.075 0.38 0.02"/></geometry>
      <material name="red"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.1295" rpy="0 0 0"/>
      <geometry><box size="0.21 0.27 0.02"/></geometry>
      <material name="red"/>
    </visual>
    <visual>
      <origin xyz="-0.1875 0 0.1295" rpy="0 0 0"/>
      <geometry><box size="0.165 0.38 0.02"/></geometry>
      <material name="red"/>
    </visual>
    <!-- bumpers: front x 0.18..0.21, rear x -0.301..-0.27 (the footprint's ends) -->
    <visual>
      <origin xyz="0.195 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.03 0.38 0.09"/></geometry>
      <material name="black"/>
    </visual>
    <visual>
      <origin xyz="-0.2855 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.031 0.38 0.09"/></geometry>
      <material name="black"/>
    </visual>
    <!-- the footprint (what the simulator collides and the tracker's stop zone measures from) -->
    <collision>
      <origin xyz="-0.0455 0 0.0975" rpy="0 0 0"/>
      <geometry><box size="0.511 0.425 0.237"/></geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0975" length="0.047"/></geometry>
      <material name="black"/>
    </visual>
    <visual>
      <origin xyz="0 0.002 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.05"/></geometry>
      <material name="grey"/>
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
      <geometry><cylinder radius="0.0975" length="0.047"/></geometry>
      <material name="black"/>
    </visual>
    <visual>
      <origin xyz="0 -0.002 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.05"/></geometry>
      <material name="grey"/>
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

  <!-- the rear caster: a 75 mm wheel on the ground in a fork under the chassis -->
  <link name="caster">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.03"/></geometry>
      <material name="black"/>
    </visual>
    <visual>
      <origin xyz="0.01 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.06 0.045 0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster"/>
    <origin xyz="-0.2 0 -0.06" rpy="0 0 0"/>
  </joint>

  <!-- the LMS200 (0.156 deep, 0.155 wide, 0.185 tall): its frame is the scan centre; the housing
       reaches 0.13 below the scan plane and 0.055 above it, on a 0.04 m bracket on the plate -->
  <link name="laser">
    <visual>
      <origin xyz="-0.01 0 -0.0375" rpy="0 0 0"/>
      <geometry><box size="0.156 0.155 0.185"/></geometry>
      <material name="sick_blue"/>
    </visual>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.06"/></geometry>
      <material name="black"/>
    </visual>
    <visual>
      <origin xyz="-0.01 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.12 0.13 0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser"/>
    <origin xyz="0.02 0 0.31" rpy="0 0 0"/>
  </joint>
</robot>
