#!/usr/bin/env bash
# The sweeps behind the three exercise sheets (docs/exercises/): each is a
# case file with its [sweep] table (cases/exercises/NAME.toml), run by
# `bubblebed sweep` two runs at a time, then `bubblebed summarize`; the
# summaries, plots and point lists are copied into
# docs/exercises/sweeps/NAME/ (the runs stay in WORK_DIR). About 45 minutes
# on 2 cores: the paper's bed's four sweeps about 40, the classroom bed's
# three (classroom_*) about 5. Resumable: run it again and the finished
# runs are skipped.
#   scripts/exercise_sweeps.sh [WORK_DIR [NAME ...]]   (default out/exercises, every sweep)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
app="${BUBBLEBED:-$root/build/app/bubblebed}"
work="${1:-$root/out/exercises}"
shift || true
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(onset fluidization lambda schemes
                                classroom_onset classroom_lambda classroom_schemes)

for name in "${names[@]}"; do
  "$app" sweep "$root/cases/exercises/$name.toml" --sweep_dir "$work/$name"
  "$app" summarize "$work/$name"
  keep="$root/docs/exercises/sweeps/$name"
  rm -rf "$keep"
  mkdir -p "$keep"
  cp "$work/$name"/{points.csv,summary.csv,summary.md,sweep.md} "$work/$name"/summary_*.png "$keep/"
done
