#!/usr/bin/env bash
# The main job: set up, build (Release) and run the default case.
# For now (issue 2) the main job is the packing stage: it writes
# out/packed.bbck, the settled bed that later runs start from.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
cd "$root"
"${BUILD_DIR:-$root/build}/app/bubblebed" pack "$@"
