#!/usr/bin/env bash
# Reproduces the paper's evaluation end to end (see docs/reproduction.md):
# PI fits, the 11 PPO rows x RUNS runs, PI and oracle rows, tracking traces,
# the generalisation matrix, the robustness study, then tables and figures
# in docs/results/. Resumable: finished runs are skipped.
#   RUNS (15), JOBS (nproc), SHARD (1/1), EPISODES (from config/ppo.yaml),
#   STUDY_RUNS (5: runs per row pooled by the generalisation and robustness studies)
set -eo pipefail
export PATH=/usr/bin:$PATH
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=${RUNS:-15}
jobs=${JOBS:-$(nproc)}
shard=${SHARD:-1/1}
results=${RESULTS:-$root/results}
experiments=(smooth discontinuities offsets)

"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh" -j"$(nproc)" >"$root/build/build.log" 2>&1 ||
  { tail -50 "$root/build/build.log"; exit 1; }
bin="$root/build/.ws/devel/lib/ppo_tracking"
cd "$root"

RESULTS="$results" "$root/scripts/restore_results.sh"
for e in "${experiments[@]}"; do
  [ -f "$results/$e/pi_gains.yaml" ] ||
    "$bin/fit_pi_gains" --experiment "$e" --quiet --output "$results/$e/pi_gains.yaml"
done

episodes=()
[ -n "$EPISODES" ] && episodes=(--episodes "$EPISODES")
"$bin/train" --plan paper --runs "$runs" --jobs "$jobs" --shard "$shard" \
  --results "$results" "${episodes[@]}"
[ "$shard" = "1/1" ] || { echo "shard $shard done; merge results/ and run once more without SHARD"; exit 0; }

# The best actors of every row of an experiment as LABEL=FILE, one label per
# row: `evaluate` pools a label's runs. The studies use the first
# STUDY_RUNS (5) runs, the ones archive_results.sh keeps, so they can be
# redone from the repository alone; the trace shows run 0.
study_runs=${STUDY_RUNS:-5}
policies() {  # experiment runs [label suffix]
  local list=() f run
  for f in "$results/$1"/*/run_*/best.weights; do
    run=$(basename "$(dirname "$f")")
    [ -f "$f" ] && [ "$((10#${run#run_}))" -lt "$2" ] &&
      list+=("$(basename "$(dirname "$(dirname "$f")")")$3=$f")
  done
  (IFS=,; echo "${list[*]}")
}

for e in "${experiments[@]}"; do
  horizons=0,1; [ "$e" = discontinuities ] && horizons=0,1,3
  "$bin/evaluate" --experiment "$e" --pi-gains "$results/$e/pi_gains.yaml" \
    --oracle-horizons "$horizons" --output "$results/$e/evaluation.json" >/dev/null
  "$bin/trace" --experiment "$e" --reference 0 --pi-gains "$results/$e/pi_gains.yaml" \
    --policies "$(policies "$e" 1)" --output "$results/$e/trace.csv" >/dev/null
done

# Generalisation: policies trained on each class, scored on every class and
# on the shipped CSV profile.
all=()
for trained in "${experiments[@]}"; do
  p=$(policies "$trained" "$study_runs" "@$trained"); [ -n "$p" ] && all+=("$p")
done
all_policies=$(IFS=,; echo "${all[*]}")
for tested in "${experiments[@]}" "$root/config/experiments/recorded_profile.yaml"; do
  name=$(basename "$tested" .yaml)
  "$bin/evaluate" --experiment "$tested" --pi-gains "smooth=$results/smooth/pi_gains.yaml" \
    --oracle-horizons 0,1,3 --policies "$all_policies" \
    --output "$results/generalisation/$name.json" >/dev/null
done

# Robustness: everything trained nominal, scored on disturbed plants.
for e in "${experiments[@]}"; do
  "$bin/evaluate" --experiment "$e" --pi-gains "$results/$e/pi_gains.yaml" \
    --oracle-horizons 1,3 --policies "$(policies "$e" "$study_runs")" \
    --robustness "$root/config/robustness.yaml" --output "$results/robustness/$e.json" >/dev/null
done

RESULTS="$results" STUDY_RUNS="$study_runs" "$root/scripts/archive_results.sh"
/usr/bin/python3 "$root/scripts/summarize_results.py" --results "$results" --output "$root/docs/results"
