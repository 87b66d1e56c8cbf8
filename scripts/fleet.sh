#!/usr/bin/env bash
# Starts K simulated robots (naoxcs-server --backend sim), named sim-1 ... sim-K, and keeps them
# until Ctrl-C (or SIGTERM), then stops them all. Clients meet them with the CYCLONEDDS_URI and
# NAOXCS_DDS_TAG the script prints:
#   scripts/fleet.sh K [--hosts] [--prefix NAME] [--tag TAG] [--logs DIR] [-- naoxcs-server flags]
#   naoxcs-client experiment --preset table2 --runs 10 --robots all --out results/fleet
# Without --hosts the servers are processes of this host on the loopback DDS configuration. With
# --hosts (root only) each runs in a network namespace of its own ("host" nxf<pid>h<k>, address
# 10.78.<n>.<k>), joined by a veth pair to a bridge nxf<pid>br (10.78.<n>.254) in this host's
# namespace, like K robots on one switch; clients on this host reach them over the bridge with
# the printed CYCLONEDDS_URI (config/cyclonedds-network.xml, unicast discovery). Everything named
# nxf<pid>... is removed on exit, and leftovers of a fleet.sh that no longer runs are removed at
# start (by that prefix only), their servers with them. NAOXCS_BIN picks another build's programs.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
count=${1:-}
case "$count" in
  -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
  ''|*[!0-9]*|0) echo "fleet.sh: K must be a positive number (try --help)" >&2; exit 2 ;;
esac
shift
prefix=sim
tag=${NAOXCS_DDS_TAG:-naoxcs-fleet-$$}
logs=${TMPDIR:-/tmp}/naoxcs-fleet-$$
hosts=0
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --hosts) hosts=1; shift ;;
    --prefix) prefix="$2"; shift 2 ;;
    --tag) tag="$2"; shift 2 ;;
    --logs) logs="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "fleet.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
if [ "$hosts" -eq 1 ]; then
  [ "$count" -le 200 ] || { echo "fleet.sh: --hosts takes at most 200 servers" >&2; exit 2; }
  [ "$(id -u)" -eq 0 ] || { echo "fleet.sh: --hosts needs root (ip netns add)" >&2; exit 1; }
  command -v ip >/dev/null || { echo "fleet.sh: --hosts needs the ip program (iproute2)" >&2; exit 1; }
fi
# NAOXCS_BIN: another build's programs (the tests give their own build tree's).
bin=${NAOXCS_BIN:-$NAOXCS_BUILD/bin}
[ -x "$bin/naoxcs-server" ] || { naoxcs_build; bin="$NAOXCS_BUILD/bin"; }
export NAOXCS_DDS_TAG="$tag"
mkdir -p "$logs"

net="nxf$$"
pids=()
made_namespaces=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  # A veth pair goes with either end; deleting this host's end is at once, where a deleted
  # namespace takes its interfaces with it only when the kernel gets round to it.
  local k
  for k in $(seq 1 "${#made_namespaces[@]}"); do ip link delete "${net}v$k" 2>/dev/null || true; done
  for ns in "${made_namespaces[@]}"; do ip netns delete "$ns" 2>/dev/null || true; done
  [ "$hosts" -eq 1 ] && ip link delete "${net}br" 2>/dev/null || true
}
trap stop EXIT
trap 'exit 0' INT TERM

# Namespaces and links named nxf<pid>... of a fleet.sh that is no longer running.
remove_stale() {
  local name pid
  for name in $(ip netns list 2>/dev/null | awk '{print $1}') \
              $(ip -o link show 2>/dev/null | awk -F': ' '{print $2}' | cut -d@ -f1); do
    [[ "$name" =~ ^nxf([0-9]+)(h[0-9]+|br|v[0-9]+)$ ]] || continue
    pid=${BASH_REMATCH[1]}
    [ "$pid" != "$$" ] && ! kill -0 "$pid" 2>/dev/null || continue
    if ip netns list | awk '{print $1}' | grep -qx "$name"; then
      # The servers of a fleet.sh that was killed outright still run in its namespaces.
      ip netns pids "$name" 2>/dev/null | xargs -r kill -9 2>/dev/null || true
      ip netns delete "$name" 2>/dev/null || true
    else
      ip link delete "$name" 2>/dev/null || true
    fi
  done
}

