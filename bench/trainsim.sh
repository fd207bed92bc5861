#!/bin/sh
# trainsim speed (issue 3): wall time and real-time factor (simulated
# seconds per wall second), output included (100 Hz rows, %.17g, to a
# file), one core.  Targets: 12-car 2D >= 300x at a converged step,
# lumped >= 2000x.  The 214-car train is the size of the group's published
# parallel demonstration (29 h of wall clock for a 3 h trip on 216 cores).
set -eu
BIN=${DYNCOUPLE_BIN:-$(cd "$(dirname "$0")/.." && pwd)/bin}
TOP=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

now() { date +%s.%N; }
# case NAME DURATION TARGET ARGS...: runs trainsim, prints wall time and factor
case_() {
	name=$1 dur=$2 target=$3
	shift 3
	t0=$(now)
	"$BIN/trainsim" --duration "$dur" "$@" >"$tmp/out.csv"
	t1=$(now)
	rows=$(($(wc -l <"$tmp/out.csv") - 1))
	awk -v w="$name" -v d="$dur" -v a="$t0" -v b="$t1" -v t="$target" -v r="$rows" 'BEGIN {
		s = b - a; f = d / s
		printf "%-46s %6.0f s simulated in %7.3f s wall = %7.0fx real time%s (%d rows)\n",
		    w, d, s, f, t == 0 ? "" : (f >= t ? " (meets " t "x)" : " (BELOW " t "x)"), r }'
}

track="--track $TOP/data/track-synthetic.csv"
# shellcheck disable=SC2086
case_ "12-car 2D, dt 2e-3 (default), synthetic track" 180 300 --train coupled $track
# shellcheck disable=SC2086
case_ "12-car 2D, dt 1e-3" 180 0 --train coupled $track --dt 0.001
# shellcheck disable=SC2086
case_ "12-car lumped, dt 2e-3 (default)" 180 2000 --train coupled --model lumped $track
# shellcheck disable=SC2086
case_ "12-car lumped, dt 1e-2" 180 2000 --train coupled --model lumped $track --dt 0.01
case_ "214-car 2D, dt 2e-3, level straight track" 180 0 --train single --cars 214 --start-m 6000
case_ "214-car lumped, dt 2e-3" 180 0 --train single --cars 214 --start-m 6000 --model lumped
case_ "214-car lumped, dt 1e-2" 180 0 --train single --cars 214 --start-m 6000 --model lumped --dt 0.01
