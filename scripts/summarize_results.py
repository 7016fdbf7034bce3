#!/usr/bin/python3
"""Builds the paper's tables and figures from the result files.

Reads results/<experiment>/<ARGUMENT>/run_*/{test.json,curve.csv} and
results/<experiment>/evaluation.json (PI and oracle rows, from `evaluate`),
results/<experiment>/trace.csv (from `trace`), the study tables in
results/{generalisation,robustness}/ and the best-actor study in
results/best_actor/, and writes tables.md and tables.json
(every experiment, the claims and the studies) plus PNG figures into the
output folder. A bad result file stops it with an error naming file and field.
"""
import argparse
import csv
import glob
import json
import math
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from best_actor_study import best_actor_section, by_count, study_rows  # noqa: E402
from paper_claims import claims_section  # noqa: E402
from result_files import ResultFileError, read_json, read_rows  # noqa: E402
from result_statistics import mean_std, sample_std  # noqa: E402

PAPER = {
    "smooth": {"CPPO": (-0.303, 0.027), "GPPO1": (-0.035, 0.020), "RPPO1": (-0.030, 0.020),
               "PI": (-0.069, 1.534)},
    "discontinuities": {"CPPO": (-10.936, 0.618), "GPPO1": (-1.597, 0.079),
                        "GPPO3": (-1.499, 0.082), "RPPO1": (-1.614, 0.088),
                        "RPPO3": (-1.510, 0.086), "PI": (-1.747, 2.767)},
    "offsets": {"CPPO": (-0.377, 0.091), "GPPO1": (-0.102, 0.089), "RPPO1": (-0.031, 0.018),
                "PI": (-0.069, 1.541)},
}
ORDER = ["CPPO", "GPPO1", "GPPO3", "RPPO1", "RPPO3", "SPPO1", "SPPO3"]
# The paper's experiments, then the robust-training ones (beyond the paper:
# the same test references, training on randomised plants).
EXPERIMENTS = ["smooth", "discontinuities", "offsets", "smooth_robust", "discontinuities_robust"]


def write_atomically(path, text):
    folder = os.path.dirname(path) or "."
    os.makedirs(folder, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=folder, prefix=".tmp.")
    with os.fdopen(handle, "w") as out:
        out.write(text)
    os.replace(temporary, path)


def save_figure(figure, path):
    folder = os.path.dirname(path) or "."
    os.makedirs(folder, exist_ok=True)
    temporary = os.path.join(folder, ".tmp." + os.path.basename(path))
    figure.savefig(temporary, dpi=120, bbox_inches="tight", format="png")
    plt.close(figure)
    os.replace(temporary, path)


def argument_rank(name):
    return (ORDER.index(name) if name in ORDER else len(ORDER), name)


def ppo_rows(experiment_dir):
    rows = []
    for argument_dir in sorted(glob.glob(os.path.join(experiment_dir, "*", "")),
                               key=lambda d: argument_rank(os.path.basename(d.rstrip("/")))):
        runs = sorted(glob.glob(os.path.join(argument_dir, "run_*", "test.json")))
        if not runs:
            continue
        rewards, run_means = [], []
        for path in runs:
            test = read_json(path, "test_rewards", "test_mean")
            rewards += test["test_rewards"]
            run_means.append(test["test_mean"])
        rows.append({"controller": os.path.basename(argument_dir.rstrip("/")), "runs": len(runs),
                     "rewards": rewards, "run_means": run_means, "deterministic": False})
    return rows


def reference_rows(experiment_dir):
    path = os.path.join(experiment_dir, "evaluation.json")
    if not os.path.exists(path):
        return []
    rows = read_rows(path, "controller", "episodic_rewards", "mean")
    return [{"controller": r["controller"], "runs": 1, "rewards": r["episodic_rewards"],
             "run_means": [r["mean"]], "deterministic": True} for r in rows]


