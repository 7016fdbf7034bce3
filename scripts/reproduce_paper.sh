#!/usr/bin/env bash
# Reproduces the paper's evaluation end to end (see docs/reproduction.md):
# PI fits, the 11 PPO rows x RUNS runs and the 5 rows beyond the paper (SPPO,
# robust training), PI, PI+1 and oracle rows, tracking traces,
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
# PI gains per experiment: the causal PI (pi_gains.yaml), the paper's form
# PI+1 (error on r_k+1), and both with K_I >= 0 (*_nonnegative.yaml).
fit() {  # experiment output [fit_pi_gains options]
  local e=$1 out=$2; shift 2
  [ -f "$results/$e/$out" ] ||
    "$bin/fit_pi_gains" --experiment "$e" --quiet --output "$results/$e/$out" "$@"
}
for e in "${experiments[@]}"; do
  fit "$e" pi_gains.yaml
  fit "$e" pi_gains_next.yaml --error-reference next
  fit "$e" pi_gains_nonnegative.yaml --nonnegative-integral
  fit "$e" pi_gains_next_nonnegative.yaml --error-reference next --nonnegative-integral
done

episodes=()
[ -n "$EPISODES" ] && episodes=(--episodes "$EPISODES")
for plan in paper beyond; do  # beyond: SPPO and robust training (PROTOCOL.md)
  "$bin/train" --plan "$plan" --runs "$runs" --jobs "$jobs" --shard "$shard" \
    --results "$results" "${episodes[@]}"
done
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
  "$bin/evaluate" --experiment "$e" --pi-gains "$results/$e/pi_gains.yaml,$results/$e/pi_gains_next.yaml" \
    --oracle-horizons "$horizons" --output "$results/$e/evaluation.json" >/dev/null
  "$bin/trace" --experiment "$e" --reference 0 --pi-gains "$results/$e/pi_gains.yaml,$results/$e/pi_gains_next.yaml" \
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
  "$bin/evaluate" --experiment "$tested" --pi-gains "$results/smooth/pi_gains.yaml" \
    --oracle-horizons 0,1,3 --policies "$all_policies" \
    --output "$results/generalisation/$name.json" >/dev/null
done

# Robustness: everything trained nominal, and the robust-trained rows
# (<experiment>_robust, labelled ARGUMENT-robust), scored on disturbed plants.
for e in "${experiments[@]}"; do
  p=$(policies "$e" "$study_runs")
  robust=$(policies "${e}_robust" "$study_runs" -robust)
  [ -n "$robust" ] && p="$p,$robust"
  "$bin/evaluate" --experiment "$e" --pi-gains "$results/$e/pi_gains.yaml,$results/$e/pi_gains_next.yaml" \
    --oracle-horizons 1,3 --policies "$p" \
    --robustness "$root/config/robustness.yaml" --output "$results/robustness/$e.json" >/dev/null
done

RESULTS="$results" STUDY_RUNS="$study_runs" "$root/scripts/archive_results.sh"
/usr/bin/python3 "$root/scripts/summarize_results.py" --results "$results" --output "$root/docs/results"
