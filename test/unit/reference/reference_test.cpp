#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../temporary_directory.hpp"
#include "../test_config_dir.hpp"
#include "ppo_tracking/experiment.hpp"
#include "ppo_tracking/io/config_section.hpp"
#include "ppo_tracking/reference/cubic_spline.hpp"
#include "ppo_tracking/reference/reference_classes.hpp"

namespace ppo_tracking {
namespace {

ReferenceConfig config(const std::string& name) {
  ReferenceConfig c;
  c.class_name = name;
  if (name == "offsets") c.offsets = {109.0, 209.0, 309.0, 409.0, 509.0};
  return c;
}

TEST(CubicSpline, InterpolatesKnotsAndReproducesCubics) {
  // A not-a-knot spline through samples of a cubic is that cubic.
  const auto cubic = [](double x) { return 0.001 * x * x * x - 0.05 * x * x + x + 3.0; };
  std::vector<double> knots;
  for (int i = 0; i < 8; ++i) knots.push_back(cubic(i * 100.0 / 7));
  const UniformCubicSpline spline(knots, 100.0);
  for (double x = 0.0; x <= 100.0; x += 3.7) EXPECT_NEAR(spline(x), cubic(x), 1e-9);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(spline(i * 100.0 / 7), knots[i], 1e-9);
}

TEST(SmoothReference, HasStepsPlusOneValuesNearTheKnotRange) {
  const auto references = makeReferenceClass(config("smooth"), 0.01);
  for (int i = 0; i < 50; ++i) {
    const Reference r = references->generate(7, i);
    ASSERT_EQ(r.steps(), 100);
    EXPECT_EQ(r.initialInputSpeed(), 209.0);
    // Knots lie in [209, 210); the spline between them overshoots a little.
    for (double v : r.values()) {
      EXPECT_GT(v, 208.0);
      EXPECT_LT(v, 211.0);
    }
  }
}

TEST(SmoothReference, PassesThroughEightKnotsInRange) {
  // Knots sit at k = i * 100 / 7; k = 0 and k = 100 are knots themselves.
  const auto references = makeReferenceClass(config("smooth"), 0.01);
  const Reference r = references->generate(11, 3);
  for (const int k : {0, 100}) {
    EXPECT_GE(r.at(k), 209.0);
    EXPECT_LT(r.at(k), 210.0);
  }
}

TEST(SmoothReference, SameSeedSameReferenceDifferentSeedsDiffer) {
  const auto references = makeReferenceClass(config("smooth"), 0.01);
  EXPECT_EQ(references->generate(5, 2).values(), references->generate(5, 2).values());
  EXPECT_NE(references->generate(5, 2).values(), references->generate(6, 2).values());
  EXPECT_NE(references->generate(5, 2).values(), references->generate(5, 3).values());
}

TEST(OffsetReference, DrawsEveryOffsetOfTheSetAndStartsThere) {
  const auto references = makeReferenceClass(config("offsets"), 0.01);
  std::set<double> seen;
  for (int i = 0; i < 200; ++i) {
    const Reference r = references->generate(9, i);
    seen.insert(r.initialInputSpeed());
    EXPECT_NEAR(r.at(50), r.initialInputSpeed() + 0.5, 1.5);
  }
  EXPECT_EQ(seen, (std::set<double>{109.0, 209.0, 309.0, 409.0, 509.0}));
}

TEST(DiscontinuousReference, JumpCountsCoverOneToNineteen) {
  const auto references = makeReferenceClass(config("discontinuities"), 0.01);
  const auto smooth = makeReferenceClass(config("smooth"), 0.01);
  std::set<int> counts;
  for (int i = 0; i < 400; ++i) {
    const Reference r = references->generate(13, i);
    // The square wave is what remains after removing the smooth part drawn
    // first from the same stream.
    const Reference base = smooth->generate(13, i);
    int jumps = 0;
    for (int k = 1; k <= r.steps(); ++k) {
      const double step = (r.at(k) - base.at(k)) - (r.at(k - 1) - base.at(k - 1));
      if (std::abs(step) > 0.5) {
        EXPECT_NEAR(std::abs(step), 1.0, 1e-9);
        ++jumps;
      }
    }
    counts.insert(jumps);
  }
  EXPECT_EQ(*counts.begin(), 1);
  EXPECT_EQ(*counts.rbegin(), 19);
  EXPECT_EQ(counts.size(), 19u);
}

TEST(DiscontinuousReference, SquareWaveHasExactlyNSignChanges) {
  for (int n = 1; n <= 19; ++n) {
    int changes = 0;
    for (int k = 1; k <= 100; ++k)
      changes += SquareWaveReference::squareWave(k, 100, n, 0.5) !=
                 SquareWaveReference::squareWave(k - 1, 100, n, 0.5);
    EXPECT_EQ(changes, n) << "n = " << n;
    EXPECT_EQ(SquareWaveReference::squareWave(0, 100, n, 0.5), 0.5);
  }
}

TEST(Experiment, OneTestReferenceIsThatOfTheSet) {
  for (const char* name : {"smooth", "discontinuities", "offsets"}) {
    const Experiment experiment = Experiment::load(testing::configDir(), name);
    const std::vector<Reference> set = experiment.testReferences();
    for (int index : {0, 1, 57, static_cast<int>(set.size()) - 1})
      EXPECT_EQ(experiment.testReference(index).values(), set[index].values())
          << name << " test reference " << index;
  }
}

TEST(Reference, HorizonPadsWithLastValue) {
  const Reference r({1.0, 2.0, 3.0}, 1.0);
  double h[4];
  r.horizon(1, 3, h);
  EXPECT_EQ(h[0], 2.0);
  EXPECT_EQ(h[1], 3.0);
  EXPECT_EQ(h[2], 3.0);
  EXPECT_EQ(h[3], 3.0);
  EXPECT_THROW(r.at(-1), std::out_of_range);
}

TEST(CsvReference, RoundTripsAGeneratedReference) {
  TemporaryDirectory dir;
  const Reference original = makeReferenceClass(config("smooth"), 0.01)->generate(1, 1);
  writeReferenceCsv(dir.path("r.csv"), original);
  ReferenceConfig c = config("csv");
  c.csv_path = dir.path("r.csv");
  const Reference loaded = makeReferenceClass(c, 0.01)->generate(0, 0);
  EXPECT_EQ(loaded.values(), original.values());
  EXPECT_EQ(loaded.initialInputSpeed(), original.at(0));
}

TEST(CsvReference, ResamplesTimedProfile) {
  TemporaryDirectory dir;
  const std::string path = dir.write("t.csv", "time,value\n0.0,200\n0.02,202\n0.05,205\n");
  const Reference r = CsvReference(path, 0.01).generate(0, 0);
  ASSERT_EQ(r.steps(), 5);
  EXPECT_NEAR(r.at(1), 201.0, 1e-9);
  EXPECT_NEAR(r.at(3), 203.0, 1e-9);
  EXPECT_NEAR(r.at(5), 205.0, 1e-9);
}

void expectCsvError(const std::string& content, const std::string& fragment,
                    const CsvColumns& columns = {}) {
  TemporaryDirectory dir;
  const std::string path = dir.write("bad.csv", content);
  try {
    CsvReference(path, 0.01, columns);
    FAIL() << "accepted: " << content;
  } catch (const CsvReferenceError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(CsvReference, RejectsMalformedFilesWithLineNumber) {
  expectCsvError("step,value\n0,209\n1,abc\n", "bad.csv:3: value 'abc'");
  expectCsvError("step,value\n0,209\n2,210\n", "bad.csv:3: step 2 out of order");
  expectCsvError("step,value\n0,209\n1,210,5\n", "bad.csv:3: expected two columns");
  expectCsvError("speed,value\n0,209\n", "bad.csv:1: expected header");
  expectCsvError("time,value\n0,209\n0,210\n", "bad.csv:3: time 0 does not increase");
  expectCsvError("step,value\n0,nan\n1,2\n", "bad.csv:2: value 'nan'");
  expectCsvError("step,value\n0,209\n", "needs at least two rows");
  expectCsvError("", "no header line");
}

TEST(ReferenceFactory, RejectsUnknownClass) {
  EXPECT_THROW(makeReferenceClass(config("zigzag"), 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace ppo_tracking

namespace ppo_tracking {
namespace {

TEST(CsvReference, DeclaredColumnNames) {
  TemporaryDirectory dir;
  CsvColumns timed{"time_s", true, "w_ref_rad_s"};
  const std::string path = dir.write("t.csv", "time_s,w_ref_rad_s\n0.0,200\n0.02,202\n0.05,205\n");
  const Reference r = CsvReference(path, 0.01, timed).generate(0, 0);
  ASSERT_EQ(r.steps(), 5);
  EXPECT_NEAR(r.at(1), 201.0, 1e-9);
  CsvColumns stepped{"k", false, "speed"};
  const Reference s =
      CsvReference(dir.write("s.csv", "k,speed\n0,209\n1,210\n"), 0.01, stepped).generate(0, 0);
  EXPECT_EQ(s.values(), (std::vector<double>{209, 210}));
  expectCsvError("time,value\n0,209\n1,210\n",
                 "bad.csv:1: expected header 'time_s,w_ref_rad_s' (the experiment's time_column "
                 "and value_column), got 'time,value'",
                 timed);
  expectCsvError("k,speed\n0,209\n2,210\n", "bad.csv:3: step 2 out of order", stepped);
  expectCsvError("k,speed\n0,209\n1,fast\n", "bad.csv:3: speed 'fast'", stepped);
  CsvColumns value_only{"", true, "rpm"};
  EXPECT_EQ(CsvReference(dir.write("v.csv", "step,rpm\n0,1\n1,2\n"), 0.01, value_only)
                .generate(0, 0)
                .steps(),
            1);
  expectCsvError("step,value\n0,1\n1,2\n", "expected header 'step,rpm' or 'time,rpm'", value_only);
}

TEST(CsvReference, SpanIsBoundedBeforeAllocating) {
  expectCsvError("time,value\n0,209\n1e7,209\n",
                 "bad.csv: spans 1e+07 s from 0 s, more than 1000000 time steps of 0.01 s");
  expectCsvError("time,value\n0,209\n1e308,209\n", "bad.csv: spans 1e+308 s from 0 s");
  expectCsvError("time,value\n-1e308,209\n1e308,209\n", "spans inf s");
  expectCsvError("time,value\n0,209\n0.005,209\n",
                 "bad.csv: spans 0.005 s, less than one time step (0.01 s)");
  TemporaryDirectory dir;
  EXPECT_EQ(
      CsvReference(dir.write("max.csv", "time,value\n0,1\n10000,2\n"), 0.01).generate(0, 0).steps(),
      CsvReference::kMaxCsvSteps);
}

TEST(CsvReference, ExperimentDeclaresTheColumns) {
  TemporaryDirectory dir;
  dir.write("p.csv", "time_s,w_ref_rad_s\n0,200\n0.03,203\n");
  const std::string head =
      "experiment:\n  name: p\n  reference:\n    class: csv\n    csv_path: p.csv\n";
  const std::string tail =
      "  reward_beta: 0.0\n  lag:\n    enabled: false\n    cutoff_frequency: 100.0\n"
      "  seeds:\n    training: 1\n    evaluation: 2\n    test: 3\n"
      "  training_references: 1\n  test_references: 1\n";
  const ExperimentConfig c = loadExperimentConfig(dir.write(
      "p.yaml", head + "    time_column: time_s\n    value_column: w_ref_rad_s\n" + tail));
  EXPECT_EQ(c.reference.csv_columns.first, "time_s");
  EXPECT_TRUE(c.reference.csv_columns.first_is_time);
  EXPECT_EQ(makeReferenceClass(c.reference, 0.01)->generate(0, 0).steps(), 3);
  try {
    loadExperimentConfig(
        dir.write("q.yaml", head + "    time_column: t\n    step_column: k\n" + tail));
    FAIL() << "accepted time_column and step_column";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("experiment.reference.step_column: give time_column "
                        "or step_column, not both"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace ppo_tracking
