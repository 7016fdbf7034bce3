# All gtest sources of the core and of the tools' option code; they link
# those (and nlohmann-json, to read back the JSON they check) and need no
# master.
file(GLOB_RECURSE PPO_TRACKING_UNIT_TEST_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/test/unit/*.cpp)

function(ppo_tracking_unit_test_options target)
  ppo_tracking_target_options(${target})
  target_link_libraries(${target} ppo_tracking_tool_support nlohmann_json::nlohmann_json)
  target_compile_definitions(${target} PRIVATE
                             PPO_TRACKING_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
endfunction()
