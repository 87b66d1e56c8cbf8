#!/usr/bin/env bash
# Reproduces docs/xcs-validation.md: runs naoxcs-xcs on the multiplexers and mazes for several seeds,
# aggregates median and range per curve point, and plots docs/img/xcs-*.png with gnuplot.
#   scripts/xcs-validation.sh              10 seeds, every problem (a few CPU minutes)
#   scripts/xcs-validation.sh --seeds 3    fewer seeds
#   scripts/xcs-validation.sh --only maze4 one problem (names below)
#   scripts/xcs-validation.sh --side-by-side DIR [--seeds 3] [--only mux20|mux37|maze5|maze6]
#       runs naoxcs, xcspp and XCSF alternating on 20-mux, Maze5 and Maze6 with the same
#       parameters and prints the learning and CPU-time table; DIR holds xcspp's `xcs` and XCSF's
#       `xcsf` as built by scripts/xcs-reference-build.sh (a missing one is left out)
# Runs are niced and sequential; results go to build/xcs-validation/ (summary.md has the table).
set -euo pipefail
source "$(dirname "$0")/lib.sh"

seeds=10
only=""
side=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --side-by-side) side="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "xcs-validation.sh: unknown argument $1 (try --help)" >&2; exit 2 ;;
  esac
done

# NAOXCS_XCS_TOOL: an already built naoxcs-xcs to use instead of building the project.
if [ -n "${NAOXCS_XCS_TOOL:-}" ]; then
  NAOXCS_BUILD="$NAOXCS_ROOT/build"
  tool="$NAOXCS_XCS_TOOL"
else
  naoxcs_ensure_packages
  naoxcs_build
  tool="$NAOXCS_BUILD/bin/naoxcs-xcs"
fi
# NAOXCS_XCS_OUT: where the CSVs and tables go (default build/xcs-validation), e.g. to run two
# side-by-side benchmarks at once.
out="${NAOXCS_XCS_OUT:-$NAOXCS_BUILD/xcs-validation}"
img="$NAOXCS_ROOT/docs/img"
maps="$NAOXCS_ROOT/tests/data/mazes"
mkdir -p "$out" "$img"

if [ -n "$side" ]; then
  # shellcheck source=scripts/xcs-side-by-side.sh
  source "$NAOXCS_ROOT/scripts/xcs-side-by-side.sh"
  side_by_side "$side" "$seeds"
  exit 0
fi

# experiment NAME ARGS...: one run per seed, then the aggregate curve NAME.csv.
experiment() {
  local name="$1"; shift
  [ -n "$only" ] && [ "$only" != "$name" ] && return 0
  naoxcs_log "$name: $seeds seeds"
  local curves=()
  for seed in $(seq 1 "$seeds"); do
    nice -n 10 "$tool" "$@" --seed "$seed" --progress 0 --log-level warn \
      --csv "$out/$name-$seed.csv" --summary-json "$out/$name-$seed.json"
    curves+=("$out/$name-$seed.csv")
  done
  "$tool" aggregate "${curves[@]}" --output "$out/$name.csv"
}

experiment mux6 mux --bits 6 --problems 5000
experiment mux11 mux --bits 11 --problems 20000
experiment mux20 mux --bits 20 --problems 60000
experiment woods2 maze --map "$maps/woods2.txt" --problems 4000
experiment maze4 maze --map "$maps/maze4.txt" --problems 5000
for m in maze5 maze6; do
  # The maze default: error-first, per-micro offspring fitness, Specify, P# = 0.33, mu = 0.01,
  # N = 2500.
  experiment "$m" maze --map "$maps/$m.txt" --problems 10000
  experiment "$m-plain" maze --map "$maps/$m.txt" --problems 10000 --set doSpecify=false
  experiment "$m-frozen" maze --map "$maps/$m.txt" --problems 10000 --exploit frozen
done
# 37-multiplexer: ~12 CPU s per 100 000 problems and seed, so only on request (--only mux37).
[ "$only" = mux37 ] && experiment mux37 mux --bits 37 --problems 300000 --window 1000 --preset mux37

