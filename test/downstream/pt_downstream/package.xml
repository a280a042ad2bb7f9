<?xml version="1.0"?>
<package format="3">
  <name>pt_downstream</name>
  <version>0.0.0</version>
  <description>Test fixture: another package that links pioneer_tracking's core controller.</description>
  <maintainer email="pioneer-tracking@example.org">pioneer_tracking maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>pioneer_tracking</depend>
</package>