def table(experiment, rows):
    paper = PAPER.get(experiment, {})
    lines = [f"### {experiment}", "",
             "| controller | runs | mean episodic reward | std over test episodes "
             "| std of run means | range of run means | paper mean | paper std |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for row in rows:
        mean, std = mean_std(row["rewards"])
        low, high = min(row["run_means"]), max(row["run_means"])
        over_runs = f"{sample_std(row['run_means']):.4g}" if row["runs"] > 1 else ""
        spread = f"{low:.4g} .. {high:.4g}" if row["runs"] > 1 else ""
        p = paper.get(row["controller"])
        paper_text = f"{p[0]} | {p[1]}" if p else " | "
        lines.append(f"| {row['controller']} | {row['runs']} | {mean:.4g} | {std:.4g} "
                     f"| {over_runs} | {spread} | {paper_text} |")
    return "\n".join(lines) + "\n"


def read_curves(run_dirs, column):
    """Per run, the (episode, value) pairs of one curve.csv column."""
    curves = []
    for run_dir in run_dirs:
        path = os.path.join(run_dir, "curve.csv")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            curves.append([(int(r["episode"]), float(r[column]))
                           for r in csv.DictReader(f) if r[column]])
    return curves


def moving_average(values, window):
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def plot_band(axis, curves, window, label):
    length = min(len(c) for c in curves)
    episodes = [e for e, _ in curves[0][:length]]
    smoothed = [moving_average([v for _, v in c[:length]], window) for c in curves]
    means = [sum(c[i] for c in smoothed) / len(smoothed) for i in range(length)]
    line, = axis.plot(episodes, means, label=f"{label} ({len(curves)} runs)")
    axis.fill_between(episodes, [min(c[i] for c in smoothed) for i in range(length)],
                      [max(c[i] for c in smoothed) for i in range(length)],
                      color=line.get_color(), alpha=0.2)


def plot_training(experiment, experiment_dir, out_dir):
    figure, (training, evaluation) = plt.subplots(1, 2, figsize=(13, 4.5))
    plotted = False
    for argument_dir in sorted(glob.glob(os.path.join(experiment_dir, "*", "")),
                               key=lambda d: argument_rank(os.path.basename(d.rstrip("/")))):
        runs = sorted(glob.glob(os.path.join(argument_dir, "run_*")))
        name = os.path.basename(argument_dir.rstrip("/"))
        train_curves = read_curves(runs, "training_reward")
        if not train_curves:
            continue
        plot_band(training, train_curves, 20, name)
        plot_band(evaluation, read_curves(runs, "evaluation_reward"), 5, name)
        plotted = True
    if not plotted:
        plt.close(figure)
        return None
    training.set_ylabel("training episodic reward (exploring; 20-episode mean)")
    evaluation.set_ylabel("evaluation episodic reward (mean action; 5-point mean)")
    for axis in (training, evaluation):
        axis.set_yscale("symlog", linthresh=1e-4)
        axis.set_xlabel("episode")
        axis.grid(True, alpha=0.3)
        axis.legend()
    figure.suptitle(f"Training on {experiment} references: mean and range over runs")
    path = os.path.join(out_dir, f"{experiment}_training.png")
    save_figure(figure, path)
    return path


def plot_trace(experiment, experiment_dir, out_dir):
    path = os.path.join(experiment_dir, "trace.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    labels = [k.split(":", 1)[1] for k in rows[0] if k.startswith("w_in:")]
    steps = [int(r["step"]) for r in rows]
    figure, (speeds, torques) = plt.subplots(1, 2, figsize=(12, 4))
    speeds.plot(steps, [float(r["reference"]) for r in rows], "k--", label="reference", linewidth=2)
    for label in labels:
        speeds.plot(steps, [float(r["w_in:" + label]) for r in rows], label=label)
        torque = [(int(r["step"]), float(r["T_cl:" + label])) for r in rows if r["T_cl:" + label]]
        torques.step([k for k, _ in torque], [t for _, t in torque], where="post", label=label)
    speeds.set_xlabel("step k (10 ms)")
    speeds.set_ylabel("input speed w_in (rad/s)")
    speeds.set_title(f"{experiment}: input speed and reference")
    torques.set_xlabel("step k (10 ms)")
    torques.set_ylabel("clutch torque T_cl (Nm)")
    torques.set_title(f"{experiment}: control inputs")
    for axis in (speeds, torques):
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=8)
    out = os.path.join(out_dir, f"{experiment}_tracking.png")
    save_figure(figure, out)
    return out


def plot_rewards(experiment, rows, out_dir):
    if not rows:
        return None
    figure, axis = plt.subplots(figsize=(7, 4))
    names = [r["controller"] for r in rows]
    stats = [mean_std(r["rewards"]) for r in rows]
    costs = [max(-m, 1e-9) for m, _ in stats]
    axis.bar(names, costs, yerr=[s for _, s in stats], capsize=4, color="tab:blue", alpha=0.7,
             label="ours (mean, std over test episodes)")
    runs = [(i, -m) for i, r in enumerate(rows) if r["runs"] > 1 for m in r["run_means"]]
    if runs:
        axis.scatter([i for i, _ in runs], [max(c, 1e-9) for _, c in runs], color="black", s=8,
                     zorder=3, label="mean of one run")
    paper = PAPER.get(experiment, {})
    xs = [i for i, n in enumerate(names) if n in paper]
    axis.scatter(xs, [-paper[names[i]][0] for i in xs], color="tab:red", zorder=3, label="paper mean")
    axis.set_yscale("log")
    axis.set_ylabel("cost = -mean episodic reward (log)")
    axis.set_title(f"Test references, {experiment}")
    axis.grid(True, axis="y", alpha=0.3)
    axis.legend()
    plt.setp(axis.get_xticklabels(), rotation=30, ha="right")
    out = os.path.join(out_dir, f"{experiment}_test_rewards.png")
    save_figure(figure, out)
    return out


def plot_best_actor(results, out_dir):
    """The best-actor study, a panel per row: the test cost of each run's
    chosen actor against K (a grey line per run) and the mean of the runs."""
    rows = study_rows(results)
    if not rows:
        return None
    figure, axes = plt.subplots(1, len(rows), figsize=(4.5 * len(rows), 4), squeeze=False)
    for axis, ((experiment, argument), studies) in zip(axes[0], sorted(rows.items())):
        counts = sorted(by_count(studies[0]))
        costs = [[-by_count(s)[c]["test_mean"] for c in counts] for s in studies]
        for run in costs:
            axis.plot(counts, run, color="tab:gray", alpha=0.6, marker="o", markersize=3)
        axis.plot(counts, [sum(run[i] for run in costs) / len(costs) for i in range(len(counts))],
                  color="tab:red", linewidth=2, marker="o", label="mean of the runs")
        lowest, highest = min(map(min, costs)), max(map(max, costs))
        if lowest > 0 and highest / lowest > 3:
            axis.set_yscale("log")
        axis.set_xticks(counts)
        axis.set_xlabel("evaluation references K")
        axis.set_title(f"{argument} on {experiment} ({len(studies)} runs)")
        axis.grid(True, alpha=0.3)
        axis.legend()
    axes[0][0].set_ylabel("cost = -mean test reward of the chosen actor")
    figure.suptitle("Best actor chosen by K evaluation references: each run (grey) and their mean")
    out = os.path.join(out_dir, "best_actor.png")
    save_figure(figure, out)
    return out


class Matrix:
    """A controller x column table of (mean, std) cells, as markdown and heatmap."""

    def __init__(self, title, name):
        self.title, self.name, self.cells, self.rows, self.columns = title, name, {}, [], []
        self.runs = {}

    def add(self, row, column, mean, std, runs):
        if row not in self.rows:
            self.rows.append(row)
            self.runs[row] = runs
        if column not in self.columns:
            self.columns.append(column)
        self.cells[(row, column)] = (mean, std)

    def markdown(self, figure):
        lines = [f"### {self.title}", "", f"![]({os.path.basename(figure)})", "",
                 "| | runs | " + " | ".join(self.columns) + " |",
                 "|---|---:|" + "---:|" * len(self.columns)]
        for row in self.rows:
            values = []
            for column in self.columns:
                cell = self.cells.get((row, column))
                values.append(f"{cell[0]:.4g} ({cell[1]:.3g})" if cell else "")
            lines.append(f"| {row} | {self.runs[row]} | " + " | ".join(values) + " |")
        return "\n".join(lines) + "\n"

    def heatmap(self, out_dir):
        """log10 of the cost (-mean) per cell, each annotated with its mean."""
        costs = [[math.log10(max(-self.cells[(r, c)][0], 1e-6)) if (r, c) in self.cells
                  else float("nan") for c in self.columns] for r in self.rows]
        figure, axis = plt.subplots(figsize=(1.6 * len(self.columns) + 3, 0.4 * len(self.rows) + 2))
        image = axis.imshow(costs, cmap="viridis", aspect="auto")
        for i, row in enumerate(self.rows):
            for j, column in enumerate(self.columns):
                if (row, column) in self.cells:
                    bright = image.norm(costs[i][j]) > 0.6
                    axis.text(j, i, f"{self.cells[(row, column)][0]:.3g}", ha="center",
                              va="center", fontsize=7, color="black" if bright else "white")
        axis.set_xticks(range(len(self.columns)), self.columns, rotation=30, ha="right")
        axis.set_yticks(range(len(self.rows)), self.rows)
        figure.colorbar(image, ax=axis, label="log10 cost (-mean episodic reward)")
        axis.set_title(self.title, fontsize=9)
        out = os.path.join(out_dir, f"{self.name}.png")
        save_figure(figure, out)
        return out


def generalisation_matrix(results):
    files = sorted(glob.glob(os.path.join(results, "generalisation", "*.json")))
    if not files:
        return []
    table = Matrix("Generalisation: mean (std) episodic reward of controllers trained on one "
                   "class (label@class) on the test references of every class (runs pooled)",
                   "generalisation")
    for path in files:
        tested = os.path.splitext(os.path.basename(path))[0]
        for row in read_rows(path, "controller", "mean", "std", "runs"):
            table.add(row["controller"], tested, row["mean"], row["std"], row["runs"])
    return [table]


def robustness_matrices(results):
    tables = []
    for path in sorted(glob.glob(os.path.join(results, "robustness", "*.json"))):
        experiment = os.path.splitext(os.path.basename(path))[0]
        table = Matrix(f"Robustness on {experiment}: mean (std) episodic reward, "
                       "controllers designed/trained on the nominal plant, *-robust rows trained "
                       "on randomised plants (runs pooled)",
                       f"{experiment}_robustness")
        for row in read_rows(path, "controller", "mean", "std", "runs"):
            controller, scenario = row["controller"].split(" @ ", 1)
            table.add(controller, scenario, row["mean"], row["std"], row["runs"])
        tables.append(table)
    return tables


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--results", default="results")
    parser.add_argument("--output", default="docs/results")
    args = parser.parse_args()

    sections, summary, rows_by_experiment = [], {}, {}
    for experiment in EXPERIMENTS:
        experiment_dir = os.path.join(args.results, experiment)
        if not os.path.isdir(experiment_dir):
            continue
        rows = ppo_rows(experiment_dir) + reference_rows(experiment_dir)
        if not rows:
            continue
        sections.append(table(experiment, rows))
        rows_by_experiment[experiment] = rows
        summary[experiment] = [dict(zip(("mean", "std"), mean_std(r["rewards"])),
                                    controller=r["controller"], runs=r["runs"],
                                    std_of_run_means=sample_std(r["run_means"]),
                                    run_means=r["run_means"]) for r in rows]
        for figure in (plot_training(experiment, experiment_dir, args.output),
                       plot_trace(experiment, experiment_dir, args.output),
                       plot_rewards(experiment, rows, args.output)):
            if figure:
                print(f"wrote {figure}")
    if not sections:
        print(f"summarize_results: no results under {args.results}/", file=sys.stderr)
        return 1
    sections.append(claims_section(rows_by_experiment, args.results))
    for study in generalisation_matrix(args.results) + robustness_matrices(args.results):
        figure = study.heatmap(args.output)
        print(f"wrote {figure}")
        sections.append(study.markdown(figure))
    best_actor = best_actor_section(args.results)
    if best_actor:
        figure = plot_best_actor(args.results, args.output)
        print(f"wrote {figure}")
        sections.append(best_actor + f"\n![best actor by K]({os.path.basename(figure)})\n")
    write_atomically(os.path.join(args.output, "tables.md"), "\n".join(sections))
    write_atomically(os.path.join(args.output, "tables.json"), json.dumps(summary, indent=1) + "\n")
    print("\n".join(sections))
    print(f"wrote {args.output}/tables.md and tables.json")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except ResultFileError as error:
        print(f"summarize_results: error: {error}", file=sys.stderr)
        sys.exit(1)