# plot FILE TITLE YLABEL YRANGE REFERENCE REFERENCE_TITLE CURVE:LABEL...
plot() {
  local file="$1" title="$2" ylabel="$3" yrange="$4" ref="$5" reftitle="$6"; shift 6
  local cmd="" colors=("#1f77b4" "#d62728" "#2ca02c" "#9467bd") i=0 name label
  for spec in "$@"; do
    name="${spec%%:*}"; label="${spec#*:}"
    [ -f "$out/$name.csv" ] || continue
    cmd+="'$out/$name.csv' using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '${colors[$i]}' notitle, "
    cmd+="'$out/$name.csv' using 1:2 with lines lw 2 lc rgb '${colors[$i]}' title '$label (median)', "
    i=$((i + 1))
  done
  [ -n "$cmd" ] || return 0
  gnuplot <<GNUPLOT
set terminal pngcairo size 900,520 font ",11"
set output '$img/$file'
set datafile separator ','
set key bottom right opaque box
set grid
set title '$title'
set xlabel 'explore problems'
set ylabel '$ylabel'
set yrange $yrange
plot ${cmd} $ref with lines dt 2 lw 1.5 lc rgb 'black' title '$reftitle'
GNUPLOT
}

naoxcs_log "plotting into $img"
plot xcs-mux6.png "6-multiplexer: exploit performance (window 50), $seeds seeds, median and range" \
  "fraction correct" "[0.4:1.02]" 1 "100 %" mux6:"6-mux, N=400"
plot xcs-mux11.png "11-multiplexer: exploit performance (window 50), $seeds seeds, median and range" \
  "fraction correct" "[0.4:1.02]" 1 "100 %" mux11:"11-mux, N=800"
plot xcs-mux20.png "20-multiplexer: exploit performance (window 50), $seeds seeds, median and range" \
  "fraction correct" "[0.4:1.02]" 1 "100 %" mux20:"20-mux, N=2000"
plot xcs-woods2.png "Woods2: steps to food, $seeds seeds, median and range" "steps" "[0:10]" \
  1.6875 "optimum 1.69 (Wilson 1995: ~1.7)" woods2:"Woods2, N=800"
plot xcs-maze4.png "Maze4: steps to food, $seeds seeds, median and range" "steps" "[0:15]" 3.5 \
  "optimum 3.5" maze4:"Maze4, N=2500"
plot xcs-maze5.png "Maze5: steps to food, $seeds seeds, median and range" "steps" \
  "[0:50]" 4.611 "optimum 4.61" maze5:"XCS + Specify (default), exploit with update" \
  maze5-plain:"XCS, exploit with update" maze5-frozen:"XCS + Specify, frozen exploit"
plot xcs-maze6.png "Maze6: steps to food, $seeds seeds, median and range" "steps" \
  "[0:50]" 5.194 "optimum 5.19" maze6:"XCS + Specify (default), exploit with update" \
  maze6-plain:"XCS, exploit with update" maze6-frozen:"XCS + Specify, frozen exploit"

# The table: per experiment, the median over seeds of the last 10 curve points, of the first
# point at the solved level, and of the CPU throughput.
{
  echo "| experiment | seeds | final (median of seeds, last 500 exploit problems) | min | max | first solved at (median) | problems per CPU second (median) | macro-classifiers (median) |"
  echo "|---|---|---|---|---|---|---|---|"
  for csv in "$out"/*.csv; do
    name=$(basename "$csv" .csv)
    case "$name" in *-[0-9]|*-[0-9][0-9]) continue ;; esac
    finals=() solved=() speed=() macro=()
    for seed in $(seq 1 "$seeds"); do
      [ -f "$out/$name-$seed.csv" ] || continue
      finals+=("$(tail -n 10 "$out/$name-$seed.csv" | awk -F, '{s += $2} END {printf "%.4f", s / NR}')")
      json="$out/$name-$seed.json"
      solved+=("$(grep -o '"first_solved_at": [0-9]*' "$json" | awk '{print $2}' || true)")
      speed+=("$(grep -o '"problems_per_cpu_second": [0-9.e+]*' "$json" | awk '{printf "%.0f", $2}')")
      macro+=("$(grep -o '"macro_size": [0-9]*' "$json" | awk '{print $2}')")
    done
    median() { printf '%s\n' "$@" | grep -v '^$' | sort -g | awk '{v[NR] = $1} END {if (NR == 0) print "never"; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
    lo=$(printf '%s\n' "${finals[@]}" | sort -g | head -n 1)
    hi=$(printf '%s\n' "${finals[@]}" | sort -g | tail -n 1)
    nsolved=$(printf '%s\n' "${solved[@]}" | grep -vc '^$' || true)
    echo "| $name | ${#finals[@]} | $(median "${finals[@]}") | $lo | $hi | $(median "${solved[@]}") ($nsolved of ${#finals[@]} seeds) | $(median "${speed[@]}") | $(median "${macro[@]}") |"
  done
} > "$out/summary.md"
cat "$out/summary.md"
