#include "ppo_tracking/reference/reference.hpp"

#include <algorithm>
#include <stdexcept>

namespace ppo_tracking {

Reference::Reference(std::vector<double> values, double initial_input_speed)
    : values_(std::move(values)), initial_input_speed_(initial_input_speed) {
  if (values_.size() < 2) throw std::invalid_argument("a reference needs at least two values");
}

double Reference::at(int k) const {
  if (k < 0) throw std::out_of_range("reference index " + std::to_string(k) + " < 0");
  return values_[std::min<std::size_t>(static_cast<std::size_t>(k), values_.size() - 1)];
}

void Reference::horizon(int k, int n, double* out) const {
  for (int j = 0; j <= n; ++j) out[j] = at(k + j);
}

std::vector<Reference> generateReferences(const ReferenceClass& references, std::uint64_t seed,
                                          int count) {
  std::vector<Reference> set;
  set.reserve(count);
  for (int i = 0; i < count; ++i) set.push_back(references.generate(seed, i));
  return set;
}

}  // namespace ppo_tracking
