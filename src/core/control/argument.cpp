#include "ppo_tracking/control/argument.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace ppo_tracking {

ArgumentLayout::ArgumentLayout(ArgumentKind kind, int horizon, ArgumentCentring centring)
    : kind_(kind), horizon_(horizon), centring_(centring) {
  if (horizon < 0) throw std::invalid_argument("argument horizon must be >= 0");
  if (kind == ArgumentKind::Current && horizon != 0)
    throw std::invalid_argument("CPPO sees no future reference: horizon must be 0");
}

ArgumentLayout ArgumentLayout::parse(const std::string& name, ArgumentCentring centring) {
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  const auto bad = [&name] {
    return std::invalid_argument("unknown argument '" + name +
                                 "': expected CPPO, GPPO<N>, RPPO<N> or SPPO<N> (N >= 0)");
  };
  if (upper == "CPPO") return ArgumentLayout(ArgumentKind::Current, 0, centring);
  const std::string prefix = upper.substr(0, 4);
  const ArgumentKind kind = prefix == "GPPO"   ? ArgumentKind::Global
                            : prefix == "RPPO" ? ArgumentKind::Residual
                            : prefix == "SPPO" ? ArgumentKind::SlipResidual
                                               : ArgumentKind::Current;
  if (upper.size() < 5 || kind == ArgumentKind::Current) throw bad();
  const std::string digits = upper.substr(4);
  if (digits.size() > 6 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) throw bad();
  return ArgumentLayout(kind, std::stoi(digits), centring);
}

int ArgumentLayout::dimension() const {
  switch (kind_) {
    case ArgumentKind::Current:
      return 3;
    case ArgumentKind::Global:
      return 3 + horizon_;
    case ArgumentKind::Residual:
    case ArgumentKind::SlipResidual:
      return 2 + horizon_;
  }
  return 0;
}

std::string ArgumentLayout::name() const { return argumentName(kind_, horizon_); }

std::string argumentName(ArgumentKind kind, int horizon) {
  switch (kind) {
    case ArgumentKind::Current:
      return "CPPO";
    case ArgumentKind::Global:
      return "GPPO" + std::to_string(horizon);
    case ArgumentKind::Residual:
      return "RPPO" + std::to_string(horizon);
    case ArgumentKind::SlipResidual:
      return "SPPO" + std::to_string(horizon);
  }
  return "argument kind " + std::to_string(static_cast<int>(kind));
}

}  // namespace ppo_tracking
