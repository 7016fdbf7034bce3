<?xml version="1.0"?>
<package format="3">
  <name>ppo_tracking_downstream</name>
  <version>0.0.1</version>
  <description>A downstream package of the install test: builds against the installed core.</description>
  <maintainer email="ppo_tracking@example.org">ppo_tracking developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>ppo_tracking</depend>
</package>
