// The CSV reference loader (a csv experiment's profile), at the paper's dT.
#include <exception>

#include "fuzz_input.hpp"
#include "ppo_tracking/reference/reference_classes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = ppo_tracking::fuzz::inputFile("reference.csv");
  try {
    const ppo_tracking::CsvReference reference(ppo_tracking::fuzz::writeInput(path, data, size),
                                               0.01);
    reference.generate(0, 0);
  } catch (const std::exception&) {
  }
  return 0;
}
