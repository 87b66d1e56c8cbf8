#!/usr/bin/env bash
# The main naoxcs job: installs what is missing, builds, then starts the simulated robot
# (naoxcs-server --backend sim) and the learning client (naoxcs-client experiment) as two processes
# that meet on DDS (loopback only), reruns the paper's relearn (Fig. 4) and table2 (Table II,
# Fig. 3) experiments at a size that ends in a few minutes, and prints where the reports are.
#   scripts/run.sh [--out DIR] [--runs N]     (N runs per condition, default 3; the paper used 10)
set -euo pipefail
source "$(dirname "$0")/lib.sh"
out="$NAOXCS_ROOT/results/$(date +%Y%m%d-%H%M%S)"
runs=3
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
case "$runs" in ''|*[!0-9]*|0) echo "run.sh: --runs needs a positive number" >&2; exit 2 ;; esac
naoxcs_ensure_packages
naoxcs_build
mkdir -p "$out"
out=$(cd "$out" && pwd)
export CYCLONEDDS_URI="file://$NAOXCS_ROOT/config/cyclonedds-loopback.xml"
export NAOXCS_DDS_TAG="naoxcs-run-$$"
bin="$NAOXCS_BUILD/bin"

naoxcs_log "starting naoxcs-server (sim backend); log in $out/server.log"
"$bin/naoxcs-server" --backend sim >"$out/server.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null; wait $server 2>/dev/null || true' EXIT

status=0
for preset in relearn table2; do
  naoxcs_log "naoxcs-client experiment --preset $preset --runs $runs (over DDS)"
  "$bin/naoxcs-client" experiment --preset "$preset" --runs "$runs" --link dds \
    --out "$out/$preset" --log-level warn || status=$?
done
naoxcs_log "reports: $out/relearn/report.md and $out/table2/report.md (plots in */plots/)"
exit $status
