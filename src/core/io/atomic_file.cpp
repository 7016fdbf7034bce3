#include "ppo_tracking/io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ppo_tracking {

namespace {

std::string systemError() { return std::strerror(errno); }

void requireNotDirectory(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw std::runtime_error(path + ": is a directory, not a file");
}

// Unique per writer: the process and a count of this process's writes (two
// threads writing the same file never share a temporary).
std::string temporaryName(const std::string& path) {
  static std::atomic<unsigned long> writes{0};
  return path + kTemporaryInfix + std::to_string(::getpid()) + "." + std::to_string(++writes);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
  const std::filesystem::path target(path);
  requireNotDirectory(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::string temporary = temporaryName(path);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error(path + ": cannot write file: " + systemError());
  const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size() &&
                       std::fflush(file) == 0;
  const std::string write_error = written ? "" : systemError();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    const std::string reason = written ? systemError() : write_error;
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot write file: " + reason);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = systemError();
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot rename temporary file into place: " + reason);
  }
}

std::string readFile(const std::string& path) {
  // An ifstream opens a folder and reads nothing from it.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw std::runtime_error(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void removeTemporaries(const std::string& directory) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error))
    if (entry.path().filename().string().find(kTemporaryInfix) != std::string::npos)
      std::filesystem::remove(entry.path(), error);
}

}  // namespace ppo_tracking
