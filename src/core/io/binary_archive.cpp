#include "ppo_tracking/io/binary_archive.hpp"

#include <algorithm>

namespace ppo_tracking {

namespace {

constexpr std::size_t kMagicBytes = 8;
constexpr std::size_t kHeaderBytes = kMagicBytes + sizeof(std::uint32_t) + sizeof(std::uint64_t);

}  // namespace

std::uint64_t fnv1a64(const char* data, std::size_t size) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string BinaryWriter::frame(const char (&magic)[9], std::uint32_t version) const {
  BinaryWriter header;
  for (std::size_t i = 0; i < kMagicBytes; ++i) header.put<char>(magic[i]);
  header.put<std::uint32_t>(version);
  header.put<std::uint64_t>(bytes_.size());
  BinaryWriter trailer;
  trailer.put<std::uint64_t>(fnv1a64(bytes_.data(), bytes_.size()));
  return header.bytes_ + bytes_ + trailer.bytes_;
}

BinaryReader::BinaryReader(const std::string& content, const char (&magic)[9], std::uint32_t oldest,
                           std::uint32_t newest, std::string name)
    : name_(std::move(name)) {
  using Reason = BinaryFormatError::Reason;
  const std::size_t compared = std::min(content.size(), kMagicBytes);
  if (std::memcmp(content.data(), magic, compared) != 0)
    throw BinaryFormatError(Reason::BadMagic,
                            name_ + ": bad magic (expected '" + std::string(magic) + "')");
  if (content.size() < kHeaderBytes)
    throw BinaryFormatError(Reason::Truncated, name_ + ": truncated inside its header");
  const auto stored_version = binary_detail::decode<std::uint32_t>(content.data() + kMagicBytes);
  const auto payload_bytes =
      binary_detail::decode<std::uint64_t>(content.data() + kMagicBytes + sizeof stored_version);
  if (stored_version < oldest || stored_version > newest)
    throw BinaryFormatError(
        Reason::UnsupportedVersion,
        name_ + ": format version " + std::to_string(stored_version) + ", this build reads " +
            (oldest == newest
                 ? "version " + std::to_string(newest)
                 : "versions " + std::to_string(oldest) + " to " + std::to_string(newest)));
  version_ = stored_version;
  const std::size_t available = content.size() - kHeaderBytes;
  if (available < sizeof(std::uint64_t) || payload_bytes > available - sizeof(std::uint64_t))
    throw BinaryFormatError(
        Reason::Truncated,
        name_ + ": truncated (" + std::to_string(content.size()) + " bytes, header announces " +
            std::to_string(kHeaderBytes + payload_bytes + sizeof(std::uint64_t)) + ")");
  if (payload_bytes != available - sizeof(std::uint64_t))
    throw BinaryFormatError(Reason::Malformed, name_ + ": unexpected bytes after the checksum");
  payload_ = content.substr(kHeaderBytes, payload_bytes);
  const auto checksum =
      binary_detail::decode<std::uint64_t>(content.data() + kHeaderBytes + payload_bytes);
  if (checksum != fnv1a64(payload_.data(), payload_.size()))
    throw BinaryFormatError(Reason::BadChecksum, name_ + ": checksum mismatch (file damaged)");
}

const char* BinaryReader::take(std::size_t bytes) {
  if (bytes > payload_.size() - offset_) fail("payload ends early");
  const char* at = payload_.data() + offset_;
  offset_ += bytes;
  return at;
}

void BinaryReader::expectEnd() {
  if (offset_ != payload_.size())
    fail(std::to_string(payload_.size() - offset_) + " unexpected trailing bytes");
}

void BinaryReader::fail(const std::string& what) const {
  throw BinaryFormatError(BinaryFormatError::Reason::Malformed, name_ + " is malformed: " + what);
}

}  // namespace ppo_tracking
