#pragma once

#include <string>

namespace ppo_tracking::testing {

// The source tree's config folder (a compile definition of the test target).
inline std::string configDir() { return PPO_TRACKING_TEST_CONFIG_DIR; }

}  // namespace ppo_tracking::testing
