#!/usr/bin/env bash
# Soak of the console page at the fastest pace: an in-process console (--step-delay-ms 0) with
# the page open in headless Chromium for MINUTES (default 30), sampled every SECONDS (default 10):
# the page's slowest update, its points and heap, the client's RSS, and five fresh pages' time to
# their first camera frame at the start and at the end. Prints a table and a verdict; exits 1 if
# a page update took 200 ms or more or a fresh page's frame 500 ms or more. Uses an existing build (BUILD, default build/)
# with naoxcs-client and the naoxcs_console_e2e target (its Playwright install) built.
# Usage: scripts/console-soak.sh [MINUTES] [SECONDS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
minutes=${1:-30}
every=${2:-10}
if ! [[ "$minutes" =~ ^[0-9]+$ && "$every" =~ ^[0-9]+$ ]] || [ "$minutes" -lt 1 ] || [ "$every" -lt 1 ]; then
  echo "usage: scripts/console-soak.sh [MINUTES] [SECONDS]  (positive integers)" >&2
  exit 2
fi
build="${BUILD:-$root/build}"
e2e="$build/tests/console/e2e"
if [ ! -x "$build/bin/naoxcs-client" ] || [ ! -f "$e2e/console_soak.mjs" ] || [ ! -d "$e2e/node_modules" ]; then
  echo "console-soak: build naoxcs-client and naoxcs_console_e2e in $build first" >&2
  exit 2
fi
cd "$e2e"
exec node console_soak.mjs --bin "$build/bin" --minutes "$minutes" --every "$every"
