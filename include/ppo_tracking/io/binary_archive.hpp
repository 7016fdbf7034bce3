#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ppo_tracking {

class BinaryFormatError : public std::runtime_error {
 public:
  enum class Reason { BadMagic, UnsupportedVersion, Truncated, BadChecksum, Malformed };
  BinaryFormatError(Reason reason, const std::string& message)
      : std::runtime_error(message), reason_(reason) {}
  Reason reason() const { return reason_; }

 private:
  Reason reason_;
};

// Little-endian binary payloads framed as
//   8-byte magic | u32 version | u64 payload bytes | payload | u64 FNV-1a-64(payload)
// for weights files and checkpoints.
class BinaryWriter {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <typename T>
  void putArray(const T* data, std::size_t count) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(count);
    bytes_.append(reinterpret_cast<const char*>(data), count * sizeof(T));
  }
  template <typename T>
  void putVector(const std::vector<T>& values) {
    putArray(values.data(), values.size());
  }

  const std::string& payload() const { return bytes_; }
  // The framed file content.
  std::string frame(const char (&magic)[9], std::uint32_t version) const;

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  // Checks magic, version, length and checksum of `content` (named `name` in
  // errors) and reads its payload.
  BinaryReader(const std::string& content, const char (&magic)[9], std::uint32_t version,
               std::string name);

  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  // Reads an array written by putArray into `data`, which must hold exactly
  // `count` elements.
  template <typename T>
  void getArray(T* data, std::size_t count, const std::string& what) {
    const auto stored = get<std::uint64_t>();
    if (stored != count)
      fail(what + " holds " + std::to_string(stored) + " values, expected " +
           std::to_string(count));
    std::memcpy(data, take(count * sizeof(T)), count * sizeof(T));
  }
  template <typename T>
  std::vector<T> getVector(std::size_t max_count, const std::string& what) {
    const auto count = get<std::uint64_t>();
    if (count > max_count) fail(what + " holds " + std::to_string(count) + " values, too many");
    if (count > remaining() / sizeof(T))
      fail(what + " holds " + std::to_string(count) + " values, more than the payload's " +
           std::to_string(remaining()) + " remaining bytes");
    std::vector<T> values(count);
    std::memcpy(values.data(), take(count * sizeof(T)), count * sizeof(T));
    return values;
  }
  void expectEnd();
  // Bytes of the payload not read yet: a bound for any size the payload declares.
  std::size_t remaining() const { return payload_.size() - offset_; }

  [[noreturn]] void fail(const std::string& what) const;

 private:
  const char* take(std::size_t bytes);

  std::string name_;
  std::string payload_;
  std::size_t offset_ = 0;
};

std::uint64_t fnv1a64(const char* data, std::size_t size);

}  // namespace ppo_tracking
