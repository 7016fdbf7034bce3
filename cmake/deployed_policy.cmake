# One committed policy exported to C at build time (export_policy) and
# compiled as C99 with the warnings the export promises: the function the
# deployed_policy node, its rostest and bench_deployed_policy run.
enable_language(C)
set(PPO_TRACKING_DEPLOYED_POLICY
    ${PROJECT_SOURCE_DIR}/docs/results/policies/smooth_RPPO1_run_00.weights
    CACHE FILEPATH "weights file compiled into the deployed_policy node")
set(PPO_TRACKING_DEPLOYED_DIR ${CMAKE_CURRENT_BINARY_DIR}/deployed_policy)
add_custom_command(
  OUTPUT ${PPO_TRACKING_DEPLOYED_DIR}/deployed_policy.h ${PPO_TRACKING_DEPLOYED_DIR}/deployed_policy.c
  COMMAND export_policy --weights ${PPO_TRACKING_DEPLOYED_POLICY} --c ${PPO_TRACKING_DEPLOYED_DIR}
          --name deployed_policy
  DEPENDS export_policy ${PPO_TRACKING_DEPLOYED_POLICY}
  COMMENT "Exporting ${PPO_TRACKING_DEPLOYED_POLICY} to C")
add_library(ppo_tracking_deployed_policy_c STATIC ${PPO_TRACKING_DEPLOYED_DIR}/deployed_policy.c)
set_target_properties(ppo_tracking_deployed_policy_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_compile_options(ppo_tracking_deployed_policy_c PRIVATE -Wall -Wextra -pedantic -Werror)
if(PPO_TRACKING_NATIVE)
  target_compile_options(ppo_tracking_deployed_policy_c PRIVATE -march=native)
endif()
target_include_directories(ppo_tracking_deployed_policy_c PUBLIC ${PPO_TRACKING_DEPLOYED_DIR})
target_link_libraries(ppo_tracking_deployed_policy_c PUBLIC m)

string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
set(PPO_TRACKING_DEPLOYED_FLAGS "${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${build_type}} -std=c99")
if(PPO_TRACKING_NATIVE)
  string(APPEND PPO_TRACKING_DEPLOYED_FLAGS " -march=native")
endif()
string(STRIP "${PPO_TRACKING_DEPLOYED_FLAGS}" PPO_TRACKING_DEPLOYED_FLAGS)
target_link_libraries(bench_deployed_policy ppo_tracking_deployed_policy_c)
target_compile_definitions(bench_deployed_policy PRIVATE
  PPO_TRACKING_DEPLOYED_WEIGHTS="${PPO_TRACKING_DEPLOYED_POLICY}"
  PPO_TRACKING_DEPLOYED_FLAGS="${PPO_TRACKING_DEPLOYED_FLAGS}"
  PPO_TRACKING_DEPLOYED_ARCHIVE="$<TARGET_FILE:ppo_tracking_deployed_policy_c>")
