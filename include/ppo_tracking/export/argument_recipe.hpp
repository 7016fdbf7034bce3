#pragma once

#include <string>
#include <vector>

#include "ppo_tracking/control/argument.hpp"

namespace ppo_tracking {

// One value an argument entry is made of: a plant speed, a reference value
// r_k+j or a centring constant.
struct ArgumentTerm {
  enum class Source { OutputSpeed, InputSpeed, Reference, Constant };
  Source source;
  int reference_index = 0;  // j of r_k+j (Reference)
  double constant = 0.0;    // (Constant)
};

// Entry i of an argument: static_cast<float>(minuend - subtrahend) in double,
// as ArgumentLayout::build computes it.
struct ArgumentEntry {
  ArgumentTerm minuend;
  ArgumentTerm subtrahend;
};

// The entries ArgumentLayout::build writes for `layout`, for code generators
// (C, ONNX) that build the argument outside the package. A unit test holds
// them bitwise equal to build(). Throws std::invalid_argument for a kind the
// exporters do not know.
std::vector<ArgumentEntry> argumentRecipe(const ArgumentLayout& layout);

}  // namespace ppo_tracking
