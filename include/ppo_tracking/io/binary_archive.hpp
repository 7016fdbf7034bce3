#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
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

namespace binary_detail {

constexpr bool kHostIsLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

// The unsigned integer that holds the bits of an arithmetic T.
template <typename T>
using Bits = std::conditional_t<
    sizeof(T) == 1, std::uint8_t,
    std::conditional_t<sizeof(T) == 2, std::uint16_t,
                       std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;

template <typename T>
void checkEncodable() {
  static_assert(std::is_arithmetic_v<T> && sizeof(T) <= 8,
                "binary archives hold numbers only: write a struct field by field, so no "
                "padding bytes reach the file");
}

// The T whose little-endian encoding starts at `bytes`.
template <typename T>
T decode(const char* bytes) {
  checkEncodable<T>();
  Bits<T> bits = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    bits |=
        static_cast<Bits<T>>(static_cast<Bits<T>>(static_cast<unsigned char>(bytes[i])) << (8 * i));
  T value;
  std::memcpy(&value, &bits, sizeof(T));
  return value;
}

}  // namespace binary_detail

// Binary payloads of numbers, each little-endian whatever the host's byte
// order (IEEE-754 for floating point), framed as
//   8-byte magic | u32 version | u64 payload bytes | payload | u64 FNV-1a-64(payload)
// for weights files and checkpoints. Only numbers are written, so every byte
// of a file is defined.
class BinaryWriter {
 public:
  template <typename T>
  void put(T value) {
    binary_detail::checkEncodable<T>();
    binary_detail::Bits<T> bits;
    std::memcpy(&bits, &value, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T); ++i)
      bytes_.push_back(static_cast<char>((bits >> (8 * i)) & 0xffu));
  }
  template <typename T>
  void putArray(const T* data, std::size_t count) {
    binary_detail::checkEncodable<T>();
    put<std::uint64_t>(count);
    if constexpr (binary_detail::kHostIsLittleEndian) {
      bytes_.append(reinterpret_cast<const char*>(data), count * sizeof(T));
    } else {
      for (std::size_t i = 0; i < count; ++i) put<T>(data[i]);
    }
  }
  template <typename T>
  void putVector(const std::vector<T>& values) {
    putArray(values.data(), values.size());
  }
  void putString(const std::string& text) { putArray(text.data(), text.size()); }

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
               std::string name)
      : BinaryReader(content, magic, version, version, std::move(name)) {}
  // Accepts any version from `oldest` to `newest`; version() says which.
  BinaryReader(const std::string& content, const char (&magic)[9], std::uint32_t oldest,
               std::uint32_t newest, std::string name);

  std::uint32_t version() const { return version_; }

  template <typename T>
  T get() {
    return binary_detail::decode<T>(take(sizeof(T)));
  }
  // Reads an array written by putArray into `data`, which must hold exactly
  // `count` elements.
  template <typename T>
  void getArray(T* data, std::size_t count, const std::string& what) {
    const auto stored = get<std::uint64_t>();
    if (stored != count)
      fail(what + " holds " + std::to_string(stored) + " values, expected " +
           std::to_string(count));
    readValues(data, count);
  }
  template <typename T>
  std::vector<T> getVector(std::size_t max_count, const std::string& what) {
    const auto count = get<std::uint64_t>();
    if (count > max_count) fail(what + " holds " + std::to_string(count) + " values, too many");
    if (count > remaining() / sizeof(T))
      fail(what + " holds " + std::to_string(count) + " values, more than the payload's " +
           std::to_string(remaining()) + " remaining bytes");
    std::vector<T> values(count);
    readValues(values.data(), values.size());
    return values;
  }
  std::string getString(std::size_t max_size, const std::string& what) {
    const std::vector<char> text = getVector<char>(max_size, what);
    return {text.begin(), text.end()};
  }
  void expectEnd();
  // Bytes of the payload not read yet: a bound for any size the payload declares.
  std::size_t remaining() const { return payload_.size() - offset_; }

  [[noreturn]] void fail(const std::string& what) const;

 private:
  const char* take(std::size_t bytes);
  template <typename T>
  void readValues(T* data, std::size_t count) {
    binary_detail::checkEncodable<T>();
    if constexpr (binary_detail::kHostIsLittleEndian) {
      if (count > (payload_.size() - offset_) / sizeof(T)) fail("payload ends early");
      std::memcpy(data, take(count * sizeof(T)), count * sizeof(T));
    } else {
      for (std::size_t i = 0; i < count; ++i) data[i] = get<T>();
    }
  }

  std::string name_;
  std::uint32_t version_ = 0;
  std::string payload_;
  std::size_t offset_ = 0;
};

std::uint64_t fnv1a64(const char* data, std::size_t size);

}  // namespace ppo_tracking
