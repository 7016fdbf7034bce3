#include "ppo_tracking/io/config_directory.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace ppo_tracking {

std::string packageConfigDir() {
  namespace fs = std::filesystem;
  if (const char* dir = std::getenv("PPO_TRACKING_CONFIG_DIR")) return dir;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  // <prefix>/lib/ppo_tracking/<tool> -> <prefix>/share/ppo_tracking/config
  const fs::path beside =
      executable.parent_path().parent_path().parent_path() / "share" / "ppo_tracking" / "config";
  if (!error && fs::is_directory(beside / "experiments", error)) return beside.string();
  throw std::runtime_error("no config folder: PPO_TRACKING_CONFIG_DIR is not set and " +
                           beside.string() +
                           " does not exist (pass --config-dir, or run the installed tool)");
}

}  // namespace ppo_tracking
