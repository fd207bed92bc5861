#!/bin/sh
# Number formatting (the CSV writer's shortest round-trip numbers): ns per
# number on 3e6 values (tests/c/fmtbench: random bit patterns and
# simulation-like values, beside glibc's %.17g), then the two trainsim
# runs whose time formatting matters in: the 12-car 2D run (180 s,
# synthetic track) and the 12-car lumped run (1800 s, level, 180,001 rows
# of 12 numbers), CPU time (user + system), median of $REPEAT (default 5)
# runs, with rows per second and output bytes.
set -eu
TOP=$(cd "$(dirname "$0")/.." && pwd)
BIN=${DYNCOUPLE_BIN:-$TOP/bin}
. "$(cd "$(dirname "$0")" && pwd)/lib/timeit.sh"
TBIN=${DYNCOUPLE_TBIN:-$TOP/build/obj/t}
REPEAT=${REPEAT:-5}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$TBIN/fmtbench" 3000000

# run_ NAME ARGS...: median CPU time of $REPEAT runs of trainsim ARGS
run_() {
	name=$1
	shift
	: >"$tmp/cpu"
	i=0
	while [ "$i" -lt "$REPEAT" ]; do
		timeit "$tmp/time" "$BIN/trainsim" "$@" >"$tmp/out.csv"
		awk '{ print $1 + $2 }' "$tmp/time" >>"$tmp/cpu"
		i=$((i + 1))
	done
	rows=$(($(wc -l <"$tmp/out.csv") - 1))
	bytes=$(wc -c <"$tmp/out.csv")
	sort -n "$tmp/cpu" | awk -v w="$name" -v r="$rows" -v b="$bytes" '
		{ c[NR] = $1 } END { m = c[int((NR + 1) / 2)]; if (m < 0.01) m = 0.01
		printf "%-36s cpu %6.3f s (median of %d), %d rows = %8.0f rows/s, %d bytes\n",
		    w, m, NR, r, r / m, b }'
}
run_ "12-car 2D, 180 s, synthetic track" --train coupled --track "$TOP/data/track-synthetic.csv" --duration 180
run_ "12-car lumped, 1800 s, level" --train coupled --model lumped --duration 1800
