#include <gtest/gtest.h>

#include <stdexcept>

#include "../test_config_dir.hpp"
#include "ppo_tracking/training/best_actor_study.hpp"
#include "ppo_tracking/training/training_run.hpp"
#include "tiny_ppo_config.hpp"

namespace ppo_tracking {
namespace {

PpoConfig studyConfig() {
  PpoConfig config = testing::tinyPpoConfig();
  config.training.episodes = 12;
  config.training.evaluation_period = 1;
  return config;
}

TrainingRun trainedAlone(const Experiment& e, const ArgumentLayout& layout, int references) {
  PpoConfig config = studyConfig();
  config.training.evaluation_references = references;
  TrainingRun run(e, layout, config, 2);
  while (!run.trainingDone()) run.trainEpisode();
  return run;
}

TEST(BestActorStudy, EachChoiceIsTheOneARunWithThatManyEvaluationReferencesMakes) {
  const Experiment e = Experiment::load(testing::configDir(), "smooth");
  const ArgumentLayout layout = ArgumentLayout::parse("RPPO1", e.plant().operating_point);
  const BestActorStudyResult study = studyBestActor(e, layout, studyConfig(), 2, {1, 3});
  ASSERT_EQ(study.choices.size(), 2u);
  EXPECT_EQ(study.evaluations, 12);
  EXPECT_EQ(study.episodes, 12);
  // In this run one and three references choose actors of other episodes.
  EXPECT_NE(study.choices[0].best_episode, study.choices[1].best_episode);
  for (const BestActorChoice& choice : study.choices) {
    SCOPED_TRACE("K = " + std::to_string(choice.references));
    const TrainingRun alone = trainedAlone(e, layout, choice.references);
    EXPECT_EQ(choice.best_episode, alone.bestEpisode());
    EXPECT_EQ(choice.best_evaluation, alone.bestEvaluation());
    EXPECT_EQ(choice.test_rewards, alone.testRewards());
  }
  EXPECT_EQ(study.untrained_evaluation, trainedAlone(e, layout, 1).untrainedEvaluation());
}

TEST(BestActorStudy, CountsBelowOneOrTwiceAreRefused) {
  const Experiment e = Experiment::load(testing::configDir(), "smooth");
  const ArgumentLayout layout = ArgumentLayout::parse("RPPO1", e.plant().operating_point);
  EXPECT_THROW(studyBestActor(e, layout, studyConfig(), 0, {1, 0}), std::invalid_argument);
  EXPECT_THROW(studyBestActor(e, layout, studyConfig(), 0, {5, 5}), std::invalid_argument);
  EXPECT_THROW(studyBestActor(e, layout, studyConfig(), 0, {}), std::invalid_argument);
}

}  // namespace
}  // namespace ppo_tracking
