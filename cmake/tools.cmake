# Headless command-line tools: one main each in src/tools/, sharing the
# option parsing of src/tools/support/ (not part of the core library).
file(GLOB PPO_TRACKING_TOOL_SUPPORT_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/tools/support/*.cpp)
add_library(ppo_tracking_tool_support STATIC ${PPO_TRACKING_TOOL_SUPPORT_SOURCES})
target_include_directories(ppo_tracking_tool_support PUBLIC ${PROJECT_SOURCE_DIR}/src/tools)
find_package(CLI11 2.1 REQUIRED)
target_link_libraries(ppo_tracking_tool_support PUBLIC ppo_tracking_core CLI11::CLI11)
ppo_tracking_target_options(ppo_tracking_tool_support)

file(GLOB PPO_TRACKING_TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tools/*.cpp)
set(PPO_TRACKING_TOOLS "")
foreach(source ${PPO_TRACKING_TOOL_SOURCES})
  get_filename_component(tool ${source} NAME_WE)
  add_executable(${tool} ${source})
  target_link_libraries(${tool} ppo_tracking_tool_support)
  ppo_tracking_target_options(${tool})
  list(APPEND PPO_TRACKING_TOOLS ${tool})
endforeach()

# Benchmarks: one source file each in bench/, built but never run as tests
# (bench/ros_*.cpp need ROS: cmake/ros_nodes.cmake builds them).
file(GLOB PPO_TRACKING_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
list(FILTER PPO_TRACKING_BENCH_SOURCES EXCLUDE REGEX "/ros_[^/]*\\.cpp$")
set(PPO_TRACKING_BENCHES "")
foreach(source ${PPO_TRACKING_BENCH_SOURCES})
  get_filename_component(bench ${source} NAME_WE)
  add_executable(bench_${bench} ${source})
  target_link_libraries(bench_${bench} ppo_tracking_core)
  ppo_tracking_target_options(bench_${bench})
  list(APPEND PPO_TRACKING_BENCHES bench_${bench})
endforeach()

if(DEFINED CATKIN_PACKAGE_BIN_DESTINATION)
  # `rosrun ppo_tracking evaluate` finds the tools in devel space.
  set_target_properties(${PPO_TRACKING_TOOLS} ${PPO_TRACKING_BENCHES} PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
