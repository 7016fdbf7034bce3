# All gtest sources of the core; they link the core only and need no master.
file(GLOB_RECURSE PPO_TRACKING_UNIT_TEST_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/test/unit/*.cpp)
