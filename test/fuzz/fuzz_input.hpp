#pragma once

// What every loader's fuzz target shares: the loaders read files, so each
// input is written to one file of this process (in /dev/shm when there is
// one), and every std::exception they throw is a named refusal, not a
// finding. Crashes, sanitizer reports, leaks and libFuzzer's memory limits
// are the findings.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace ppo_tracking::fuzz {

inline std::string inputFile(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::is_directory("/dev/shm")
                                           ? "/dev/shm"
                                           : std::filesystem::temp_directory_path();
  return (folder / ("ppo_tracking_fuzz_" + std::to_string(::getpid()) + "_" + name)).string();
}

inline const std::string& writeInput(const std::string& path, const std::uint8_t* data,
                                     std::size_t size) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace ppo_tracking::fuzz
