"""The paper's qualitative claims, checked against the result rows.

Each claim becomes a line of evidence with a stated criterion, so the
verdicts follow the numbers as more runs land instead of going stale in
prose. Rewards are negative; "better" means a higher mean episodic reward
and "x-fold" the ratio of costs (negated rewards).
"""
import csv
import glob
import os

from result_statistics import mann_whitney_greater, mean_std

SIGNIFICANCE = 0.05
TEN_FOLD_THRESHOLD = 5.0
PI_ROWS = ("PI", "PI+1")


def _row(rows, controller):
    return next((r for r in rows if r["controller"] == controller), None)


def _compare(rows, better, worse):
    """Evidence that row `better` beats row `worse`, or None if one is missing."""
    a, b = _row(rows, better), _row(rows, worse)
    if not a or not b:
        return None
    mean_a, mean_b = mean_std(a["rewards"])[0], mean_std(b["rewards"])[0]
    # A deterministic row has one value: the other row's runs are each
    # compared with it (a rank test on one value can never separate).
    deterministic = a["deterministic"] or b["deterministic"]
    p = float("nan")
    if b["deterministic"]:
        wins, total = sum(m > mean_b for m in a["run_means"]), len(a["run_means"])
        runs = f"{wins}/{total} runs better than {worse}"
    elif a["deterministic"]:
        wins, total = sum(m < mean_a for m in b["run_means"]), len(b["run_means"])
        runs = f"{wins}/{total} runs worse than {better}"
    else:
        _, p = mann_whitney_greater(a["run_means"], b["run_means"])
        runs = f"{a['runs']} vs {b['runs']} runs, one-sided Mann-Whitney p = {p:.2g}"
    return {"better": better, "worse": worse, "mean_better": mean_a, "mean_worse": mean_b,
            "fold": mean_b / mean_a if mean_a != 0 else float("inf"), "p": p,
            "deterministic": deterministic,
            "all_runs_better": deterministic and wins == total, "runs": runs}


def _verdict(evidence, fold_threshold=None):
    if evidence["mean_better"] <= evidence["mean_worse"]:
        return "does not hold"
    if evidence["deterministic"]:
        if not evidence["all_runs_better"]:
            return "better on average, not in every run"
    elif not evidence["p"] < SIGNIFICANCE:
        return "same direction, not significant"
    if fold_threshold and evidence["fold"] < fold_threshold:
        return f"holds, but only {evidence['fold']:.2g}-fold"
    return "holds"


def _evidence_line(claim, experiment, evidence, fold_threshold=None):
    e = evidence
    return (f"| {claim} | {experiment}: {e['better']} {e['mean_better']:.4g} vs {e['worse']} "
            f"{e['mean_worse']:.4g} | {e['fold']:.3g}x | {e['runs']} | "
            f"**{_verdict(e, fold_threshold)}** |")


