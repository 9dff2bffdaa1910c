#!/usr/bin/env bash
# Regenerate media/ from a run of the default case (scripts/main.sh makes
# out/run): a strip of five particle frames around the largest bubble of
# 2-4 s (forming, rising, erupting), the porosity field with the bubble
# outlines at its middle, and the comparison plots of `bubblebed analyze`.
#   scripts/media.sh [RUN_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
run="${1:-$root/out/run}"
app="${BUILD_DIR:-$root/build}/app/bubblebed"
media="$root/media"
# the output instant (index into the saved series) of the largest bubble area in 2-4 s
interval="$(sed -n 's/^output_interval = \([0-9.e-]*\).*/\1/p' "$run/case.toml")"
t_max="$(awk -F, 'NR > 1 && $1 >= 2 && $1 <= 4 && $15 > best { best = $15; t = $1 } END { print t }' \
  "$run/diagnostics.csv")"
mid="$(awk -v t="$t_max" -v dt="$interval" 'BEGIN { printf "%d", t / dt + 0.5 }')"
echo "media: largest bubble at t = $t_max s (series instant $mid)"
"$app" render "$run" --frame_scenes particles --frame_width 360 --frame_height 720 \
  --frame_view_height 0.25 --movie_fps 0 > /dev/null
"$app" render "$run" --frame_scenes porosity --frame_width 360 --frame_height 720 \
  --frame_view_height 0.25 --movie_fps 0 > /dev/null
k=1
for offset in -6 -3 0 3 6; do
  printf -v name "particles_%06d.png" $((mid + offset))
  cp "$run/frames/$name" "$media/strip_$k.png"
  k=$((k + 1))
done
printf -v name "porosity_%06d.png" "$mid"
cp "$run/frames/$name" "$media/porosity_bubbles.png"
for plot in bed_height solids_fraction relative_pressure pressure_spectrum; do
  cp "$run/$plot.png" "$media/$plot.png"
done
echo "media: wrote $media (strip_1-5.png at t = $t_max s +- 0.12 s, porosity_bubbles.png, plots)"
