# The ROS-agnostic core: Eigen, Ceres and the standard library only.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)

file(GLOB_RECURSE PPO_TRACKING_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.cpp)
add_library(ppo_tracking_core STATIC ${PPO_TRACKING_CORE_SOURCES})
target_include_directories(ppo_tracking_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(ppo_tracking_core PRIVATE PPO_TRACKING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ppo_tracking_core PUBLIC Eigen3::Eigen Ceres::ceres Threads::Threads)
set_target_properties(ppo_tracking_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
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

# Headless command-line tools: one source file each in src/tools/.
file(GLOB PPO_TRACKING_TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tools/*.cpp)
set(PPO_TRACKING_TOOLS "")
foreach(source ${PPO_TRACKING_TOOL_SOURCES})
  get_filename_component(tool ${source} NAME_WE)
  add_executable(${tool} ${source})
  target_link_libraries(${tool} ppo_tracking_core)
  ppo_tracking_target_options(${tool})
  list(APPEND PPO_TRACKING_TOOLS ${tool})
endforeach()

# Benchmarks: one source file each in bench/, built but never run as tests
# (bench/ros_*.cpp need ROS: cmake/ros.cmake builds them).
file(GLOB PPO_TRACKING_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
list(FILTER PPO_TRACKING_BENCH_SOURCES EXCLUDE REGEX "/ros_[^/]*\\.cpp$")
foreach(source ${PPO_TRACKING_BENCH_SOURCES})
  get_filename_component(bench ${source} NAME_WE)
  add_executable(bench_${bench} ${source})
  target_link_libraries(bench_${bench} ppo_tracking_core)
  ppo_tracking_target_options(bench_${bench})
endforeach()
