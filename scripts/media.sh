#!/usr/bin/env bash
# Regenerates the pictures in media/ (those the README and docs/ show) from
# the current build, each from the command named beside it in media/README.md.
#
#   scripts/media.sh [--run RUN_DIR] [--run_3d RUN_DIR] [--study DIR] [--stress DIR] [--sweep DIR]
#
#   --run RUN_DIR  a run of the default case, 6 s, with its series and frames:
#                  scripts/main.sh makes it in out/run (the default). From it:
#                  the frame strip, the porosity field, the tutorial frame,
#                  the analysis plots, the report screenshot (chromium) and,
#                  when ParaView with its Python and Xvfb are at hand (see
#                  docs/paraview.md#which-paraview), the ParaView screenshot.
#   --run_3d DIR   a 12 s run of cases/vanwachem2001_3d.toml with its series
#                  (an hour on 2 cores): its frame at 8.7 s, its bed height and
#                  its pressure spectrum against the experiment's.
#   --study DIR    a `bubblebed study accuracy` directory: its two Pareto plots.
#   --stress DIR   a `bubblebed stress` directory of both schemes: its maps.
#   --sweep DIR    the sweep of cases/exercises/fluidization.toml: its curve.
# A picture whose source is not given keeps its old file, and the script
# says so. Each picture is written to a temporary file first.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
app="${BUILD_DIR:-$root/build}/app/bubblebed"
media="$root/media"
run="$root/out/run" run_3d="" study="" stress="" sweep=""
usage() { sed -n '4,19p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --run) run="$2"; shift 2 ;;
    --run_3d) run_3d="$2"; shift 2 ;;
    --study) study="$2"; shift 2 ;;
    --stress) stress="$2"; shift 2 ;;
    --sweep) sweep="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "media.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done

# put SRC NAME: copy SRC to media/NAME through a temporary file.
put() {
  [ -s "$1" ] || { echo "media.sh: $1 is missing or empty" >&2; exit 3; }
  cp "$1" "$media/.$2.tmp" && mv "$media/.$2.tmp" "$media/$2"
  echo "media: $2 <- $1"
}
# column NAME FILE: the 1-based index of a CSV column.
column() { head -1 "$2" | tr ',' '\n' | grep -n -x "$1" | cut -d: -f1; }

from_run() {
  for f in case.toml diagnostics.csv particles.pvd fields.pvd report.html; do
    [ -e "$run/$f" ] || { echo "media.sh: $run/$f not found: make the run with scripts/main.sh" >&2; exit 2; }
  done
  "$app" analyze "$run" > /dev/null  # the plots and the report as this build draws them
  # the series instant of the largest bubble area in 2-4 s
  local interval area t_max mid
  interval="$(sed -n 's/^output_interval = \([0-9.e-]*\).*/\1/p' "$run/case.toml")"
  area="$(column bubble_area_m2 "$run/diagnostics.csv")"
  t_max="$(awk -F, -v c="$area" 'NR > 1 && $1 >= 2 && $1 <= 4 && $c > best { best = $c; t = $1 } END { print t }' \
    "$run/diagnostics.csv")"
  mid="$(awk -v t="$t_max" -v dt="$interval" 'BEGIN { printf "%d", t / dt + 0.5 }')"
  echo "media: the largest bubble of 2-4 s at t = $t_max s (series instant $mid)"
  local frames="$run/frames"
  "$app" render "$run" --frame_scenes combined --frame_start 3 --frame_end 3.001 --movie_fps 0 > /dev/null
  put "$frames/combined_000150.png" tutorial_frame.png
  for scene in particles porosity; do
    "$app" render "$run" --frame_scenes "$scene" --frame_width 360 --frame_height 720 \
      --frame_view_height 0.25 --frame_start "$(awk -v m="$mid" -v dt="$interval" 'BEGIN { print (m - 6) * dt }')" \
      --frame_end "$(awk -v m="$mid" -v dt="$interval" 'BEGIN { print (m + 6) * dt }')" --movie_fps 0 > /dev/null
  done
  local k=1 offset name
  for offset in -6 -3 0 3 6; do
    printf -v name "particles_%06d.png" $((mid + offset))
    put "$frames/$name" "strip_$k.png"
    k=$((k + 1))
  done
  printf -v name "porosity_%06d.png" "$mid"
  put "$frames/$name" porosity_bubbles.png
  for plot in bed_height solids_fraction relative_pressure pressure_spectrum bubble_rise bubble_sizes; do
    put "$run/$plot.png" "$plot.png"
  done
  chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1200,1500 \
    --screenshot="$media/.report.png" "file://$(cd "$run" && pwd)/report.html" > /dev/null 2>&1
  put "$media/.report.png" report_screenshot.png && rm -f "$media/.report.png"
  paraview_screenshot
}

