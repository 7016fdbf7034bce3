# All gtest sources of the core; they link the core only and need no master.
file(GLOB_RECURSE PPO_TRACKING_UNIT_TEST_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/test/unit/*.cpp)

function(ppo_tracking_unit_test_options target)
  ppo_tracking_target_options(${target})
  target_compile_definitions(${target} PRIVATE
                             PPO_TRACKING_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
endfunction()
