#!/bin/sh
# trainsim speed (issue 3): wall time, CPU time and real-time factor
# (simulated seconds per second), output included (100 Hz rows of %.17g
# numbers written to a file), one core.  Targets: 12-car 2D >= 300x at a
# converged step, lumped >= 2000x.  The factor is given on the wall clock
# and on the process's CPU time (user + system), which is what one core
# delivers when other jobs share the machine; each case is the best of
# REPEAT (default 3) runs.  The 214-car train is the
# size of the group's published parallel demonstration (29 h of wall clock
# for a 3 h trip on 216 cores).
set -eu
BIN=${DYNCOUPLE_BIN:-$(cd "$(dirname "$0")/.." && pwd)/bin}
TOP=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
# case_ NAME DURATION TARGET ARGS...: the best of $REPEAT runs (the machine
# is shared: the minimum is the least disturbed measurement)
REPEAT=${REPEAT:-3}
case_() {
	name=$1 dur=$2 target=$3
	shift 3
	best=""
	n=$REPEAT
	[ "$name" = "${name#214-car 2D}" ] || n=1     # 15 s a run: once
	i=0
	while [ "$i" -lt "$n" ]; do
		/usr/bin/time -f '%e %U %S' -o "$tmp/time" "$BIN/trainsim" --duration "$dur" "$@" >"$tmp/out.csv"
		best=$(awk -v b="$best" '{ c = $2 + $3; if (b == "" || c < b + 0) print c; else print b }' "$tmp/time")
		[ "$best" != "$(awk '{ print $2 + $3 }' "$tmp/time")" ] || cp "$tmp/time" "$tmp/best"
		i=$((i + 1))
	done
	rows=$(($(wc -l <"$tmp/out.csv") - 1))
	read -r wall user sys <"$tmp/best"
	awk -v w="$name" -v d="$dur" -v e="$wall" -v u="$user" -v s="$sys" -v t="$target" -v r="$rows" 'BEGIN {
		c = u + s; if (c < 0.01) c = 0.01; if (e < 0.01) e = 0.01
		fw = d / e; fc = d / c
		printf "%-44s %5.0f s: wall %6.2f s = %6.0fx, cpu %6.2f s = %6.0fx%s, %d rows\n",
		    w, d, e, fw, c, fc, t == 0 ? "" : (fc >= t ? " (meets " t "x)" : " (BELOW " t "x)"), r }'
}

track="--track $TOP/data/track-synthetic.csv"
# shellcheck disable=SC2086
case_ "12-car 2D, dt 2e-3 (default), synthetic track" 180 300 --train coupled $track
# shellcheck disable=SC2086
case_ "12-car 2D, dt 1e-3" 180 0 --train coupled $track --dt 0.001
# shellcheck disable=SC2086
case_ "12-car lumped, dt 1e-2 (default)" 180 2000 --train coupled --model lumped $track
case_ "12-car lumped, dt 1e-2, level, 10x longer" 1800 2000 --train coupled --model lumped
# shellcheck disable=SC2086
case_ "12-car lumped, dt 2e-3" 180 0 --train coupled --model lumped $track --dt 0.002
case_ "214-car 2D, dt 2e-3, level straight track" 180 0 --train single --cars 214 --start-m 6000
case_ "214-car lumped, dt 1e-2 (default)" 180 0 --train single --cars 214 --start-m 6000 --model lumped
# The coupling pipeline of issue 4 (reference, controller, radio, sensors) on
# the 2D model (one run; the three processes' CPU time).
/usr/bin/time -f '%e %U %S' -o "$tmp/time" sh -c "'$BIN/d0calc' | '$BIN/gapref' --d0 - --shape tanh --process couple 2>/dev/null | '$BIN/trainsim' >'$tmp/out.csv'"
read -r wall user sys <"$tmp/time"
awk -v e="$wall" -v u="$user" -v s="$sys" 'BEGIN { printf "%-44s %5.0f s: wall %6.2f s = %6.0fx, cpu %6.2f s = %6.0fx\n",
    "d0calc | gapref | trainsim (2D, dynamic)", 180, e, 180 / e, u + s, 180 / (u + s) }'
