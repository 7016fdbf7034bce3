#!/usr/bin/env bash
# Command one of the README: installs, builds and runs the default experiment
# end to end on the smooth references: fits the PI gains with Ceres, trains a
# short RPPO1 run (EPISODES, default 200 of the paper's 2000), then scores
# PI, the preview oracle and the trained policy on the 100 shared test
# references and prints the table. Results land in results/main/.
set -eo pipefail
export PATH=/usr/bin:$PATH
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
experiment=${EXPERIMENT:-smooth}
argument=${ARGUMENT:-RPPO1}
episodes=${EPISODES:-200}
results=results/main

"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh" -j"$(nproc)" >"$root/build/build.log" 2>&1 ||
  { tail -50 "$root/build/build.log"; exit 1; }
bin="$root/build/.ws/devel/lib/ppo_tracking"
cd "$root"

echo "== fitting PI gains ($experiment)"
"$bin/fit_pi_gains" --experiment "$experiment" --quiet --output "$results/$experiment/pi_gains.yaml"
echo "== training $argument for $episodes episodes (finished runs are kept and skipped)"
"$bin/train" --experiment "$experiment" --arguments "$argument" --runs 1 --episodes "$episodes" \
  --results "$results"
echo "== scoring PI, the oracle and $argument on the test references"
"$bin/evaluate" --experiment "$experiment" --pi-gains "$results/$experiment/pi_gains.yaml" \
  --oracle-horizons 0,1 --policies "$results/$experiment/$argument/run_00/best.weights" \
  --output "$results/$experiment/evaluation.json"
