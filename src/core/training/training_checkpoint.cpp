// TrainingRun's checkpoint: everything that decides the rest of the run, so
// a resumed run ends bitwise like an uninterrupted one.
#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/io/binary_archive.hpp"
#include "ppo_tracking/training/training_run.hpp"

namespace ppo_tracking {

namespace {

constexpr char kMagic[9] = "PPOTRKCK";
constexpr std::uint32_t kVersion = 1;

}  // namespace

void TrainingRun::saveCheckpoint(const std::string& path) const {
  BinaryWriter out;
  out.put<std::int32_t>(static_cast<std::int32_t>(layout_.kind()));
  out.put<std::int32_t>(layout_.horizon());
  out.put<std::int32_t>(run_);
  out.put<std::int32_t>(episodes_done_);
  out.put<Random::State>(random_.state());
  agent_.saveState(out);
  buffer_.saveState(out);
  out.putVector(curve_);
  out.put<double>(untrained_evaluation_);
  out.put<double>(best_evaluation_);
  out.put<std::int32_t>(best_episode_);
  out.putArray(best_.actor.parameters().data(), best_.actor.parameters().size());
  out.put<float>(best_.log_std);
  out.putArray(best_.critic.parameters().data(), best_.critic.parameters().size());
  writeFileAtomically(path, out.frame(kMagic, kVersion));
}

void TrainingRun::loadCheckpoint(const std::string& path) {
  BinaryReader in(readFile(path), kMagic, kVersion, "checkpoint " + path);
  const auto kind = in.get<std::int32_t>();
  const auto horizon = in.get<std::int32_t>();
  const auto run = in.get<std::int32_t>();
  if (kind != static_cast<std::int32_t>(layout_.kind()) || horizon != layout_.horizon() ||
      run != run_)
    in.fail("it belongs to argument kind " + std::to_string(kind) + " horizon " +
            std::to_string(horizon) + " run " + std::to_string(run) + ", not " + layout_.name() +
            " run " + std::to_string(run_));
  const auto episodes_done = in.get<std::int32_t>();
  if (episodes_done < 0 || episodes_done > config_.training.episodes)
    in.fail(std::to_string(episodes_done) + " episodes done, outside [0, " +
            std::to_string(config_.training.episodes) + "]");
  episodes_done_ = episodes_done;
  random_ = Random::fromState(in.get<Random::State>());
  agent_.loadState(in);
  buffer_.loadState(in);
  curve_ = in.getVector<CurvePoint>(static_cast<std::size_t>(episodes_done_), "curve");
  untrained_evaluation_ = in.get<double>();
  best_evaluation_ = in.get<double>();
  best_episode_ = in.get<std::int32_t>();
  in.getArray(best_.actor.parameters().data(), best_.actor.parameters().size(), "best actor");
  best_.log_std = in.get<float>();
  in.getArray(best_.critic.parameters().data(), best_.critic.parameters().size(), "best critic");
  in.expectEnd();
}

}  // namespace ppo_tracking
