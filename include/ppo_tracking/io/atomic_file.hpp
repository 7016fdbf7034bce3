#pragma once

#include <string>

namespace ppo_tracking {

// What names a temporary of writeFileAtomically: <path>.tmp.<pid>.<n>.
inline constexpr char kTemporaryInfix[] = ".tmp.";

// Writes `content` to `path` through a temporary file in the same folder
// (named uniquely per write) and a rename, so a reader never sees half a
// file and a crash leaves the old file in place. Creates missing parent
// folders. Throws std::runtime_error with the system's reason (a full disk,
// a missing permission, a directory at `path`).
void writeFileAtomically(const std::string& path, const std::string& content);

// The whole file; std::runtime_error names the path and the reason (a
// folder is "is a directory").
std::string readFile(const std::string& path);

// Removes the temporaries that writes killed before their rename left in
// `directory` (none is in use: call it before writing there).
void removeTemporaries(const std::string& directory);

}  // namespace ppo_tracking
