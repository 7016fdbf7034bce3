# export_policy against the engine (test/export/): the C export compiled by
# gcc and the ONNX export run by a numpy evaluator, on the steps that
# play_policy prints for committed policies. In the catkin build only: the
# core-only (sanitizer) build makes the unit tests alone.
add_executable(export_play_policy test/export/play_policy.cpp)
set_target_properties(export_play_policy PROPERTIES OUTPUT_NAME play_policy)
target_link_libraries(export_play_policy ppo_tracking_core)
ppo_tracking_target_options(export_play_policy)
# Built by `make tests`, as the gtests are.
set_target_properties(export_play_policy PROPERTIES EXCLUDE_FROM_ALL TRUE)
add_dependencies(tests export_play_policy)
add_test(NAME export_policy_equality
         COMMAND /usr/bin/python3 -m unittest -v test_export_policy
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/test/export)
set_tests_properties(export_policy_equality PROPERTIES ENVIRONMENT
  "EXPORT_POLICY=$<TARGET_FILE:export_policy>;PLAY_POLICY=$<TARGET_FILE:export_play_policy>;PPO_TRACKING_SOURCE=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
