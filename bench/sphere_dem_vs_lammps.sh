#!/usr/bin/env bash
# The sphere mode's DEM against LAMMPS's pair gran/hooke/history on the same
# settled spheres, the same contact law, walls and step, one thread each,
# run in turn (A B A B ...): each pair's ratio of ns per particle-step, then
# the median and range of the ratios. The loop times alone, without start-up
# (bubblebed's timed steps, LAMMPS's "Loop time"). Needs lmp (Debian:
# lammps) and a build.
#   bench/sphere_dem_vs_lammps.sh [CASE.toml] [PAIRS] [STEPS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
case_file="${1:-$root/cases/vanwachem2001_3d.toml}"
pairs="${2:-5}"
steps="${3:-2000}"
app="${BUBBLEBED:-$root/build/app/bubblebed}"
command -v lmp > /dev/null || { echo "error: lmp not found: apt-get install lammps" >&2; exit 2; }
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
ratios=()
for k in $(seq "$pairs"); do
  ours=$("$app" bench dem "$case_file" --threads 1 --steps "$steps" --repeats 1 --lammps "$dir" |
    awk '/ns per particle-step/ {print $4}')
  n=$(awk '/ atoms$/ {print $1}' "$dir/bed.data")
  loop=$(cd "$dir" && OMP_NUM_THREADS=1 lmp -in in.bed -log lmp.log -screen none > /dev/null &&
    awk '/^Loop time of/ {print $4}' lmp.log)
  theirs=$(awk -v t="$loop" -v s="$steps" -v n="$n" 'BEGIN {printf "%.1f", 1e9 * t / (s * n)}')
  ratio=$(awk -v a="$ours" -v b="$theirs" 'BEGIN {printf "%.3f", a / b}')
  ratios+=("$ratio")
  echo "pair $k: bubblebed $ours ns, LAMMPS $theirs ns per particle-step ($n spheres, $steps steps): ratio $ratio"
done
printf '%s\n' "${ratios[@]}" | sort -g | awk '{r[NR] = $1} END {
  printf "ratio bubblebed / LAMMPS over %d pairs: median %.3f, range %.3f-%.3f\n", NR, r[int((NR + 1) / 2)], r[1], r[NR]}'
