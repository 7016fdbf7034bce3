#!/usr/bin/env bash
# Command one of the README: installs, builds and runs the default experiment
# end to end on the smooth references: fits the PI gains with Ceres, then
# scores PI and the preview oracle on the 100 shared test references and
# prints the table. Results land in results/smooth/.
set -eo pipefail
export PATH=/usr/bin:$PATH
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
experiment=${EXPERIMENT:-smooth}

"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh" -j"$(nproc)" >"$root/build/build.log" 2>&1 ||
  { tail -50 "$root/build/build.log"; exit 1; }
bin="$root/build/.ws/devel/lib/ppo_tracking"
cd "$root"

echo "== fitting PI gains ($experiment)"
"$bin/fit_pi_gains" --experiment "$experiment" --quiet \
  --output "results/$experiment/pi_gains.yaml"
echo "== scoring PI and the oracle on the test references"
"$bin/evaluate" --experiment "$experiment" --pi-gains "results/$experiment/pi_gains.yaml" \
  --oracle-horizons 0,1,3 --output "results/$experiment/evaluation.json"
