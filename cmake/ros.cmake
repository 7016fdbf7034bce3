# The catkin package: the core above plus the ROS nodes, messages and tests.
find_package(catkin REQUIRED COMPONENTS roscpp roslib std_msgs rosgraph_msgs message_generation)

add_message_files(DIRECTORY msg FILES ShaftSpeeds.msg ReferenceHorizon.msg ClutchTorque.msg
                  Transition.msg PolicyUpdate.msg)
add_service_files(DIRECTORY srv FILES ResetEpisode.srv SetPiGains.srv GetStatistics.srv
                  LoadPolicy.srv SetPolicy.srv GetLatency.srv)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ppo_tracking_core
  CATKIN_DEPENDS roscpp roslib std_msgs rosgraph_msgs message_runtime
  DEPENDS EIGEN3 CERES)

# `rosrun ppo_tracking fit_pi_gains` finds the headless tools in devel space.
set_target_properties(${PPO_TRACKING_TOOLS} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

# The node wrappers (src/nodes/*.cpp but the mains) and one executable per
# src/nodes/<name>_node.cpp, called <name>.
file(GLOB PPO_TRACKING_NODE_MAINS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/nodes/*_node.cpp)
file(GLOB PPO_TRACKING_ROS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/nodes/*.cpp)
list(REMOVE_ITEM PPO_TRACKING_ROS_SOURCES ${PPO_TRACKING_NODE_MAINS})
add_library(ppo_tracking_ros STATIC ${PPO_TRACKING_ROS_SOURCES})
target_include_directories(ppo_tracking_ros PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(ppo_tracking_ros PUBLIC ppo_tracking_core ${catkin_LIBRARIES})
add_dependencies(ppo_tracking_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
ppo_tracking_target_options(ppo_tracking_ros)

set(PPO_TRACKING_NODES "")
foreach(main ${PPO_TRACKING_NODE_MAINS})
  get_filename_component(main_name ${main} NAME_WE)
  string(REGEX REPLACE "_node$" "" node ${main_name})
  add_executable(ppo_tracking_${node} ${main})
  set_target_properties(ppo_tracking_${node} PROPERTIES OUTPUT_NAME ${node})
  target_link_libraries(ppo_tracking_${node} ppo_tracking_ros)
  ppo_tracking_target_options(ppo_tracking_${node})
  list(APPEND PPO_TRACKING_NODES ppo_tracking_${node})
endforeach()

# Benchmarks of the graph: one bench/ros_<name>.cpp each, a node called
# ros_<name> (started by bench/ros_*.launch); built, never run as tests.
file(GLOB PPO_TRACKING_ROS_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/ros_*.cpp)
foreach(source ${PPO_TRACKING_ROS_BENCH_SOURCES})
  get_filename_component(bench ${source} NAME_WE)
  add_executable(bench_${bench} ${source})
  set_target_properties(bench_${bench} PROPERTIES OUTPUT_NAME ${bench})
  target_link_libraries(bench_${bench} ppo_tracking_ros)
  ppo_tracking_target_options(bench_${bench})
endforeach()

if(CATKIN_ENABLE_TESTING)
  include(cmake/unit_tests.cmake)
  catkin_add_gtest(ppo_tracking_unit_tests ${PPO_TRACKING_UNIT_TEST_SOURCES}
                   WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(ppo_tracking_unit_tests ppo_tracking_core GTest::gtest_main)
  ppo_tracking_target_options(ppo_tracking_unit_tests)

  # The statistics and claim verdicts of docs/results (scripts/test_*.py).
  add_test(NAME python_result_scripts
           COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/scripts
                   -p "test_*.py")

  # launch/experiment.launch resolves, with every node it starts.
  find_package(roslaunch REQUIRED)
  foreach(controller pi oracle cppo gppo rppo)
    roslaunch_add_file_check(launch/experiment.launch controller:=${controller} record:=true
                             DEPENDENCIES ${PPO_TRACKING_NODES})
  endforeach()
  foreach(controller cppo gppo rppo)
    roslaunch_add_file_check(launch/experiment.launch controller:=${controller} mode:=train
                             DEPENDENCIES ${PPO_TRACKING_NODES})
  endforeach()

  # ppo_tracking_rostest(<node> <test>...): the gtest node test/ros/<node>.cpp,
  # run by each test/ros/<test>.test.
  find_package(rostest REQUIRED)
  function(ppo_tracking_rostest test_node first_test)
    add_rostest_gtest(${test_node} test/ros/${first_test}.test test/ros/${test_node}.cpp)
    target_link_libraries(${test_node} ppo_tracking_ros)
    add_dependencies(${test_node} ${PPO_TRACKING_NODES})
    ppo_tracking_target_options(${test_node})
    foreach(test ${ARGN})
      add_rostest(test/ros/${test}.test DEPENDENCIES ${test_node})
    endforeach()
  endfunction()
  ppo_tracking_rostest(graph_equality_test graph_equality_pi graph_equality_oracle
                       graph_equality_policy)
  ppo_tracking_rostest(plant_rejection_test plant_rejection)
  ppo_tracking_rostest(controller_rejection_test controller_rejection)
  ppo_tracking_rostest(policy_rejection_test policy_rejection)
  ppo_tracking_rostest(trainer_equality_test trainer_equality)
endif()
