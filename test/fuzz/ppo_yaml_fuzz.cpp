// The PPO hyper-parameter YAML loader (config/ppo.yaml).
#include <exception>

#include "fuzz_input.hpp"
#include "ppo_tracking/training/ppo_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = ppo_tracking::fuzz::inputFile("ppo.yaml");
  try {
    ppo_tracking::loadPpoConfig(ppo_tracking::fuzz::writeInput(path, data, size));
  } catch (const std::exception&) {
  }
  return 0;
}
