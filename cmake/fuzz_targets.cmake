# libFuzzer targets of the loaders (test/fuzz/*_fuzz.cpp), with clang's
# -fsanitize=fuzzer,address; the core is compiled with the same
# instrumentation in this (separate, core-only) build folder.
# scripts/fuzz_loaders.sh configures, builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PPO_TRACKING_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
endif()
target_compile_options(ppo_tracking_core PRIVATE -fsanitize=fuzzer-no-link,address
                                                 -fno-omit-frame-pointer)
target_link_options(ppo_tracking_core PUBLIC -fsanitize=address)
file(GLOB PPO_TRACKING_FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/fuzz/*_fuzz.cpp)
foreach(source ${PPO_TRACKING_FUZZ_SOURCES})
  get_filename_component(target ${source} NAME_WE)
  add_executable(${target} ${source})
  target_link_libraries(${target} ppo_tracking_core)
  ppo_tracking_target_options(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address)
  target_compile_definitions(${target} PRIVATE
                             PPO_TRACKING_FUZZ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  list(APPEND PPO_TRACKING_FUZZ_TARGETS ${target})
endforeach()
add_custom_target(fuzz_targets DEPENDS ${PPO_TRACKING_FUZZ_TARGETS})
