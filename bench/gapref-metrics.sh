#!/bin/sh
# Throughput of gapref and metrics in rows per second with round-trip
# (%.17g) numbers; target at least 500,000 rows/s each (issue 2), in
# constant memory (peak resident set printed for metrics).
# About 1.8 million rows per case (a 180 s tanh reference at --dt 1e-4);
# the trainsim-like stream for metrics is 1 million rows made with awk.
set -eu
BIN=${DYNCOUPLE_BIN:-$(cd "$(dirname "$0")/.." && pwd)/bin}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

now() { date +%s.%N; }
# report WHAT ROWS START END [EXTRA]
report() {
	awk -v w="$1" -v n="$2" -v a="$3" -v b="$4" -v x="${5:-}" 'BEGIN {
		s = b - a; r = n / s
		printf "%-44s %8d rows in %6.3f s = %9.0f rows/s (%s)%s\n", w, n, s, r,
		    (r >= 500000 ? "meets 500000" : "BELOW 500000"), x }'
}
rows() { echo $(($(wc -l <"$1") - 1)); }
rss() { /usr/bin/time -f '%M' "$@" 2>&1 >/dev/null | tail -n 1; }

t0=$(now)
"$BIN/gapref" --shape tanh --process couple --dt 0.0001 >"$tmp/tanh.csv" 2>/dev/null
t1=$(now)
report "gapref tanh (to a file)" "$(rows "$tmp/tanh.csv")" "$t0" "$t1"

t0=$(now)
"$BIN/gapref" --shape exp --process couple --dt 0.00005 >"$tmp/exp.csv" 2>/dev/null
t1=$(now)
report "gapref exp (to a file)" "$(rows "$tmp/exp.csv")" "$t0" "$t1"
rm -f "$tmp/exp.csv"

t0=$(now)
"$BIN/metrics" "$tmp/tanh.csv" >/dev/null
t1=$(now)
report "metrics on the gapref stream" "$(rows "$tmp/tanh.csv")" "$t0" "$t1" \
    "; peak RSS $(rss "$BIN/metrics" "$tmp/tanh.csv") kB"
rm -f "$tmp/tanh.csv"

awk 'BEGIN { pi = atan2(0, -1)
	print "t_s,gap_m,gap_ref_m,coupled,end_coupler_force_N,f1_acc_mps2"
	for (i = 0; i < 1000000; i++) { t = i / 10000
		printf "%.17g,%.17g,%.17g,%d,%.17g,%.17g\n", t, 1 - t / 50, 1 - t / 50, (t >= 50), 1000 * sin(t), 0.1 * sin(2 * pi * t) } }' >"$tmp/ts.csv"
t0=$(now)
"$BIN/metrics" "$tmp/ts.csv" >/dev/null
t1=$(now)
report "metrics on a trainsim-like stream (jerk)" "$(rows "$tmp/ts.csv")" "$t0" "$t1" \
    "; peak RSS $(rss "$BIN/metrics" "$tmp/ts.csv") kB"
