#!/usr/bin/env bash
# The main naoxcs job: installs what is missing, builds, then starts the robot server and the
# learning client as two processes that meet on DDS (loopback only), and leaves the results on disk.
#   scripts/run.sh [--out DIR]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
out="$NAOXCS_ROOT/results/$(date +%Y%m%d-%H%M%S)"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,4p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
naoxcs_ensure_packages
naoxcs_build
mkdir -p "$out"
export CYCLONEDDS_URI="file://$NAOXCS_ROOT/config/cyclonedds-loopback.xml"
export NAOXCS_DDS_TAG="naoxcs-run-$$"
bin="$NAOXCS_BUILD/bin"

naoxcs_log "starting naoxcs-server (mock backend)"
"$bin/naoxcs-server" --backend mock >"$out/server.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null; wait $server 2>/dev/null || true' EXIT

naoxcs_log "running a lockstep session with naoxcs-client"
"$bin/naoxcs-client" probe --steps 500 --json >"$out/probe.json"
cat "$out/probe.json"
naoxcs_log "results in $out"
