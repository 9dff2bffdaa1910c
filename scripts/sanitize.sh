#!/usr/bin/env bash
# The sanitizer stage (CI runs it after the test suite): bubblebed built
# with AddressSanitizer and UndefinedBehaviorSanitizer (float-to-int
# conversions out of range included, -fno-sanitize-recover: the first
# finding stops the process) in RelWithDebInfo into build-sanitize/ (or
# $SANITIZE_BUILD_DIR). Runs
#   1. the test suite (about 8 min) but for its two long physics tests,
#      the fluidization plateau (1.3 s of the paper's bed with the coupled
#      scheme, 236 s sanitized) and a lone particle's terminal velocity
#      (73 s; a lone sphere's likewise): their code is run sanitized by the
#      coupling and sphere tests and the
#      0.3 s run below, and the Release suite checks their physics; with
#      them the CI would pass 30 min;
#   2. the default bed packed and fluidized for 0.3 s at U = 2 m/s (particles
#      thrown into the top row of cells once overflowed the heap), which must end with exit code 0 or 3 (a stability
#      guard, naming what it stopped on), never a sanitizer report.
# Options and suppressions: tests/sanitizer_defaults.cpp (OSMesa's leaks).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${SANITIZE_BUILD_DIR:-$root/build-sanitize}"
"$root/scripts/install-deps.sh"
# -g1: line tables and function names, all a sanitizer's report prints
# (file:line of each frame), at three quarters of -g's compile time
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUBBLEBED_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
cmake --build "$build" -j "$(nproc)"
# the docs' commands, the notebooks' sweeps and the scenes' longer runs run
# in the release build (test.sh); under the sanitizers they would take much
# of CI's time and test no code the suite does not (the spout's jet inlet
# and the live page run here too)
long_physics='^(FluidizationCurve\.CoupledSchemePlateauIsTheBuoyantWeight|FluidizationCurve\.OverlappedStepsKeepThePlateauAtTheBuoyantWeight|TerminalVelocity\.LoneParticleInStillGasReachesTheRootOfTheForceBalance|SphereTerminalVelocity\.ALoneSphereBetweenThePlatesFallsAtTheRootOfTheForceBalance|SpherePacking\.TheExperimentsBedPacksBetweenLooseAndClosePacking|Docs\.RunnableCommandBlocksRun|Notebooks\.RunOnSmallSweeps|CaseLibrary\.TheBubblingAndSluggingBedsFluidize|CaseLibrary\.TheFixedBedRestsAndCarriesPartOfItsWeight)$'
# two test binaries side by side (the tests of one binary take turns:
# tests/CMakeLists.txt), their threads waiting passively so that neither
# spins on the core the other needs
(cd "$build" && OMP_WAIT_POLICY=passive ctest --output-on-failure -j 2 --timeout 900 \
  -E "$long_physics")

app="$build/app/bubblebed"
out="$build/sanitize_run"
rm -rf "$out"
mkdir -p "$out"
set +e
"$app" run --pack_file "$out/packed.bbck" --run_dir "$out/run" --end_time 0.3 \
  --inlet_velocity 2.0 --output_interval 0.1 --frame_interval 0.1 > "$out/run.log" 2>&1
code=$?
set -e
tail -n 3 "$out/run.log"
case "$code" in
  0) echo "sanitize: the 0.3 s run at U = 2 m/s finished, no sanitizer finding" ;;
  3) grep -q "error: run stopped: " "$out/run.log"
     echo "sanitize: the 0.3 s run at U = 2 m/s was stopped by a guard (exit 3), no sanitizer finding" ;;
  *) echo "sanitize: the 0.3 s run at U = 2 m/s exited with $code (a sanitizer finding?): $out/run.log"
     exit 1 ;;
esac