def _training_rewards(run_dir):
    path = os.path.join(run_dir, "curve.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [float(r["training_reward"]) for r in csv.DictReader(f)]


def _divergence_episode(rewards, window=20, after=500):
    """The last episode of the first window after episode `after` whose mean
    training reward is below the first window's (the untrained policy's)."""
    if len(rewards) < after + window:
        return None
    start = sum(rewards[:window]) / window
    return next((i + window for i in range(after, len(rewards) - window + 1)
                 if sum(rewards[i:i + window]) / window < start), None)


def _divergences(results, experiment, argument):
    """(episodes at which runs diverged, number of runs)."""
    runs = sorted(glob.glob(os.path.join(results, experiment, argument, "run_*", "test.json")))
    episodes = [_divergence_episode(_training_rewards(os.path.dirname(p))) for p in runs]
    return [e for e in episodes if e is not None], len(runs)


def _divergence_text(argument, experiment, episodes, runs):
    text = f"{argument}@{experiment} {len(episodes)}/{runs}"
    return text + (f" (from episode {min(episodes)}..{max(episodes)})" if episodes else "")


def _coefficient_of_variation(row):
    mean, std = mean_std(row["rewards"])
    return std / abs(mean) if mean else float("inf")


def claims_section(summary, results):
    """summary: experiment -> rows ({controller, runs, rewards, run_means,
    deterministic}); deterministic rows (PI, oracle) have one value per episode."""
    lines = ["### The paper's claims, checked", "",
             f"Criteria: a row beats another when its mean is higher and the per-run means "
             f"separate (one-sided exact Mann-Whitney on run means, p < {SIGNIFICANCE}; against "
             f"the deterministic PI, every run better). \"About ten-fold\" holds from "
             f"{TEN_FOLD_THRESHOLD:g}x. PI's spread is large when its std/|mean| over the test "
             f"episodes is more than twice the widest PPO row's. Divergence: a 20-episode mean "
             f"training reward after episode 500 below the first 20 episodes' mean.", "",
             "| claim | comparison (mean episodic reward) | cost ratio | runs | verdict |",
             "|---|---|---:|---|---|"]
    previews = {"smooth": ["GPPO1", "RPPO1"],
                "discontinuities": ["GPPO1", "GPPO3", "RPPO1", "RPPO3"],
                "offsets": ["GPPO1", "RPPO1"]}
    for experiment, arguments in previews.items():
        rows = summary.get(experiment, [])
        for argument in arguments:
            e = _compare(rows, argument, "CPPO")
            if e:
                lines.append(_evidence_line("future values beat CPPO about ten-fold", experiment,
                                            e, TEN_FOLD_THRESHOLD))
    for three, one in (("GPPO3", "GPPO1"), ("RPPO3", "RPPO1")):
        e = _compare(summary.get("discontinuities", []), three, one)
        if e:
            lines.append(_evidence_line("three future values beat one", "discontinuities", e))
    e = _compare(summary.get("offsets", []), "RPPO1", "GPPO1")
    if e:
        lines.append(_evidence_line("residual beats global with offsets", "offsets", e))
    # PI is the package's causal PI; PI+1 the paper's form, whose error sees r_k+1.
    for pi in PI_ROWS:
        for experiment, arguments in previews.items():
            for argument in arguments:
                e = _compare(summary.get(experiment, []), argument, pi)
                if e:
                    lines.append(_evidence_line(f"PPO with preview beats {pi}", experiment, e))

    diverged = {key: _divergences(results, *key) for key in
                (("offsets", "GPPO1"), ("offsets", "RPPO1"), ("smooth", "GPPO1"))}
    if diverged[("offsets", "GPPO1")][1]:
        counts = ", ".join(_divergence_text(a, x, episodes, n)
                           for (x, a), (episodes, n) in diverged.items() if n)
        unstable = diverged[("offsets", "GPPO1")][0] and not any(
            episodes for key, (episodes, _) in diverged.items() if key != ("offsets", "GPPO1"))
        lines.append(f"| GPPO1 is unstable with offsets | diverged training runs: {counts} | | | "
                     f"**{'holds' if unstable else 'does not hold'}** |")

    for name in PI_ROWS:
        for experiment in previews:
            rows = summary.get(experiment, [])
            pi = _row(rows, name)
            ppo = [r for r in rows if r["controller"] in ["CPPO"] + previews[experiment]]
            if not pi or not ppo:
                continue
            widest = max(ppo, key=_coefficient_of_variation)
            pi_cv, ppo_cv = _coefficient_of_variation(pi), _coefficient_of_variation(widest)
            lines.append(f"| {name}'s spread is large | {experiment}: std/\\|mean\\| over test "
                         f"episodes, {name} {pi_cv:.2f} vs widest PPO row "
                         f"({widest['controller']}) {ppo_cv:.2f} | | | "
                         f"**{'holds' if pi_cv > 2 * ppo_cv else 'does not hold'}** |")

    # Beyond the paper: the shift-invariant slip residual against the residual.
    for experiment, (slip, residual) in (("smooth", ("SPPO1", "RPPO1")),
                                         ("offsets", ("SPPO1", "RPPO1")),
                                         ("discontinuities", ("SPPO3", "RPPO3"))):
        e = _compare(summary.get(experiment, []), slip, residual)
        if e:
            lines.append(_evidence_line("beyond: slip residual beats residual", experiment, e))
    return "\n".join(lines) + "\n"
