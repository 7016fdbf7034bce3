#include "ppo_tracking/ppo/adam.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ppo_tracking {

template <typename Scalar>
Adam<Scalar>::Adam(Eigen::Index size, AdamSettings settings)
    : settings_(settings), first_moment_(Vector::Zero(size)), second_moment_(Vector::Zero(size)) {}

template <typename Scalar>
void Adam<Scalar>::step(Scalar* parameters, const Scalar* gradient) {
  step({Segment{parameters, gradient, size()}});
}

template <typename Scalar>
void Adam<Scalar>::step(std::initializer_list<Segment> segments) {
  Eigen::Index total = 0;
  for (const Segment& segment : segments) total += segment.size;
  if (total != size()) throw std::invalid_argument("Adam step: segment sizes do not add up");

  ++steps_;
  const double t = static_cast<double>(steps_);
  const Scalar beta1 = static_cast<Scalar>(settings_.beta1);
  const Scalar beta2 = static_cast<Scalar>(settings_.beta2);
  const Scalar step_size =
      static_cast<Scalar>(settings_.learning_rate / (1.0 - std::pow(settings_.beta1, t)));
  const Scalar root_correction2 =
      static_cast<Scalar>(std::sqrt(1.0 - std::pow(settings_.beta2, t)));
  const Scalar epsilon = static_cast<Scalar>(settings_.epsilon);

  // Chunks small enough to stay in L1 between the three statements, so the
  // moments and parameters stream through memory once per step.
  constexpr Eigen::Index kChunk = 1024;
  Eigen::Index offset = 0;
  for (const Segment& segment : segments) {
    for (Eigen::Index begin = 0; begin < segment.size; begin += kChunk) {
      const Eigen::Index n = std::min(kChunk, segment.size - begin);
      Eigen::Map<Vector> theta(segment.parameters + begin, n);
      Eigen::Map<const Vector> g(segment.gradient + begin, n);
      auto m = first_moment_.segment(offset + begin, n);
      auto v = second_moment_.segment(offset + begin, n);
      m = beta1 * m + (Scalar(1) - beta1) * g;
      v = beta2 * v + (Scalar(1) - beta2) * g.cwiseAbs2();
      theta.array() -= step_size * m.array() / (v.array().sqrt() / root_correction2 + epsilon);
    }
    offset += segment.size;
  }
}

template <typename Scalar>
void Adam<Scalar>::saveState(BinaryWriter& out) const {
  out.put<std::int64_t>(steps_);
  out.putArray(first_moment_.data(), first_moment_.size());
  out.putArray(second_moment_.data(), second_moment_.size());
}

template <typename Scalar>
void Adam<Scalar>::loadState(BinaryReader& in) {
  steps_ = static_cast<long>(in.get<std::int64_t>());
  in.getArray(first_moment_.data(), first_moment_.size(), "Adam first moment");
  in.getArray(second_moment_.data(), second_moment_.size(), "Adam second moment");
}

template class Adam<float>;
template class Adam<double>;

}  // namespace ppo_tracking
