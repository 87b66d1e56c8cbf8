# Side-by-side mode of scripts/xcs-validation.sh (sourced by it): naoxcs-xcs, xcspp and XCSF run
# alternating, seed by seed, on the same problems with the same parameters, and one table of
# learning figures and CPU throughput comes out, ratios taken within this run. Uses $tool, $out
# and $maps of xcs-validation.sh.

# cpu_of FILE: user + system seconds written by /usr/bin/time -f '%U %S'.
cpu_of() { awk '{print $1 + $2}' "$1"; }

# timed CPUFILE CMD...: runs CMD niced, its CPU time into CPUFILE.
timed() {
  local cpu="$1"; shift
  nice -n 10 /usr/bin/time -f '%U %S' -o "$cpu" "$@"
}

# first_at FILE COLUMN THRESHOLD: first x (column 1) whose COLUMN reaches THRESHOLD, or "never".
first_at() {
  awk -F'[ ,]+' -v c="$2" -v t="$3" 'NR > 1 || $1 ~ /^[0-9]/ { if ($1 ~ /^[0-9]/ && $c >= t) { print $1; found = 1; exit } }
    END { if (!found) print "never" }' "$1"
}

# median_range VALUES...: "median (min–max)" of numbers, "never" kept out and counted.
median_range() {
  printf '%s\n' "$@" | awk '
    /^never$/ { never++; next }
    /^[0-9.e+-]+$/ { v[++n] = $1 }
    END {
      if (n == 0) { print "never"; exit }
      for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
      m = (n % 2) ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
      printf "%.6g (%.6g–%.6g)%s\n", m, v[1], v[n], never ? sprintf(", %d never", never) : ""
    }'
}

median_of() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# xcsf_config FILE N P_HASH TRIALS WINDOW SEED GAMMA AS_SUBSUMPTION: an XCSF JSON configuration
# with the butz-wilson values (rewards there are 0..1, so epsilon_0 = 10/1000), ternary conditions,
# constant predictions, random exploration, one thread.
xcsf_config() {
  cat > "$1" <<JSON
{"omp_num_threads": 1, "random_state": $6, "pop_init": false, "max_trials": $4,
 "perf_trials": $5, "pop_size": $2, "loss_func": "mae", "gamma": $7, "teletransportation": 50,
 "p_explore": 1.0, "set_subsumption": $8, "theta_sub": 20, "e0": 0.01, "alpha": 0.1, "nu": 5,
 "beta": 0.2, "delta": 0.1, "theta_del": 20, "init_fitness": 0.01, "init_error": 0,
 "m_probation": 1000000000, "stateful": true, "compaction": false,
 "ea": {"select_type": "roulette", "theta_ea": 25, "lambda": 2, "p_crossover": 0.8,
        "err_reduc": 1, "fit_reduc": 0.1, "subsumption": true, "pred_reset": false},
 "action": {"type": "integer"},
 "condition": {"type": "ternary", "args": {"p_dontcare": $3, "bits": 1}},
 "prediction": {"type": "constant"}}
JSON
}

# The parameters passed to every implementation: the butz-wilson preset, two-point crossover,
# p_I = 10, epsilon_I = 0, epsilon_0 = 10 (xcspp's own default is 0.1); mutation, selection and N
# per benchmark (bench below).
xcspp_common=(--alpha 0.1 --beta 0.2 --epsilon-0 10 --nu 5 --gamma 0.71 --theta-ga 25 --chi 0.8
  --x-method two-point --theta-del 20 --delta 0.1 --theta-sub 20 --p-i 10
  --epsilon-i 0 --f-i 0.01 --p-explr 1 --do-ga-subsumption true --explore 1 --exploit 1)

