#!/usr/bin/env bash
# Whole-process figures, as users run the tools (called by `./tasks.sh bench`):
#   1. `cosine-astar scen` against the `pathfinding` crate's `astar` (benches/peers/pathfinding_scen.rs)
#      on the same map and scenario files, best of 3 alternated runs each;
#   2. instructions per expanded cell of the whole `cosine-astar scen` process (callgrind,
#      when valgrind is installed);
#   3. the growth table: time and instructions of one search against the grid side.
# The maps are made by the project's own generator (examples/make_scenario.rs): an 80×80 map
# with 35 % obstacles and 5,000 problems, and an *equivalent* of Moving AI's random512-10-0
# (512×512, 10 % obstacles, 178 buckets of 10 problems: the same size, rate and layout, not the
# Moving AI file, which cannot be fetched here).
# QUICK=1 runs each workload once, skips callgrind and the 2048/4096 growth rows.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

QUICK=${QUICK:-0}
DATA=target/bench-data
cargo build --release --quiet --bin cosine-astar --example pathfinding_scen --example make_scenario --example growth
# Run copies, so that a rebuild during the run cannot change what is measured.
mkdir -p "$DATA/bin"
cp target/release/cosine-astar target/release/examples/{pathfinding_scen,make_scenario,growth} "$DATA/bin/"
BIN=$DATA/bin/cosine-astar
PEER=$DATA/bin/pathfinding_scen
GROWTH=$DATA/bin/growth
S80=$DATA/random80-35-5k
S512=$DATA/random512-10-equiv
[[ -f $S80.map.scen ]] || $DATA/bin/make_scenario 80 0.35 1 pairs 5000 "$S80"
[[ -f $S512.map.scen ]] || $DATA/bin/make_scenario 512 0.1 0 buckets 178 "$S512"

# best_seconds CMD...: the fastest of 3 runs (1 with QUICK=1), user + system time, to the
# millisecond (bash's `time`; GNU time prints hundredths, too coarse for a 0.1 s run).
best_seconds() {
  local best="" t i runs=3 TIMEFORMAT='%3U %3S'
  [[ $QUICK == 1 ]] && runs=1
  for ((i = 0; i < runs; i++)); do
    { time "$@" >/dev/null 2>&1; } 2>"$DATA/time.txt"
    t=$(tail -1 "$DATA/time.txt" | awk '{print $1 + $2}')
    if [[ -z $best ]] || awk -v a="$t" -v b="$best" 'BEGIN{exit !(a < b)}'; then best=$t; fi
  done
  echo "$best"
}

# mean_expanded FILE: mean of the "expanded" field of a jsonl file.
mean_expanded() { grep -o '"expanded":[0-9]*' "$1" | awk -F: '{s += $2; n++} END {printf "%.1f", s / n}'; }

echo "## Whole process: cosine-astar scen against pathfinding::astar"
echo
echo "| workload | ours, default (s) | ours, --tie high-g (s) | pathfinding::astar (s) | ratio default | ratio high-g | mean expanded: default / high-g / peer |"
echo "|---|---:|---:|---:|---:|---:|---|"
for w in "80×80 35 %, 4-connected, 5,000 problems|$S80|4" "512×512 10 % (random512-10-0 equivalent), 8-connected, 1,780 problems|$S512|8"; do
  IFS='|' read -r name stem nb <<<"$w"
  ours=(--neighborhood "$nb")
  $BIN scen "$stem.map.scen" "${ours[@]}" >"$DATA/ours.jsonl" 2>/dev/null
  $BIN scen "$stem.map.scen" "${ours[@]}" --tie high-g >"$DATA/ours-high-g.jsonl" 2>/dev/null
  $PEER "$stem.map" "$stem.map.scen" "$nb" >"$DATA/peer.jsonl" 2>/dev/null
  # Equal work: the same problems found, with equal lengths (the peer's integer costs round
  # √2 to 1.4142, hence the relative tolerance).
  paste -d' ' <(grep -o '"length":[^,]*' "$DATA/ours-high-g.jsonl") <(grep -o '"length":[^,]*' "$DATA/peer.jsonl") |
    awk -v name="$name" '{split($1, a, ":"); split($2, b, ":"); if ((a[2] == "null") != (b[2] == "null") || (a[2] != "null" && (a[2] - b[2] > 1e-4 * a[2] + 1e-9 || b[2] - a[2] > 1e-4 * a[2] + 1e-9))) {print "length differs on " name ", problem " NR - 1 ": " $0 > "/dev/stderr"; exit 1}}'
  t_ours=$(best_seconds $BIN scen "$stem.map.scen" "${ours[@]}")
  t_high=$(best_seconds $BIN scen "$stem.map.scen" "${ours[@]}" --tie high-g)
  t_peer=$(best_seconds $PEER "$stem.map" "$stem.map.scen" "$nb")
  awk -v n="$name" -v a="$t_ours" -v h="$t_high" -v p="$t_peer" \
    -v e="$(mean_expanded "$DATA/ours.jsonl") / $(mean_expanded "$DATA/ours-high-g.jsonl") / $(mean_expanded "$DATA/peer.jsonl")" \
    'BEGIN { printf "| %s | %.3f | %.3f | %.3f | %.2f× | %.2f× | %s |\n", n, a, h, p, p / a, p / h, e }'
