#!/usr/bin/python3
"""Wall time of a short training run through the ROS graph against the
headless runner, on the same run (same files, bitwise): prints both and the
ratio. Needs a sourced catkin workspace (roslaunch, rosrun ppo_tracking).

    bench/ros_training_time.py --episodes 50 --argument RPPO1 --experiment smooth
"""
import argparse
import json
import os
import re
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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--argument", default="RPPO1", help="CPPO, GPPO<N>, RPPO<N>")
    parser.add_argument("--experiment", default="smooth")
    options = parser.parse_args()
    kind, horizon = options.argument[:4].lower(), options.argument[4:] or "0"

    with tempfile.TemporaryDirectory() as graph, tempfile.TemporaryDirectory() as headless:
        graph_wall, graph_log = timed(["roslaunch", "ppo_tracking", "experiment.launch",
                            "experiment:=" + options.experiment, "controller:=" + kind,
                            "horizon:=" + horizon, "mode:=train",
                            "episodes:=%d" % options.episodes, "results_root:=" + graph])
        headless_wall, _ = timed(["rosrun", "ppo_tracking", "train",
                               "--experiment", options.experiment,
                               "--arguments", options.argument, "--runs", "1",
                               "--episodes", str(options.episodes), "--results", headless])
        graph_run = run_seconds(graph, options.experiment, options.argument)
        headless_run = run_seconds(headless, options.experiment, options.argument)
    started = logged_at(graph_log, "through the graph")
    trained = logged_at(graph_log, "episode %d/%d" % (options.episodes, options.episodes))
    tested = logged_at(graph_log, "best actor")

    print("%s on %s, %d episodes, then the test on the test references:"
          % (options.argument, options.experiment, options.episodes))
    print("  headless train:       run %.2f s (process %.2f s)" % (headless_run, headless_wall))
    print("  through the graph:    run %.2f s (roslaunch %.2f s, with master and node start)"
          % (graph_run, graph_wall))
    print("  graph phases:         %.2f s training and evaluation episodes, %.2f s test episodes"
          % (trained - started, tested - trained))
    print("  graph / headless:     %.3f (run), %.3f (process)"
          % (graph_run / headless_run, graph_wall / headless_wall))


if __name__ == "__main__":
    main()
