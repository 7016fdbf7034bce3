// The weights file decoder (readWeightsFile, the policy node's set_policy).
#include <exception>

#include "framed_payload.hpp"
#include "ppo_tracking/ppo/weights_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ppo_tracking::decodeWeights(
        ppo_tracking::fuzz::fileOfInput(data, size, "PPOTRKWT", ppo_tracking::kWeightsFileVersion),
        "fuzz");
  } catch (const std::exception&) {
  }
  return 0;
}
