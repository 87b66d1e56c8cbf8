#!/usr/bin/env bash
# Starts K simulated robots (naoxcs-server --backend sim) on this host, named sim-1 ... sim-K, on
# the loopback DDS configuration, and keeps them until Ctrl-C (or SIGTERM), then stops them all.
# Clients meet them with the same CYCLONEDDS_URI and NAOXCS_DDS_TAG, which the script prints:
#   scripts/fleet.sh K [--prefix NAME] [--tag TAG] [--logs DIR] [-- extra naoxcs-server flags]
#   naoxcs-client experiment --preset table2 --runs 10 --robots all --out results/fleet
set -euo pipefail
source "$(dirname "$0")/lib.sh"
count=${1:-}
case "$count" in ''|*[!0-9]*|0) echo "fleet.sh: K must be a positive number (try --help)" >&2; exit 2 ;; esac
shift
prefix=sim
tag=${NAOXCS_DDS_TAG:-naoxcs-fleet-$$}
logs=${TMPDIR:-/tmp}/naoxcs-fleet-$$
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --prefix) prefix="$2"; shift 2 ;;
    --tag) tag="$2"; shift 2 ;;
    --logs) logs="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "fleet.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
bin="$NAOXCS_BUILD/bin"
[ -x "$bin/naoxcs-server" ] || naoxcs_build
export CYCLONEDDS_URI="file://$NAOXCS_ROOT/config/cyclonedds-loopback.xml"
export NAOXCS_DDS_TAG="$tag"
mkdir -p "$logs"

pids=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop EXIT
trap 'exit 0' INT TERM
for k in $(seq 1 "$count"); do
  "$bin/naoxcs-server" --backend sim --robot-name "$prefix-$k" "${extra[@]}" \
    >"$logs/$prefix-$k.log" 2>&1 &
  pids+=($!)
done
naoxcs_log "$count sim servers ($prefix-1 ... $prefix-$count), logs in $logs"
echo "export CYCLONEDDS_URI='$CYCLONEDDS_URI' NAOXCS_DDS_TAG='$NAOXCS_DDS_TAG'"
wait -n "${pids[@]}" || true
naoxcs_log "a server exited; stopping the others (see $logs)"
