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
// = max(0, u). No allocation, no global state, its stack use stated in the
// header; of <math.h> it uses isfinite, and tanhf with CTanh::Libm.
//
// tanh: Rational is the engine's own algorithm (Eigen 3.4's rational
// approximation), branch-free so that a layer's loop vectorises, and needs
// no library at all; Libm calls the target's tanhf (2 ulp in glibc; one
// call per hidden unit).
enum class CTanh { Rational, Libm };

struct CExport {
  std::string header;  // <name>.h
  std::string source;  // <name>.c
};

// `name` must be a C identifier of lower-case letters, digits and '_'; it
// prefixes every symbol and (upper-cased) every macro. `origin` is named in
// the files' comment. Throws std::invalid_argument for a bad name, an
// unknown argument kind or a non-finite parameter (naming layer and index).
CExport exportC(const PolicyWeights& weights, const std::string& name, const std::string& origin,
                CTanh tanh = CTanh::Rational);

// Writes <directory>/<name>.h and <name>.c atomically.
void writeCExport(const CExport& exported, const std::string& directory, const std::string& name);

}  // namespace ppo_tracking
