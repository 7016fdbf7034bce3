#!/usr/bin/env bash
# Copies the small result files of results/ into docs/results/ so they can be
# committed (and a later session's sweep resumes from them, see
# restore_results.sh): per run test.json, curve.csv and config.yaml; run 0's
# best actor of every row; the PI gains, PI/oracle tables, traces, the
# generalisation matrix and the robustness study.
set -eo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
results=${RESULTS:-$root/results}
archive=$root/docs/results

mkdir -p "$archive/runs" "$archive/policies"
for e in smooth discontinuities offsets; do
  [ -d "$results/$e" ] || continue
  for run in "$results/$e"/*/run_*; do
    [ -f "$run/test.json" ] || continue
    target="$archive/runs/$e/$(basename "$(dirname "$run")")/$(basename "$run")"
    mkdir -p "$target"
    cp "$run/test.json" "$run/curve.csv" "$run/config.yaml" "$target/"
  done
  for best in "$results/$e"/*/run_00/best.weights; do
    [ -f "$best" ] && cp "$best" "$archive/policies/${e}_$(basename "$(dirname "$(dirname "$best")")").weights"
  done
  for f in pi_gains.yaml evaluation.json trace.csv; do
    [ -f "$results/$e/$f" ] && mkdir -p "$archive/runs/$e" && cp "$results/$e/$f" "$archive/runs/$e/"
  done
done
for study in generalisation robustness; do
  [ -d "$results/$study" ] && mkdir -p "$archive/runs/$study" && cp "$results/$study"/*.json "$archive/runs/$study/"
done
echo "archived $(find "$archive/runs" -name test.json | wc -l) finished runs into $archive"
