#!/usr/bin/env bash
# Instructions per decision, counted by callgrind: deterministic where times
# of a few nanoseconds are not. Each implementation runs twice, for N and 2N
# decisions; the difference divided by N is the cost of one decision, setup
# and input generation cancelling out.
#   bash bench/instructions.sh            # every implementation
#   bash bench/instructions.sh seed/bt    # some of them
#   bash bench/instructions.sh expand     # instructions to expand 1,000 and 10,000 nodes
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || { echo "valgrind is needed: apt-get install valgrind"; exit 1; }
cargo build -q --release -p bt_bench --bin instructions --bin expand_once
bin=target/release/instructions
if [ "${1:-}" = expand ]; then
  counts=()
  for nodes in 1000 10000; do
    c=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/expand_once "$nodes" 2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p')
    counts+=("$c")
    printf 'expand %6s nodes: %14s instructions\n' "$nodes" "$c"
  done
  awk -v a="${counts[0]}" -v b="${counts[1]}" 'BEGIN { printf "growth for 10x the nodes: %.1fx\n", b / a }'
  exit 0
fi
n=200000
count() { # implementation decisions -> instructions
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$1" "$2" 2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
impls=("$@")
[ ${#impls[@]} -gt 0 ] || mapfile -t impls < <("$bin")
printf '%-24s %14s %10s\n' implementation instructions ratio
declare -A base
for impl in "${impls[@]}"; do
  a=$(count "$impl" "$n"); b=$(count "$impl" $((2 * n)))
  per=$(awk -v a="$a" -v b="$b" -v n="$n" 'BEGIN { printf "%.1f", (b - a) / n }')
  scenario=${impl%%/*}
  [ -n "${base[$scenario]:-}" ] || base[$scenario]=$per
  ratio=$(awk -v p="$per" -v q="${base[$scenario]}" 'BEGIN { printf "%.2fx", p / q }')
  printf '%-24s %14s %10s\n' "$impl" "$per" "$ratio"
done
