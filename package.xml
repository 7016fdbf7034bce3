<?xml version="1.0"?>
<package format="2">
  <name>ppo_tracking</name>
  <version>0.1.0</version>
  <description>
    Controller-in-the-loop simulation of clutch drive-train tracking control with PPO agents
    that see future reference values (Mayer et al.), a Ceres-fitted PI baseline and a
    model-based preview oracle.
  </description>
  <maintainer email="ppo_tracking@example.org">ppo_tracking developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>eigen</depend>
  <depend>ceres-solver</depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
