#!/usr/bin/python3
"""Wall time of a short training run through the ROS graph, with every node a
nodelet of one manager and with a process per node, against the headless
runner, on the same run (same files, bitwise): prints each and the ratios,
the minimum and median over --repeat runs. Needs a sourced catkin workspace
(roslaunch, rosrun ppo_tracking).

    bench/ros_training_time.py --episodes 50 --argument RPPO1 --experiment smooth --repeat 3
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import tempfile
import time


def timed(command):
    """Wall time of `command` and its output."""
    start = time.monotonic()
    output = subprocess.run(command, check=True, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True).stdout
    return time.monotonic() - start, output


def logged_at(output, pattern):
    """Wall stamp of the trainer's first ROS_INFO line matching `pattern`."""
    for line in output.splitlines():
        if re.search(pattern, line):
            return float(re.search(r"\[ INFO\] \[([0-9.]+)", line).group(1))
    raise RuntimeError("no log line matches " + pattern)


def run_seconds(results, experiment, argument):
    with open(os.path.join(results, experiment, argument, "run_00", "test.json")) as summary:
        return json.load(summary)["seconds"]


def graph_run(options, kind, horizon, nodelets):
    """One training run through the graph: its run time, the roslaunch time
    and the trainer's two phases (training with evaluations, test)."""
    with tempfile.TemporaryDirectory() as results:
        wall, log = timed(["roslaunch", "ppo_tracking", "experiment.launch",
                           "experiment:=" + options.experiment, "controller:=" + kind,
                           "horizon:=" + horizon, "mode:=train",
                           "nodelets:=" + ("true" if nodelets else "false"),
                           "episodes:=%d" % options.episodes, "results_root:=" + results]
                          + options.roslaunch_args)
        run = run_seconds(results, options.experiment, options.argument)
    started = logged_at(log, "through the graph")
    trained = logged_at(log, "episode %d/%d" % (options.episodes, options.episodes))
    tested = logged_at(log, "best actor")
    return {"run": run, "process": wall, "train": trained - started, "test": tested - trained}


def headless_run(options):
    with tempfile.TemporaryDirectory() as results:
        wall, _ = timed(["rosrun", "ppo_tracking", "train", "--experiment", options.experiment,
                         "--arguments", options.argument, "--runs", "1",
                         "--episodes", str(options.episodes), "--results", results])
        return {"run": run_seconds(results, options.experiment, options.argument),
                "process": wall}


def spread(runs, key):
    values = [r[key] for r in runs]
    return "%.2f s (median %.2f s)" % (min(values), statistics.median(values))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--argument", default="RPPO1", help="CPPO, GPPO<N>, RPPO<N>")
    parser.add_argument("--experiment", default="smooth")
    parser.add_argument("--repeat", type=int, default=1, help="runs of each; min and median")
    parser.add_argument("--modes", default="nodelets,processes",
                        help="graph modes to run: nodelets (one process), processes (one each)")
    parser.add_argument("roslaunch_args", nargs="*", metavar="ARG:=VALUE",
                        help="more arguments of experiment.launch (callback_group:=)")
    options = parser.parse_args()
    modes = options.modes.split(",")
    if not modes or any(m not in ("nodelets", "processes") for m in modes):
        parser.error("--modes: a comma-separated list of nodelets, processes")
    kind, horizon = options.argument[:4].lower(), options.argument[4:] or "0"

    headless, nodelets, processes = [], [], []
    for _ in range(options.repeat):  # interleaved, so load drifts hit all three alike
        headless.append(headless_run(options))
        if "nodelets" in modes:
            nodelets.append(graph_run(options, kind, horizon, True))
        if "processes" in modes:
            processes.append(graph_run(options, kind, horizon, False))

    print("%s on %s, %d episodes, then the test on the test references; min (median) of %d:"
          % (options.argument, options.experiment, options.episodes, options.repeat))
    print("  headless train:         run %s, process %s"
          % (spread(headless, "run"), spread(headless, "process")))
    best_headless = min(r["run"] for r in headless)
    median_headless = statistics.median(r["run"] for r in headless)
    for name, runs in (("nodelets (one process)", nodelets), ("a process per node", processes)):
        if not runs:
            continue
        print("  graph, %s:" % name)
        print("    run %s, roslaunch %s with master and node start"
              % (spread(runs, "run"), spread(runs, "process")))
        print("    phases: %s training with its evaluations, %s test episodes"
              % (spread(runs, "train"), spread(runs, "test")))
        print("    graph / headless: %.3f (min / min), %.3f (median / median)"
              % (min(r["run"] for r in runs) / best_headless,
                 statistics.median(r["run"] for r in runs) / median_headless))


if __name__ == "__main__":
    main()
