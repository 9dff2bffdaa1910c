#!/usr/bin/env bash
# Makes the gallery of the case library (docs/gallery/index.md) again: each
# scene of cases/ is packed, run for its end_time (6 s at least), analyzed,
# and its poster animation, key plots and measured figures are written to
# docs/gallery/. About 15 minutes on 2 cores, the paper's bed most of it.
# Resumable: a scene whose run has finished is not run again.
#   scripts/gallery.sh [WORK_DIR [SCENE ...]]   (default out/gallery, every scene)
# With SCENEs named, only those are run; the page shows every scene whose
# run is in WORK_DIR.
# Needs ffmpeg and Debian's python3 with pandas (scripts/install-deps.sh).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
app="${BUBBLEBED:-$root/build/app/bubblebed}"
work="${1:-$root/out/gallery}"
shift || true
only=" $* "
python="${PYTHON:-/usr/bin/python3}"
# name, case file, end time [s] (the paper's bed: its analysis's 6 s)
scenes=("classroom cases/classroom.toml 10"
        "spout cases/spout.toml 10"
        "slugging cases/slugging.toml 10"
        "fixed_bed cases/fixed_bed.toml 6"
        "vanwachem2001 cases/vanwachem2001.toml 6")
mkdir -p "$work"
cd "$root"
for scene in "${scenes[@]}"; do
  read -r name case_file end <<<"$scene"
  [ "$only" = "  " ] || [[ "$only" == *" $name "* ]] || continue
  run_dir="$work/$name"
  pack="$work/$name.bbck"
  [ -s "$pack" ] || "$app" pack "$case_file" --pack_file "$pack"
  if ! grep -q "^run: .* simulated in" "$run_dir/summary.txt" 2>/dev/null; then
    "$app" run "$case_file" --pack_file "$pack" --run_dir "$run_dir" --end_time "$end" \
      --overwrite </dev/null
  fi
  "$app" analyze "$run_dir" >/dev/null
done
"$python" "$root/scripts/gallery_page.py" "$work" "$root/docs/gallery" \
  "${scenes[@]}"
du -sh "$root/docs/gallery"
