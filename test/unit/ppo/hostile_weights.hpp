#pragma once

// Weights files a careless or hostile user might hand over: valid frames
// (magic, version, checksum) around a payload that declares more than it
// holds.

#include <cstdint>
#include <string>

#include "ppo_tracking/control/argument.hpp"
#include "ppo_tracking/io/binary_archive.hpp"
#include "ppo_tracking/ppo/weights_file.hpp"

namespace ppo_tracking::test {

// RPPO1 whose actor is one layer 3 -> `width` wide, with no parameters:
// under 100 bytes that once asked for width * 16 bytes.
inline std::string wideLayerWeights(std::int32_t width) {
  BinaryWriter out;
  out.put<std::int32_t>(static_cast<std::int32_t>(ArgumentKind::Residual));
  out.put<std::int32_t>(1);
  out.put<double>(209.0);
  out.put<double>(10.0);
  out.put<double>(10.02);        // transmission ratio (version 2)
  out.put<std::int32_t>(1);      // layers
  out.put<std::int32_t>(3);      // inputs
  out.put<std::int32_t>(width);  // outputs
  out.put<std::int32_t>(0);      // activation
  return out.frame("PPOTRKWT", kWeightsFileVersion);
}

}  // namespace ppo_tracking::test
