#!/bin/sh
# The article's coupling case as a whole pipeline (issue 4: under 1 s):
# d0calc | gapref (tanh, 180 s at 100 Hz) | trainsim (12-car 2D, default
# disturbances) | metrics.  Best of 3 wall-clock runs, and the CPU time
# (user + system of all four processes) of that run.
set -eu
BIN=${DYNCOUPLE_BIN:-$(cd "$(dirname "$0")/.." && pwd)/bin}
. "$(cd "$(dirname "$0")" && pwd)/lib/timeit.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/pipe.sh" <<PIPE
"$BIN/d0calc" </dev/null | "$BIN/gapref" --shape tanh --process couple --d0 - --quiet |
	"$BIN/trainsim" --rg -0.005 | "$BIN/metrics" >/dev/null
PIPE
best=""
for i in 1 2 3; do
	timeit "$tmp/time" sh "$tmp/pipe.sh"
	read -r user sys wall <"$tmp/time"
	best=$(awk -v b="$best" -v w="$wall" -v u="$user" -v s="$sys" 'BEGIN {
		if (b == "" || w < b + 0) print w, u + s; else print b }')
done
awk -v r="$best" 'BEGIN { split(r, a, " ");
	printf "pipeline d0calc|gapref|trainsim 2d|metrics, 180 s simulated: wall %.2f s (best of 3), cpu %.2f s%s\n",
	    a[1], a[2], a[1] < 1.0 ? " (meets 1 s)" : " (ABOVE 1 s)" }'
