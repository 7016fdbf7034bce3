#include "ppo_tracking/ppo/weights_file.hpp"

#include <cstdint>
#include <cstring>

#include "ppo_tracking/atomic_file.hpp"

namespace ppo_tracking {

namespace {

using Reason = WeightsFileError::Reason;

constexpr char kMagic[8] = {'P', 'P', 'O', 'T', 'R', 'K', 'W', 'T'};
constexpr std::size_t kHeaderBytes = sizeof(kMagic) + sizeof(std::uint32_t) + sizeof(std::uint64_t);
constexpr std::size_t kChecksumBytes = sizeof(std::uint64_t);

std::uint64_t fnv1a64(const char* data, std::size_t size) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

class Writer {
 public:
  template <typename T>
  void put(const T& value) {
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void putFloats(const float* data, std::size_t count) {
    bytes_.append(reinterpret_cast<const char*>(data), count * sizeof(float));
  }
  void putNetwork(const Mlp<float>& network) {
    const MlpShape& shape = network.shape();
    put<std::int32_t>(shape.layers());
    for (int l = 0; l < shape.layers(); ++l) {
      put<std::int32_t>(shape.layerInputs(l));
      put<std::int32_t>(shape.layerOutputs(l));
      put<std::int32_t>(static_cast<std::int32_t>(shape.activations[l]));
    }
    put<std::uint64_t>(static_cast<std::uint64_t>(network.parameters().size()));
    putFloats(network.parameters().data(), network.parameters().size());
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& path, const char* data, std::size_t size)
      : path_(path), data_(data), size_(size) {}

  template <typename T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  Mlp<float> getNetwork(const char* which) {
    const std::int32_t layers = get<std::int32_t>();
    if (layers < 1 || layers > 64)
      fail(std::string(which) + " has " + std::to_string(layers) + " layers");
    MlpShape shape;
    for (std::int32_t l = 0; l < layers; ++l) {
      const std::int32_t inputs = get<std::int32_t>();
      const std::int32_t outputs = get<std::int32_t>();
      const std::int32_t activation = get<std::int32_t>();
      if (l == 0) shape.sizes.push_back(inputs);
      if (inputs != shape.sizes.back() || outputs < 1 || !isActivation(activation))
        fail(std::string(which) + " layer " + std::to_string(l) + " is inconsistent");
      shape.sizes.push_back(outputs);
      shape.activations.push_back(static_cast<Activation>(activation));
    }
    if (shape.inputs() < 1) fail(std::string(which) + " has no inputs");
    const std::uint64_t count = get<std::uint64_t>();
    if (count != static_cast<std::uint64_t>(shape.parameterCount()))
      fail(std::string(which) + " holds " + std::to_string(count) + " parameters, its shape " +
           shape.describe() + " needs " + std::to_string(shape.parameterCount()));
    Mlp<float> network(shape);
    std::memcpy(network.parameters().data(), take(count * sizeof(float)), count * sizeof(float));
    return network;
  }
  void expectEnd() {
    if (offset_ != size_) fail(std::to_string(size_ - offset_) + " unexpected trailing bytes");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw WeightsFileError(Reason::Malformed, "weights file " + path_ + " is malformed: " + what);
  }

 private:
  const char* take(std::size_t bytes) {
    if (bytes > size_ - offset_) fail("payload ends early");
    const char* at = data_ + offset_;
    offset_ += bytes;
    return at;
  }

  const std::string& path_;
  const char* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

std::string describeArgument(ArgumentKind kind, int horizon, int dimension) {
  return argumentName(kind, horizon) + " (dimension " + std::to_string(dimension) + ")";
}

void checkExpectation(const std::string& path, const PolicyWeights& weights,
                      const WeightsExpectation& expected) {
  const int dimension = weights.actor.shape().inputs();
  if (weights.argument_kind != expected.argument_kind || weights.horizon != expected.horizon ||
      dimension != expected.dimension)
    throw WeightsFileError(
        Reason::Mismatch,
        "weights file " + path + " holds " +
            describeArgument(weights.argument_kind, weights.horizon, dimension) + ", expected " +
            describeArgument(expected.argument_kind, expected.horizon, expected.dimension));
  const auto checkShape = [&](const char* which, const MlpShape& held,
                              const std::optional<MlpShape>& wanted) {
    if (wanted && held != *wanted)
      throw WeightsFileError(Reason::Mismatch, "weights file " + path + " holds a " + which +
                                                   " of shape " + held.describe() + ", expected " +
                                                   wanted->describe());
  };
  checkShape("actor", weights.actor.shape(), expected.actor_shape);
  checkShape("critic", weights.critic.shape(), expected.critic_shape);
}

}  // namespace

std::string argumentName(ArgumentKind kind, int horizon) {
  switch (kind) {
    case ArgumentKind::Current:
      return "CPPO";
    case ArgumentKind::Global:
      return "GPPO" + std::to_string(horizon);
    case ArgumentKind::Residual:
      return "RPPO" + std::to_string(horizon);
  }
  return "argument kind " + std::to_string(static_cast<int>(kind));
}

void writeWeightsFile(const std::string& path, const PolicyWeights& weights) {
  if (weights.actor.shape().inputs() != weights.critic.shape().inputs())
    throw std::invalid_argument("actor and critic read arguments of different dimensions");
  Writer payload;
  payload.put<std::int32_t>(static_cast<std::int32_t>(weights.argument_kind));
  payload.put<std::int32_t>(weights.horizon);
  payload.put<double>(weights.centring.input_speed);
  payload.put<double>(weights.centring.output_speed);
  payload.putNetwork(weights.actor);
  payload.put<float>(weights.log_std);
  payload.putNetwork(weights.critic);

  Writer file;
  for (char c : kMagic) file.put<char>(c);
  file.put<std::uint32_t>(kWeightsFileVersion);
  file.put<std::uint64_t>(payload.bytes().size());
  std::string content = file.bytes() + payload.bytes();
  const std::uint64_t checksum = fnv1a64(payload.bytes().data(), payload.bytes().size());
  content.append(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
  writeFileAtomically(path, content);
}

PolicyWeights readWeightsFile(const std::string& path,
                              const std::optional<WeightsExpectation>& expected) {
  std::string content;
  try {
    content = readFile(path);
  } catch (const std::exception& error) {
    throw WeightsFileError(Reason::Unreadable, "weights file " + path + ": " + error.what());
  }
  const std::string name = "weights file " + path;
  if (content.size() < sizeof(kMagic) || std::memcmp(content.data(), kMagic, sizeof(kMagic)) != 0)
    throw WeightsFileError(
        content.size() < sizeof(kMagic) && std::memcmp(content.data(), kMagic, content.size()) == 0
            ? Reason::Truncated
            : Reason::BadMagic,
        name + " is not a weights file (bad magic)");
  if (content.size() < kHeaderBytes)
    throw WeightsFileError(Reason::Truncated, name + " is truncated inside its header");
  std::uint32_t version;
  std::uint64_t payload_bytes;
  std::memcpy(&version, content.data() + sizeof(kMagic), sizeof(version));
  std::memcpy(&payload_bytes, content.data() + sizeof(kMagic) + sizeof(version),
              sizeof(payload_bytes));
  if (version != kWeightsFileVersion)
    throw WeightsFileError(Reason::UnsupportedVersion,
                           name + " has format version " + std::to_string(version) +
                               ", this build reads version " + std::to_string(kWeightsFileVersion));
  const std::size_t available = content.size() - kHeaderBytes;
  if (available < kChecksumBytes || payload_bytes > available - kChecksumBytes)
    throw WeightsFileError(Reason::Truncated,
                           name + " is truncated: " + std::to_string(content.size()) +
                               " bytes, its header announces " +
                               std::to_string(kHeaderBytes + payload_bytes + kChecksumBytes));
  if (payload_bytes != available - kChecksumBytes)
    throw WeightsFileError(Reason::Malformed, name + " has bytes after its checksum");
  const char* payload = content.data() + kHeaderBytes;
  std::uint64_t stored_checksum;
  std::memcpy(&stored_checksum, payload + payload_bytes, sizeof(stored_checksum));
  if (fnv1a64(payload, payload_bytes) != stored_checksum)
    throw WeightsFileError(Reason::BadChecksum, name + " is corrupt (checksum mismatch)");

  Reader reader(path, payload, payload_bytes);
  const std::int32_t kind = reader.get<std::int32_t>();
  if (kind < static_cast<std::int32_t>(ArgumentKind::Current) ||
      kind > static_cast<std::int32_t>(ArgumentKind::Residual))
    reader.fail("unknown argument kind " + std::to_string(kind));
  const std::int32_t horizon = reader.get<std::int32_t>();
  if (horizon < 0) reader.fail("negative horizon");
  ArgumentCentring centring;
  centring.input_speed = reader.get<double>();
  centring.output_speed = reader.get<double>();
  Mlp<float> actor = reader.getNetwork("actor");
  const float log_std = reader.get<float>();
  Mlp<float> critic = reader.getNetwork("critic");
  reader.expectEnd();
  if (actor.shape().inputs() != critic.shape().inputs())
    reader.fail("actor and critic read arguments of different dimensions");

  PolicyWeights weights{static_cast<ArgumentKind>(kind),
                        horizon,
                        centring,
                        std::move(actor),
                        log_std,
                        std::move(critic)};
  if (expected) checkExpectation(path, weights, *expected);
  return weights;
}

}  // namespace ppo_tracking