side_by_side() {
  local dir="$1" seeds="$2" sb="$out/side-by-side"
  local have_xcspp=0 have_xcsf=0
  [ -x "$dir/xcs" ] && have_xcspp=1
  [ -x "$dir/xcsf" ] && have_xcsf=1
  mkdir -p "$sb"
  naoxcs_log "side by side: $seeds seeds; xcspp: $have_xcspp, XCSF: $have_xcsf (from $dir)"
  local table="$sb/table.md"
  {
    echo "| benchmark | implementation | runs | learning: median (range) | problems per CPU s (median) | naoxcs ÷ it, same run |"
    echo "|---|---|---|---|---|---|"
  } > "$table"
  # bench NAME KIND(mux|maze) PROBLEMS WINDOW N P_HASH AS_SUB MU SELECTION(roulette|tournament)
  #   BITS_OR_MAP
  bench() {
    local name="$1" kind="$2" problems="$3" window="$4" n="$5" phash="$6" assub="$7" mu="$8"
    local selection="$9" map="${10}" bits="${10}" tau=0
    [ "$selection" = tournament ] && tau=0.4
    local s impl learn_n=() learn_p=() learn_f=() cpu_n=() cpu_p=() cpu_f=()
    for s in $(seq 1 "$seeds"); do
      local base="$sb/$name-$s"
      # naoxcs
      if [ "$kind" = mux ]; then
        timed "$base-naoxcs.cpu" "$tool" mux --bits "$bits" --problems "$problems" --window "$window" \
          --seed "$s" --progress 0 --log-level warn --csv "$base-naoxcs.csv" \
          --set N="$n" P_hash="$phash" selection="$selection" tau=0.4 crossover=two-point p_I=10 \
          epsilon_I=0 epsilon_0=10 mu="$mu" doActionSetSubsumption="$assub"
        learn_n+=("$(first_at "$base-naoxcs.csv" 2 0.99)")
      else
        timed "$base-naoxcs.cpu" "$tool" maze --map "$map" --problems "$problems" --window 50 \
          --seed "$s" --progress 0 --log-level warn --csv "$base-naoxcs.csv" \
          --set N="$n" P_hash="$phash" selection="$selection" tau=0.4 crossover=two-point p_I=10 \
          epsilon_I=0 epsilon_0=10 mu="$mu" doActionSetSubsumption="$assub"
        learn_n+=("$(tail -n 10 "$base-naoxcs.csv" | awk -F, '{s += $2} END {printf "%.4f", s / NR}')")
      fi
      cpu_n+=("$(awk -v p="$problems" '{print p / ($1 + $2)}' "$base-naoxcs.cpu")")
      # xcspp (no seed option: it seeds itself from std::random_device)
      if [ "$have_xcspp" = 1 ]; then
        local env=(--mux "$bits") interval="$window"
        [ "$kind" = maze ] && env=(--blc "$map" --max-step 50) && interval=500
        ( cd "$sb" && timed "$base-xcspp.cpu" "$dir/xcs" "${env[@]}" "${xcspp_common[@]}" -N "$n" \
            --mu "$mu" --tau "$tau" \
            --p-sharp "$phash" --do-as-subsumption "$assub" --iter "$problems" \
            --summary-interval "$interval" -p "$name-$s-xcspp-" -S summary.csv > /dev/null )
        if [ "$kind" = mux ]; then
          learn_p+=("$(awk -F, 'NR > 1 && $2 >= 990 {print $1; f = 1; exit} END {if (!f) print "never"}' "$sb/$name-$s-xcspp-summary.csv")")
        else
          learn_p+=("$(tail -n 1 "$sb/$name-$s-xcspp-summary.csv" | awk -F, '{print $6}')")
        fi
        cpu_p+=("$(awk -v p="$problems" '{print p / ($1 + $2)}' "$base-xcspp.cpu")")
      fi
      # XCSF
      if [ "$have_xcsf" = 1 ]; then
        local trials_window="$window" args=(mp "$bits")
        [ "$kind" = maze ] && trials_window=500 && args=(maze "$map")
        xcsf_config "$base-xcsf.json" "$n" "$phash" "$problems" "$trials_window" "$s" 0.71 "$assub"
        ( cd "$sb" && timed "$base-xcsf.cpu" "$dir/xcsf" "${args[@]}" "$base-xcsf.json" \
            | grep -E '^[0-9]+ [0-9.]+ [0-9.]+ [0-9]+$' > "$base-xcsf.txt" )
        if [ "$kind" = mux ]; then
          learn_f+=("$(awk '$2 >= 0.99 {print $1; f = 1; exit} END {if (!f) print "never"}' "$base-xcsf.txt")")
        else
          learn_f+=("$(tail -n 1 "$base-xcsf.txt" | awk '{print $2}')")
        fi
        cpu_f+=("$(awk -v p="$problems" '{print p / ($1 + $2)}' "$base-xcsf.cpu")")
      fi
    done
    local what="first ≥ 99 % ($window-problem window)"
    [ "$kind" = maze ] && what="steps, last 500 exploit problems"
    local mn; mn=$(median_of "${cpu_n[@]}")
    echo "| $name ($what) | naoxcs | $seeds | $(median_range "${learn_n[@]}") | $(printf '%.0f' "$mn") | 1 |" >> "$table"
    if [ "$have_xcspp" = 1 ]; then
      local mp; mp=$(median_of "${cpu_p[@]}")
      echo "| | xcspp | $seeds | $(median_range "${learn_p[@]}") | $(printf '%.0f' "$mp") | $(awk -v a="$mn" -v b="$mp" 'BEGIN {printf "%.1f×", a / b}') |" >> "$table"
    fi
    if [ "$have_xcsf" = 1 ]; then
      local mf; mf=$(median_of "${cpu_f[@]}")
      echo "| | XCSF | $seeds | $(median_range "${learn_f[@]}") | $(printf '%.0f' "$mf") | $(awk -v a="$mn" -v b="$mf" 'BEGIN {printf "%.1f×", a / b}') |" >> "$table"
    fi
  }
  # The butz-wilson values with roulette selection on 20-mux; the mux37 preset (tournament,
  # mu = 0.01) on 37-mux (only on request: xcspp needs minutes per run); the maze defaults
  # (N = 2500, mu = 0.01) on the mazes, where naoxcs also keeps Specify on and xcspp has none.
  # XCSF keeps roulette selection and its own mutation settings (xcsf_config).
  [ -z "$only" ] || [ "$only" = mux20 ] && bench mux20 mux 60000 1000 2000 0.33 true 0.04 roulette 20
  [ "$only" = mux37 ] && bench mux37 mux 200000 1000 5000 0.65 true 0.01 tournament 37
  [ -z "$only" ] || [ "$only" = maze5 ] && bench maze5 maze 10000 50 2500 0.33 false 0.01 roulette "$maps/maze5.txt"
  [ -z "$only" ] || [ "$only" = maze6 ] && bench maze6 maze 10000 50 2500 0.33 false 0.01 roulette "$maps/maze6.txt"
  cat "$table"
}
