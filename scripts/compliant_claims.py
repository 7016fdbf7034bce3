"""Issue 27's questions on the compliant plant, checked as the paper's claims
are (paper_claims.py: the same criteria and verdicts): does preview PPO beat
PI+1 and the oracle designed on the paper's rigid model (the mismatched
design), does more preview help, and how far is it from the oracle on the
true model? The rows are those of summarize_results (evaluation.json labels
oracle<N> and true_oracle<N>_hold10 for the oracles)."""
from paper_claims import (SIGNIFICANCE, TEN_FOLD_THRESHOLD, _compare, _divergence_text,
                          _divergences, _evidence_line)

EXPERIMENTS = ("compliant_smooth", "compliant_discontinuities", "compliant_offsets")
PREVIEW = {"compliant_smooth": ["GPPO3", "RPPO1", "RPPO3", "RPPO5", "SPPO3"],
           "compliant_discontinuities": ["GPPO3", "RPPO1", "RPPO3", "RPPO5", "SPPO3"],
           "compliant_offsets": ["RPPO1", "SPPO1"]}
# Longer preview against shorter, the pilot's RPPO8 included where it ran.
MORE_PREVIEW = (("RPPO3", "RPPO1"), ("RPPO5", "RPPO3"), ("RPPO8", "RPPO5"))
TRUE_ORACLE_HOLD = 10


def _preview_length(argument):
    return int(argument[4:])


def _mismatched_oracle(rows, argument):
    """The rigid-model oracle with the argument's preview, or with the
    longest preview evaluated below it."""
    n = _preview_length(argument)
    for horizon in range(n, -1, -1):
        if any(r["controller"] == f"oracle{horizon}" for r in rows):
            return f"oracle{horizon}"
    return None


def compliant_claims_section(summary, results):
    """summary: experiment -> rows ({controller, runs, rewards, run_means,
    deterministic}); results: the folder of the runs' curve.csv files; None
    when the summary holds no compliant experiment."""
    if not set(summary) & set(EXPERIMENTS):
        return None
    lines = ["### The compliant plant's questions, checked", "",
             f"Criteria as for the paper's claims: a row beats another when its mean is higher "
             f"and the per-run means separate (one-sided exact Mann-Whitney on run means, "
             f"p < {SIGNIFICANCE}; against a deterministic row, PI or an oracle, every run "
             f"on the right side of it); \"about ten-fold\" from {TEN_FOLD_THRESHOLD:g}x. oracle<N> is the "
             f"preview oracle on the paper's rigid model (the mismatched design); "
             f"true_oracle<N>_hold{TRUE_ORACLE_HOLD} optimises on the true plant. Divergence "
             f"as for the paper's GPPO1: a 20-episode mean training reward after episode 500 "
             f"below the first 20 episodes' mean.", "",
             "| question | comparison (mean episodic reward) | cost ratio | runs | verdict |",
             "|---|---|---:|---|---|"]

    def add(question, experiment, better, worse, threshold=None):
        evidence = _compare(summary.get(experiment, []), better, worse)
        if evidence:
            lines.append(_evidence_line(question, experiment, evidence, threshold))

    for experiment, arguments in PREVIEW.items():
        for argument in arguments:
            add("preview PPO beats PI+1", experiment, argument, "PI+1")
    for experiment, arguments in PREVIEW.items():
        rows = summary.get(experiment, [])
        for argument in arguments:
            oracle = _mismatched_oracle(rows, argument)
            if oracle:
                add("preview PPO beats the mismatched oracle", experiment, argument, oracle)
    for experiment in EXPERIMENTS:
        for longer, shorter in MORE_PREVIEW:
            add("more preview helps", experiment, longer, shorter)
    for experiment, arguments in PREVIEW.items():
        for argument in arguments:
            add("future values beat CPPO about ten-fold", experiment, argument, "CPPO",
                TEN_FOLD_THRESHOLD)
    for experiment, arguments in PREVIEW.items():
        for argument in arguments:
            oracle = f"true_oracle{_preview_length(argument)}_hold{TRUE_ORACLE_HOLD}"
            add("the true-model oracle beats preview PPO (the gap left)", experiment, oracle,
                argument)
    robust = [dict(r, controller="RPPO3-robust")
              for r in summary.get("compliant_discontinuities_robust", [])
              if r["controller"] == "RPPO3"]
    evidence = _compare(robust + summary.get("compliant_discontinuities", []), "RPPO3-robust",
                        "RPPO3")
    if evidence:
        lines.append(_evidence_line("robust training beats nominal on the nominal plant",
                                    "compliant_discontinuities", evidence))
    diverged = [_divergence_text(row["controller"], experiment,
                                 *_divergences(results, experiment, row["controller"]))
                for experiment in EXPERIMENTS for row in summary.get(experiment, [])
                if not row["deterministic"]]
    if diverged:
        lines.append(f"| training diverges | diverged training runs: {', '.join(diverged)} "
                     f"| | | (a count) |")
    return "\n".join(lines) + "\n"
