<?xml version="1.0"?>
<package format="3">
  <name>pioneer_tracking</name>
  <version>0.1.0</version>
  <description>
    Precise trajectory tracking for the Pioneer 3-DX with reactive avoidance of static and
    moving obstacles: the closed-form "linear algebra" controller built on the robot's identified
    dynamic model, and the "modified force field" of Scaglia, Rosales et al., Robotica 2009.
    A ROS-free core library (Eigen and the standard library only) with thin ROS nodes around it.
  </description>
  <maintainer email="pioneer-tracking@example.org">pioneer_tracking maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <!-- The ROS-free core: Eigen, and Ipopt for the NMPC baseline (src/core/nmpc.cpp). -->
  <depend>eigen</depend>
  <depend>coinor-libipopt-dev</depend>
  <!-- The scenario files and URDF geometry (pioneer_tracking_io, outside the core). -->
  <depend>yaml-cpp</depend>
  <depend>urdfdom</depend>

  <!-- The ROS nodes. -->
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>rosgraph_msgs</depend>
  <depend>rosbag</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <!-- robot.launch switches RosAria's motors on with `rosservice call` (std_srvs/Empty from
       Python: python3-std-srvs); sim.launch rviz:=true / dump:=true start RViz. -->
  <exec_depend>rosservice</exec_depend>
  <exec_depend>rviz</exec_depend>

  <!-- Tests and checks run by `make run_tests` (see scripts/test.sh). -->
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>python3-catkin-lint</test_depend>
  <test_depend>clang-format</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