done
echo

if [[ $QUICK != 1 ]] && command -v valgrind >/dev/null; then
  echo "## Instructions per expanded cell, whole cosine-astar scen process (callgrind, default options)"
  echo
  echo "| workload | problems | instructions | expanded | per expanded cell | pathfinding::astar per expanded cell |"
  echo "|---|---:|---:|---:|---:|---:|"
  for w in "80×80 35 %, 4-connected|$S80|4|1000" "512×512 10 % equivalent, 8-connected|$S512|8|300"; do
    IFS='|' read -r name stem nb count <<<"$w"
    head -n $((count + 1)) "$stem.map.scen" >"$DATA/head.map.scen"
    count_ir() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >"$DATA/cg.jsonl" | awk '/Collected/ {print $4}'; }
    ir=$(count_ir $BIN scen "$DATA/head.map.scen" --map "$stem.map" --neighborhood "$nb")
    ex=$(grep -o '"expanded":[0-9]*' "$DATA/cg.jsonl" | awk -F: '{s += $2} END {print s}')
    ir_peer=$(count_ir $PEER "$stem.map" "$DATA/head.map.scen" "$nb")
    ex_peer=$(grep -o '"expanded":[0-9]*' "$DATA/cg.jsonl" | awk -F: '{s += $2} END {print s}')
    awk -v n="$name" -v c="$count" -v i="$ir" -v e="$ex" -v ip="$ir_peer" -v ep="$ex_peer" \
      'BEGIN { printf "| %s | first %d | %d | %d | %.0f | %.0f |\n", n, c, i, e, i / e, ip / ep }'
  done
  echo
else
  echo "(instruction counts skipped: QUICK=1 or valgrind not installed; apt-get install valgrind)"
  echo
fi

echo "## Where the work grows: one search (restart + run, default options) against the grid side"
echo
if [[ $QUICK == 1 ]]; then
  $GROWTH quick
else
  $GROWTH
fi
if [[ $QUICK != 1 ]] && command -v valgrind >/dev/null; then
  echo
  echo "| side | problem | instructions per search | expanded | per expanded cell |"
  echo "|---:|---|---:|---:|---:|"
  for kind in fixed corner; do
    for side in 64 128 256 512 1024 2048 4096; do
      reps=10
      [[ $kind == corner ]] && reps=1
      out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect='growth::measured' \
        $GROWTH one "$side" "$kind" "$reps" 2>&1)
      ir=$(awk '/Collected/ {print $4}' <<<"$out")
      ex=$(grep -E '^[0-9]+$' <<<"$out" | tail -1)
      awk -v s="$side" -v k="$kind" -v i="$ir" -v r="$reps" -v e="$ex" \
        'BEGIN { printf "| %d | %s | %.0f | %d | %.0f |\n", s, k, i / r, e, i / r / e }'
    done
  done
fi
