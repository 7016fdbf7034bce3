#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ppo_tracking {

// A view of r_k .. r_k+N; index 0 is the current reference value.
struct Horizon {
  const double* values;
  int size;  // N + 1
  double operator[](int j) const { return values[j]; }
};

// One reference profile: values r_0 .. r_K for an episode of K steps, and
// the input speed the plant starts from.
class Reference {
 public:
  Reference(std::vector<double> values, double initial_input_speed);

  int steps() const { return static_cast<int>(values_.size()) - 1; }
  double initialInputSpeed() const { return initial_input_speed_; }
  const std::vector<double>& values() const { return values_; }

  // r_k, with values past the episode's end repeating the last value.
  double at(int k) const;
  // Writes r_k .. r_k+N (N + 1 values) to `out`.
  void horizon(int k, int n, double* out) const;

 private:
  std::vector<double> values_;
  double initial_input_speed_;
};

// The header of a CSV reference. By default the first line is "time,value"
// (first column in seconds) or "step,value" (first column a step index);
// a declared `first` column name takes the header "<first>,<value>" only.
struct CsvColumns {
  std::string first;          // empty: "time" or "step" by the header
  bool first_is_time = true;  // with `first`: seconds, or step index 0, 1, 2, ...
  std::string value = "value";
};

struct ReferenceConfig {
  std::string class_name;       // smooth | offsets | discontinuities | csv
  int steps = 100;              // K
  int knots = 8;                // spline knots, equally spaced over the episode
  double knot_amplitude = 1.0;  // knot value = offset + U[0, amplitude)
  std::vector<double> offsets{209.0};
  int min_jumps = 1;  // discontinuities: sign changes ~ U{min..max}
  int max_jumps = 19;
  double jump_amplitude = 0.5;  // square-wave amplitude
  std::string csv_path;         // csv: a recorded profile
  CsvColumns csv_columns;
};

// A family of references; reference `index` of the set named by `seed` is
// always the same profile, whatever else was drawn before.
class ReferenceClass {
 public:
  virtual ~ReferenceClass() = default;
  virtual std::string name() const = 0;
  virtual Reference generate(std::uint64_t seed, std::uint64_t index) const = 0;
};

// Throws std::invalid_argument for an unknown class or inconsistent numbers;
// `time_step` resamples timed CSV profiles.
std::unique_ptr<ReferenceClass> makeReferenceClass(const ReferenceConfig& config, double time_step);

std::vector<Reference> generateReferences(const ReferenceClass& references, std::uint64_t seed,
                                          int count);

}  // namespace ppo_tracking
