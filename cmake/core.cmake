# The ROS-agnostic core: Eigen, Ceres, yaml-cpp, nlohmann-json and the
# standard library only. Shared, so that downstream packages and the nodes
# link one copy.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

file(GLOB_RECURSE PPO_TRACKING_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.cpp)
add_library(ppo_tracking_core SHARED ${PPO_TRACKING_CORE_SOURCES})
target_include_directories(ppo_tracking_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(ppo_tracking_core PUBLIC Eigen3::Eigen Ceres::ceres Threads::Threads)
# The config and JSON parsers stay out of the public headers: PRIVATE.
target_link_libraries(ppo_tracking_core PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
ppo_tracking_target_options(ppo_tracking_core)
if(PPO_TRACKING_NATIVE)
  # Eigen's alignment depends on the instruction set: everything that links
  # the core must be compiled with the same flag, or Eigen objects that cross
  # the boundary corrupt the heap.
  target_compile_options(ppo_tracking_core INTERFACE -march=native)
endif()
if(PPO_TRACKING_SANITIZE)
  target_link_options(ppo_tracking_core INTERFACE -fsanitize=address,undefined)
endif()
if(DEFINED CATKIN_PACKAGE_LIB_DESTINATION)
  set_target_properties(ppo_tracking_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                        ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_LIB_DESTINATION})
endif()
