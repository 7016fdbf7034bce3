#pragma once

// Binary files carry a checksum that random mutations almost never keep: an
// input whose first byte is odd is the payload (the rest of the input),
// framed here with magic, version and checksum so the parser behind the
// frame gets fuzzed; an even first byte hands the rest on as the file.

#include <cstddef>
#include <cstdint>
#include <string>

#include "ppo_tracking/io/binary_archive.hpp"

namespace ppo_tracking::fuzz {

inline std::string fileOfInput(const std::uint8_t* data, std::size_t size, const char (&magic)[9],
                               std::uint32_t version) {
  if (size == 0) return {};
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if ((data[0] & 1) == 0) return rest;
  BinaryWriter payload;
  for (const char byte : rest) payload.put<char>(byte);
  return payload.frame(magic, version);
}

}  // namespace ppo_tracking::fuzz