# ParaView's window after open_in_paraview.py, under a virtual X display,
# grabbed by ffmpeg; --dr (no settings read) keeps the welcome dialog away.
paraview_screenshot() {
  if ! command -v paraview > /dev/null || ! command -v xvfb-run > /dev/null ||
     ! python3 -c "import paraview" 2> /dev/null; then
    echo "media: paraview_gui.png kept (needs paraview with its Python, and xvfb: docs/paraview.md#which-paraview)"
    return
  fi
  local home
  home="$(mktemp -d)"
  # shellcheck disable=SC2016
  HOME="$home" RUN="$(cd "$run" && pwd)" OUT="$media/.paraview.png" \
    xvfb-run -a -s "-screen 0 1152x762x24" bash -c '
      paraview --dr --script="$RUN/open_in_paraview.py" > /dev/null 2>&1 &
      sleep "${PARAVIEW_WAIT:-90}"
      ffmpeg -loglevel error -y -f x11grab -video_size 1152x762 -i "$DISPLAY" -frames:v 1 "$OUT"
      kill %1' || true
  rm -rf "$home"
  put "$media/.paraview.png" paraview_gui.png && rm -f "$media/.paraview.png"
}

# The sphere mode's bed (docs/validation.md#the-experiments-bed-in-3d).
from_run_3d() {
  [ -e "$run_3d/particles.pvd" ] || { echo "media.sh: $run_3d/particles.pvd not found: a run of cases/vanwachem2001_3d.toml with its series" >&2; exit 2; }
  "$app" analyze "$run_3d" > /dev/null
  local interval index
  interval="$(sed -n 's/^output_interval = \([0-9.e-]*\).*/\1/p' "$run_3d/case.toml")"
  index="$(awk -v dt="$interval" 'BEGIN { printf "%06d", 8.7 / dt + 0.5 }')"
  "$app" render "$run_3d" --frame_scenes combined --frame_start 8.7 --frame_end 8.701 --movie_fps 0 > /dev/null
  put "$run_3d/frames/combined_$index.png" sphere_mode_frame.png
  put "$run_3d/bed_height.png" sphere_mode_bed_height.png
  put "$run_3d/pressure_psd.png" sphere_mode_pressure_psd.png
}

from_run
if [ -n "$run_3d" ]; then
  from_run_3d
else
  echo "media: sphere_mode_*.png kept (give --run_3d DIR of a 12 s run of cases/vanwachem2001_3d.toml)"
fi
if [ -n "$study" ]; then
  put "$study/short_horizon_pareto.png" accuracy_short_horizon.png
  put "$study/statistics_pareto.png" accuracy_statistics.png
else
  echo "media: accuracy_*.png kept (give --study DIR of bubblebed study accuracy)"
fi
if [ -n "$stress" ]; then
  put "$stress/map_decoupled.png" stress_map_decoupled.png
  put "$stress/map_coupled.png" stress_map_coupled.png
else
  echo "media: stress_map_*.png kept (give --stress DIR of bubblebed stress)"
fi
if [ -n "$sweep" ]; then
  put "$sweep/summary_pressure_drop_over_weight.png" sweep_fluidization_curve.png
else
  echo "media: sweep_fluidization_curve.png kept (give --sweep DIR of cases/exercises/fluidization.toml)"
fi
