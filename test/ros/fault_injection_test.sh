#!/usr/bin/env bash
# Faults injected into a running lock-step evaluation (PI on smooth, a
# process per node, test/ros/fault_graph.launch with the seeded relay
# test/ros/fault_relay.py), each ending with the same results or a named
# error, never a hang, and nothing lost:
#   duplicated ShaftSpeeds into the controller, duplicated ClutchTorque into
#   the plant, and a controller whose every answer comes 20 ms late: the
#   evaluator exits 0 with the headless evaluate's rewards, bitwise (and the
#   relay did duplicate);
#   dropped ShaftSpeeds, a controller answering 0.5 s late (an episode
#   takes longer than the evaluator's 3 s timeout), an external plant that
#   stops publishing (SIGSTOP) and one killed (SIGKILL) mid-episode: the
#   evaluator exits non-zero with
#   its FAILED line naming the cause, writes no results file, and the
#   episodes it finished are kept, bitwise the headless ones.
# Needs the catkin devel space sourced.
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/launch_test.bash"
gains="$root/test/ros/pi_gains_paper.yaml"
"$(catkin_find --first-only --libexec ppo_tracking)/evaluate" --experiment smooth \
  --pi-gains "$gains" --output "$work/headless.json" >/dev/null
stopped=
trap 'if [ -n "$stopped" ]; then kill -CONT "$stopped" 2>/dev/null; fi; cleanup' EXIT

graph() {  # name episodes fault_graph.launch-args...: in the background
  local name=$1 episodes=$2
  shift 2
  rm -f "$work/$name.json" "$work/$name.json.partial.csv" "$work/$name.status"
  launch "$work/$name.log" roslaunch -p "$port" "$root/test/ros/fault_graph.launch" \
    episodes:="$episodes" output:="$work/$name.json" status_file:="$work/$name.status" "$@"
}
ended() {  # name: waits for the launch (up to 120 s); the evaluator must have written its exit code
  for _ in $(seq 1200); do kill -0 "$launch_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$launch_pid" 2>/dev/null && { tail -20 "$work/$1.log"; fail "$1: still running after 120 s"; }
  wait "$launch_pid" || true
  launch_pid=
  [ -s "$work/$1.status" ] || { tail -20 "$work/$1.log"; fail "$1: the evaluator wrote no exit code"; }
}
compare() {  # name file kind [episodes]: the rewards of the results JSON or the partial
  # file are the headless ones (and as many as episodes)
  /usr/bin/python3 - "$work/headless.json" "$2" "$3" "$1" "$4" <<'PY'
import csv, json, sys
headless_path, path, kind, name, episodes = sys.argv[1:]
(headless,) = (row["episodic_rewards"] for row in json.load(open(headless_path))["rows"]
               if row["controller"] == "PI")
if kind == "results":
    rewards = json.load(open(path))["rows"][0]["episodic_rewards"]
else:
    rewards = [float(r["episodic_reward"]) for r in csv.DictReader(
        line for line in open(path) if not line.startswith("#"))]
assert rewards == headless[:len(rewards)], (rewards, headless[:len(rewards)])
assert len(rewards) == int(episodes or len(rewards)), (len(rewards), episodes)
print(f"{name}: {len(rewards)} episodes bitwise the headless ones")
PY
}
same_results() {  # name episodes relay-statistic fault_graph.launch-args...
  local name=$1 episodes=$2 statistic=$3
  shift 3
  graph "$name" "$episodes" "$@"
  ended "$name"
  [ "$(cat "$work/$name.status")" = 0 ] || { tail -20 "$work/$name.log"; fail "$name: exit code $(cat "$work/$name.status")"; }
  grep -q "fault relay .* [1-9][0-9]* $statistic" "$work/$name.log" ||
    { grep "fault relay" "$work/$name.log"; fail "$name: the relay reported no message $statistic"; }
  compare "$name" "$work/$name.json" results "$episodes" || fail "$name: other results"
}
named_error() {  # name cause [none]: the FAILED line names the cause, no results file,
  # and the kept episodes are headless ones (none: no episode was finished)
  local name=$1 cause=$2 finished=${3:-some}
  [ "$(cat "$work/$name.status")" != 0 ] || fail "$name: exit code 0"
  grep -q "FAILED: evaluation incomplete after [0-9]* of [0-9]* episodes (.*$cause" "$work/$name.log" ||
    { tail -20 "$work/$name.log"; fail "$name: no FAILED line naming '$cause'"; }
  [ ! -f "$work/$name.json" ] || fail "$name: a results file"
  if [ "$finished" = none ]; then
    ! kept "$name" 1 || fail "$name: a finished episode"
  else
    [ -f "$work/$name.json.partial.csv" ] || fail "$name: no kept episodes"
    compare "$name" "$work/$name.json.partial.csv" partial || fail "$name: other kept episodes"
  fi
}
kept() {  # name count: the partial file holds at least count episodes
  [ -f "$work/$1.json.partial.csv" ] && [ $(($(wc -l <"$work/$1.json.partial.csv") - 2)) -ge "$2" ]
}
wait_kept() {  # name count
  for _ in $(seq 1200); do kept "$1" "$2" && return 0; sleep 0.1; done
  tail -20 "$work/$1.log"
  fail "$1: not $2 episodes within 120 s"
}
plant_pid() {  # name
  sed -n 's/.*process\[plant-[0-9]*\]: started with pid \[\([0-9]*\)\].*/\1/p' "$work/$1.log"
}

same_results duplicated_speeds 3 duplicated relay:=ShaftSpeeds duplicate_rate:=0.3 seed:=1
same_results duplicated_torques 3 duplicated relay:=ClutchTorque duplicate_rate:=0.3 seed:=2
# 100 answers of 20 ms are 2 s: a timeout far above it, so a loaded machine
# cannot turn lateness into a timeout (the case is about results, not speed).
same_results late_controller 2 received relay:=ClutchTorque delay:=0.02 episode_timeout:=60

# Seed 4 drops message 325 first: episode 4's.
graph dropped_speeds 5 relay:=ShaftSpeeds drop_rate:=0.005 seed:=4
ended dropped_speeds
grep -q "fault relay .* [1-9][0-9]* dropped" "$work/dropped_speeds.log" || fail "dropped_speeds: nothing dropped"
named_error dropped_speeds "did not end within 3"

# Late beyond the episode timeout: 100 steps of 0.5 s against 3 s.
graph too_late_controller 3 relay:=ClutchTorque delay:=0.5
ended too_late_controller
named_error too_late_controller "did not end within 3" none

graph stopped_plant 5 relay:=ShaftSpeeds plant:=external
wait_kept stopped_plant 1
stopped=$(plant_pid stopped_plant)
[ -n "$stopped" ] || fail "stopped_plant: no pid of /plant"
kill -STOP "$stopped"
ended stopped_plant
kill -CONT "$stopped" 2>/dev/null || true
stopped=
# Stopped mid-episode or while it answers the reset: either wait ends at the timeout.
named_error stopped_plant "did not \(end\|answer\) within 3"

graph killed_plant 5 relay:=ShaftSpeeds plant:=external
wait_kept killed_plant 1
plant=$(plant_pid killed_plant)
[ -n "$plant" ] || fail "killed_plant: no pid of /plant"
kill -9 "$plant"
ended killed_plant
# Killed mid-episode the node shuts down; killed between episodes the next
# reset's call fails: either names the cause.
named_error killed_plant '\(shut down\|stopped\|reset_episode failed\)'
echo "$test_name: passed"
