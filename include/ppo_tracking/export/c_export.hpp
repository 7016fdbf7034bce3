#pragma once

#include <string>

#include "ppo_tracking/ppo/weights_file.hpp"

namespace ppo_tracking {

// A policy's mean action as dependency-free C99: <name>.h declares
//   float <name>_capacity_torque(double input_speed, double output_speed,
//                                const double reference[N + 1], int* status);
// and <name>.c defines it with the actor's parameters as static const float
// arrays (hexadecimal literals: the same bits as the weights file). The
// function builds the argument as ArgumentLayout::build does (in double,
// then rounded to float), runs the mean network in float and returns T_cap
// = max(0, u). It needs <math.h> (tanhf, isfinite) and no other library, no
// allocation and no global state; its stack use is stated in the header.
struct CExport {
  std::string header;  // <name>.h
  std::string source;  // <name>.c
};

// `name` must be a C identifier of lower-case letters, digits and '_'; it
// prefixes every symbol and (upper-cased) every macro. `origin` is named in
// the files' comment. Throws std::invalid_argument for a bad name, an
// unknown argument kind or a non-finite parameter (naming layer and index).
CExport exportC(const PolicyWeights& weights, const std::string& name, const std::string& origin);

// Writes <directory>/<name>.h and <name>.c atomically.
void writeCExport(const CExport& exported, const std::string& directory, const std::string& name);

}  // namespace ppo_tracking
