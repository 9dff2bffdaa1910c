#!/usr/bin/env bash
# The main job: set up, build (Release) and run the default case (the
# paper's bed, 6 s; packing first if out/packed.bbck is absent), then
# analyze it. Writes out/run/: case.toml, diagnostics.csv, checkpoint.bbck,
# particles.pvd + fields.pvd (ParaView series), open_in_paraview.py,
# frames/*.png, combined.mp4 and combined.gif, bubbles.csv, analysis.md/.csv,
# the plots (*.png) and report.html.
# Extra arguments go to `bubblebed run` (e.g. --end_time 1).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
cd "$root"
app="${BUILD_DIR:-$root/build}/app/bubblebed"
"$app" run --overwrite "$@"
run_dir="$("$app" case --resolved "$@" | sed -n 's/^run_dir = "\(.*\)".*/\1/p')"
"$app" analyze "$run_dir"
