"""Unit tests of compliant_claims (run by ctest: python_result_scripts)."""
import csv
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compliant_claims as claims  # noqa: E402


def row(controller, run_means, per_run=2, deterministic=False):
    rewards = [m for m in run_means for _ in range(per_run)]
    return {"controller": controller, "runs": len(run_means), "rewards": rewards,
            "run_means": run_means, "deterministic": deterministic}


def reference(controller, mean):
    return row(controller, [mean], deterministic=True)


def line(text, question, experiment):
    return next(l for l in text.splitlines() if l.startswith(f"| {question} | {experiment}"))


def section(summary, results=""):
    return claims.compliant_claims_section(summary, results)


class CompliantClaimsTest(unittest.TestCase):
    def test_no_compliant_experiment_gives_no_section(self):
        self.assertIsNone(section({"smooth": [row("RPPO1", [-1.0])]}))

    def test_preview_rows_meet_pi_next_and_the_oracle_of_their_own_horizon(self):
        text = section({"compliant_discontinuities": [
            row("RPPO3", [-10.0, -11.0, -12.0]), row("RPPO5", [-8.0, -30.0]),
            reference("PI+1", -20.0), reference("oracle1", -600.0), reference("oracle3", -9.0)]})
        self.assertIn("**holds**", line(text, "preview PPO beats PI+1",
                                        "compliant_discontinuities: RPPO3"))
        self.assertIn("better on average, not in every run",
                      line(text, "preview PPO beats PI+1", "compliant_discontinuities: RPPO5"))
        # RPPO3 meets oracle3; RPPO5, without an oracle5 row, the longest below it.
        self.assertIn("RPPO3 -11 vs oracle3 -9", line(
            text, "preview PPO beats the mismatched oracle", "compliant_discontinuities: RPPO3"))
        self.assertIn("**does not hold**", line(
            text, "preview PPO beats the mismatched oracle", "compliant_discontinuities: RPPO3"))
        self.assertIn("vs oracle3", line(text, "preview PPO beats the mismatched oracle",
                                         "compliant_discontinuities: RPPO5"))

    def test_more_preview_and_the_gap_to_the_true_oracle(self):
        text = section({"compliant_smooth": [
            row("RPPO1", [-3.0, -3.1, -3.2, -3.3]), row("RPPO3", [-1.0, -1.1, -1.2, -1.3]),
            reference("true_oracle3_hold10", -0.8)]})
        self.assertIn("**holds**", line(text, "more preview helps", "compliant_smooth: RPPO3"))
        gap = line(text, "the true-model oracle beats preview PPO (the gap left)",
                   "compliant_smooth: true_oracle3_hold10")
        self.assertIn("true_oracle3_hold10 -0.8 vs RPPO3 -1.15", gap)
        # The oracle's one value against each run, not a rank test on it.
        self.assertIn("4/4 runs worse than true_oracle3_hold10", gap)
        self.assertIn("**holds**", gap)

    def test_a_run_past_the_true_oracle_leaves_it_better_on_average_only(self):
        text = section({"compliant_discontinuities": [
            row("RPPO5", [-5.0, -30.0, -40.0]), reference("true_oracle5_hold10", -6.6)]})
        gap = line(text, "the true-model oracle beats preview PPO (the gap left)",
                   "compliant_discontinuities: true_oracle5_hold10")
        self.assertIn("2/3 runs worse than true_oracle5_hold10", gap)
        self.assertIn("better on average, not in every run", gap)

    def test_the_robust_row_is_compared_with_the_nominal_one(self):
        text = section({
            "compliant_discontinuities": [row("RPPO3", [-10.0, -11.0, -12.0, -13.0])],
            "compliant_discontinuities_robust": [row("RPPO3", [-20.0, -21.0, -22.0, -23.0])]})
        self.assertIn("**does not hold**", line(
            text, "robust training beats nominal on the nominal plant",
            "compliant_discontinuities: RPPO3-robust"))

    def test_diverged_runs_are_counted_per_row(self):
        with tempfile.TemporaryDirectory() as results:
            for run, collapse in (("run_00", True), ("run_01", False)):
                folder = os.path.join(results, "compliant_smooth", "RPPO3", run)
                os.makedirs(folder)
                open(os.path.join(folder, "test.json"), "w").close()
                rewards = [-100.0] * 20 + [-1.0] * 580 + [-1e5 if collapse else -1.0] * 400
                with open(os.path.join(folder, "curve.csv"), "w", newline="") as f:
                    out = csv.writer(f)
                    out.writerow(["episode", "training_reward"])
                    out.writerows([i + 1, r] for i, r in enumerate(rewards))
            text = section({"compliant_smooth": [row("RPPO3", [-1.0, -2.0]),
                                                 reference("PI+1", -3.0)]}, results)
        self.assertIn("RPPO3@compliant_smooth 1/2 (from episode 601..601)",
                      line(text, "training diverges", "diverged training runs"))


if __name__ == "__main__":
    unittest.main()
