#pragma once

#include <string>

namespace ppo_tracking {

// Writes `content` to `path` through a temporary file in the same folder and
// a rename, so a reader never sees half a file and a crash leaves the old
// file in place. Creates missing parent folders. Throws std::runtime_error.
void writeFileAtomically(const std::string& path, const std::string& content);

// The whole file; std::runtime_error names the path and the reason (a
// folder is "is a directory").
std::string readFile(const std::string& path);

}  // namespace ppo_tracking
