"""Unit tests of paper_claims (run by ctest: python_result_scripts)."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paper_claims as claims  # noqa: E402


def row(controller, run_means, per_run=2):
    rewards = [m for m in run_means for _ in range(per_run)]
    return {"controller": controller, "runs": len(run_means), "rewards": rewards,
            "run_means": run_means, "deterministic": controller.startswith("PI")}


class DivergenceTest(unittest.TestCase):
    def test_a_collapse_below_the_untrained_level_is_found(self):
        rewards = [-100.0] * 20 + [-1.0] * 580 + [-1e5] * 400
        self.assertEqual(claims._divergence_episode(rewards), 601)

    def test_early_exploration_and_a_steady_run_are_not_divergence(self):
        rewards = [-100.0] * 20 + [-500.0] * 100 + [-1.0] * 880
        self.assertIsNone(claims._divergence_episode(rewards))

    def test_short_curves_cannot_diverge(self):
        self.assertIsNone(claims._divergence_episode([-1.0] * 100))


class VerdictTest(unittest.TestCase):
    def section(self, summary):
        with tempfile.TemporaryDirectory() as results:
            return claims.claims_section(summary, results)

    def line(self, text, claim, experiment):
        return next(l for l in text.splitlines() if l.startswith(f"| {claim} | {experiment}"))

    def test_separated_runs_hold_and_the_fold_threshold_applies(self):
        text = self.section({"smooth": [row("CPPO", [-0.10, -0.11, -0.12, -0.13]),
                                        row("GPPO1", [-0.001, -0.002, -0.001, -0.002]),
                                        row("RPPO1", [-0.05, -0.04, -0.05, -0.04])]})
        claim = "future values beat CPPO about ten-fold"
        self.assertIn("**holds**", self.line(text, claim, "smooth: GPPO1"))
        self.assertIn("**holds, but only 2.6-fold**", self.line(text, claim, "smooth: RPPO1"))

    def test_too_few_runs_are_not_significant(self):
        text = self.section({"smooth": [row("CPPO", [-0.1]), row("GPPO1", [-0.001])]})
        self.assertIn("same direction, not significant",
                      self.line(text, "future values beat CPPO about ten-fold", "smooth: GPPO1"))

    def test_a_worse_row_does_not_hold(self):
        text = self.section({"discontinuities": [row("GPPO1", [-1.4, -1.41, -1.42, -1.43]),
                                                 row("GPPO3", [-1.5, -1.51, -1.52, -1.53])]})
        self.assertIn("does not hold",
                      self.line(text, "three future values beat one", "discontinuities"))

    def test_against_pi_every_run_must_be_better(self):
        text = self.section({"offsets": [row("GPPO1", [-0.05, -0.12]), row("PI", [-0.1])]})
        self.assertIn("1/2 runs better than PI", self.line(text, "PPO with preview beats PI",
                                                           "offsets: GPPO1"))
        self.assertIn("better on average, not in every run",
                      self.line(text, "PPO with preview beats PI", "offsets: GPPO1"))

    def test_preview_rows_are_checked_against_both_pi_forms(self):
        text = self.section({"smooth": [row("RPPO1", [-0.02, -0.03]), row("PI", [-0.1]),
                                        row("PI+1", [-0.001])]})
        self.assertIn("**holds**", self.line(text, "PPO with preview beats PI", "smooth: RPPO1"))
        self.assertIn("**does not hold**",
                      self.line(text, "PPO with preview beats PI+1", "smooth: RPPO1"))


if __name__ == "__main__":
    unittest.main()
