# The catkin package: the core above plus the ROS nodes, messages and tests.
find_package(catkin REQUIRED COMPONENTS roscpp std_msgs rosgraph_msgs message_generation)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ppo_tracking_core
  CATKIN_DEPENDS roscpp std_msgs rosgraph_msgs message_runtime
  DEPENDS EIGEN3 CERES)

if(CATKIN_ENABLE_TESTING)
  include(cmake/unit_tests.cmake)
  catkin_add_gtest(ppo_tracking_unit_tests ${PPO_TRACKING_UNIT_TEST_SOURCES}
                   WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(ppo_tracking_unit_tests ppo_tracking_core)
  ppo_tracking_target_options(ppo_tracking_unit_tests)
endif()