if [ "$hosts" -eq 1 ]; then
  remove_stale
  # A /24 of 10.78.0.0/16 that no route of this host overlaps (a wider route that covers it, a
  # narrower one inside it, in any table; the default route aside), so two fleets, or a fleet and
  # a lab network, do not collide.
  routes=$(ip -4 -o route show table all 2>/dev/null | awk '$1 ~ /^[0-9]/ {print $1}')
  overlaps() {  # overlaps A.B.C (a /24) -> 0 when a route above shares addresses with it
    local candidate=$1 route net len a b c d n m bits
    IFS=. read -r a b c _ <<<"$candidate.0"
    local mine=$(( (a << 24) | (b << 16) | (c << 8) ))
    for route in $routes; do
      net=${route%/*}
      len=32
      [ "$route" != "$net" ] && len=${route#*/}
      IFS=. read -r a b c d <<<"$net"
      n=$(( (a << 24) | (b << 16) | (c << 8) | d ))
      bits=$(( len < 24 ? len : 24 ))
      m=$(( bits == 0 ? 0 : (0xffffffff << (32 - bits)) & 0xffffffff ))
      [ $(( n & m )) -eq $(( mine & m )) ] && return 0
    done
    return 1
  }
  subnet=
  for i in $(seq 0 249); do
    candidate="10.78.$(( ($$ + i) % 250 ))"
    overlaps "$candidate" || { subnet=$candidate; break; }
  done
  [ -n "$subnet" ] || { echo "fleet.sh: every 10.78.N.0/24 is in use on this host" >&2; exit 1; }
  ip link add "${net}br" type bridge
  ip addr add "$subnet.254/24" dev "${net}br"
  ip link set "${net}br" up
  peers="<Peer address=\"$subnet.254\"/>"
  for k in $(seq 1 "$count"); do peers+="<Peer address=\"$subnet.$k\"/>"; done
  # Discovery by unicast to every host, in this fleet's tag only.
  fragment="<Domain id=\"any\"><General><AllowMulticast>false</AllowMulticast></General><Discovery><Peers>$peers</Peers><Tag>$tag</Tag></Discovery></Domain>"
  network_uri="file://$NAOXCS_ROOT/config/cyclonedds-network.xml,<CycloneDDS xmlns=\"https://cdds.io/config\">$fragment</CycloneDDS>"
  for k in $(seq 1 "$count"); do
    ns="${net}h$k"
    ip netns add "$ns"
    made_namespaces+=("$ns")
    ip -n "$ns" link set lo up
    ip link add "${net}v$k" type veth peer name eth0 netns "$ns"
    ip link set "${net}v$k" master "${net}br" up
    ip -n "$ns" addr add "$subnet.$k/24" dev eth0
    ip -n "$ns" link set eth0 up
  done
  export CYCLONEDDS_URI="$network_uri"
  export NAOXCS_DDS_INTERFACE="${net}br"
else
  export CYCLONEDDS_URI="file://$NAOXCS_ROOT/config/cyclonedds-loopback.xml"
fi

for k in $(seq 1 "$count"); do
  if [ "$hosts" -eq 1 ]; then
    ip netns exec "${net}h$k" env NAOXCS_DDS_INTERFACE=eth0 \
      "$bin/naoxcs-server" --backend sim --robot-name "$prefix-$k" "${extra[@]}" \
      >"$logs/$prefix-$k.log" 2>&1 &
  else
    "$bin/naoxcs-server" --backend sim --robot-name "$prefix-$k" "${extra[@]}" \
      >"$logs/$prefix-$k.log" 2>&1 &
  fi
  pids+=($!)
  echo "$!" >"$logs/$prefix-$k.pid"
done
where="on this host"
[ "$hosts" -eq 1 ] && where="in network namespaces ${net}h1 ... ${net}h$count on bridge ${net}br ($subnet.0/24)"
naoxcs_log "$count sim servers ($prefix-1 ... $prefix-$count) $where, logs in $logs"
if [ "$hosts" -eq 1 ]; then
  echo "export CYCLONEDDS_URI='$CYCLONEDDS_URI' NAOXCS_DDS_TAG='$NAOXCS_DDS_TAG' NAOXCS_DDS_INTERFACE='$NAOXCS_DDS_INTERFACE'"
else
  echo "export CYCLONEDDS_URI='$CYCLONEDDS_URI' NAOXCS_DDS_TAG='$NAOXCS_DDS_TAG'"
fi
wait -n "${pids[@]}" || true
naoxcs_log "a server exited; stopping the others (see $logs)"
