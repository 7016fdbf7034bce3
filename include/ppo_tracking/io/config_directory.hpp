#pragma once

#include <string>

namespace ppo_tracking {

// The package's config folder, found at run time: $PPO_TRACKING_CONFIG_DIR
// if set, else share/ppo_tracking/config beside the running executable's
// lib/ppo_tracking/ folder (the layout of catkin's devel and install spaces).
// Throws std::runtime_error naming both places when neither exists.
std::string packageConfigDir();

}  // namespace ppo_tracking
