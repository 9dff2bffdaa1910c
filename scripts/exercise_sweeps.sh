#!/usr/bin/env bash
# The sweeps behind the three exercise sheets (docs/exercises/): each is a
# `bubblebed sweep` of the paper's bed, two runs at a time, no ParaView
# series or frames, then `bubblebed summarize`; the summaries, plots and
# point lists are copied into docs/exercises/sweeps/<name>/ (the runs stay
# in WORK_DIR). About 40 minutes on 2 cores. Resumable: run it again and
# the finished runs are skipped.
#   scripts/exercise_sweeps.sh [WORK_DIR]   (default out/exercises)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
app="${BUBBLEBED:-$root/build/app/bubblebed}"
work="${1:-$root/out/exercises}"
quiet=(--output_interval 0 --frame_interval 0 --jobs 2)

sweep() {  # name, end_time, axes...
  local name="$1" end="$2"
  shift 2
  "$app" sweep --sweep_dir "$work/$name" --end_time "$end" "${quiet[@]}" "$@"
  "$app" summarize "$work/$name"
  local keep="$root/docs/exercises/sweeps/$name"
  rm -rf "$keep"
  mkdir -p "$keep"
  cp "$work/$name"/{points.csv,summary.csv,summary.md,sweep.md} "$work/$name"/summary_*.png "$keep/"
}

# 1. From packed bed to bubbling: U from below U_mf to well above it.
sweep onset 3 --sweep inlet_velocity=0.2:1.0:0.1
# 1 and 3. The fluidization curve of both schemes (the README's sweep).
sweep fluidization 3 --sweep inlet_velocity=0.3:1.1:0.2 --sweep coupling=decoupled,coupled
# 2. What lambda does, at the paper's U = 0.9 m/s.
sweep lambda 4 --sweep kernel_lambda=0.8,1.0,1.12,1.5,2.0
# 3. Coupled against decoupled on the same bed, two packings.
sweep schemes 4 --sweep coupling=decoupled,coupled --sweep pack_seed=1,2
