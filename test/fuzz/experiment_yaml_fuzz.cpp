// The experiment YAML loader (config/experiments/*.yaml).
#include <exception>

#include "fuzz_input.hpp"
#include "ppo_tracking/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = ppo_tracking::fuzz::inputFile("experiment.yaml");
  try {
    ppo_tracking::loadExperimentConfig(ppo_tracking::fuzz::writeInput(path, data, size));
  } catch (const std::exception&) {
  }
  return 0;
}
