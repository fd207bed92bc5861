#!/usr/bin/env bash
# The d0 check by bisection: the smallest starting gap from which a
# leader emergency brake at 5 s (during gapref's 30 s pre-hold, so at
# the starting gap) brings no contact (the smallest gap_m over the run
# above 0), bisected to TOL metres between 0 and d0calc's rounded d0,
# against d0calc's d0 and its value without the safety factor (--ws 1).
# The follower at full traction until its brake (--worst-case) unless
# WORST=0. One CSV row: the speed, d0calc's d0 (rounded and not), d0
# without ws, de1 + de2 (the two stopping distances alone), the smallest
# gap from the rounded d0 and the gap lost from it, the bracket
# [contact, safe] the bisection ended on, the smallest gap from its safe
# end, the runs it took and how many of them stopped on a failed check
# after the contact (the 2D model's contact solve after an impact).
# Usage: sh examples/d0-bisect.sh [SPEED_KMH [TOL_M]]   (default 80 0.01)
#        extra trainsim options in $TRAINSIM_OPTS (--model lumped,
#        --delay-mean 0.125 --delay-std 0, --seed 2, ...); WORST=0
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@"    # sh x.sh too: pipefail
set -euo pipefail
. "$(dirname "$0")/paths-common.sh"
v=${1:-80} tol=${2:-0.01}
worst=--worst-case
[ "${WORST:-1}" != 0 ] || worst=""
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# field NAME: column NAME of the one-row CSV on standard input
field() {
	awk -F, -v n="$1" 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
	    { print $c[n]; exit }'
}
d0calc --speed-kmh "$v" >"$tmp/d0.csv"
d0=$(field d0_m <"$tmp/d0.csv")
d0r=$(field d0_rounded_m <"$tmp/d0.csv")
de=$(awk -F, 'NR == 2 { printf "%.6g", $12 + $13 }' "$tmp/d0.csv")
d0n=$(d0calc --speed-kmh "$v" --ws 1 | field d0_m)
runs=0 failed=0
# mingap GAP: gmin, the smallest gap over the run from the starting gap GAP
# shellcheck disable=SC2086
mingap() {
	runs=$((runs + 1))
	gapref --shape tanh --process couple --d0 "$1" --speed-kmh "$v" --quiet >"$tmp/ref.csv"
	trainsim --quiet --duration 50 --leader-brake 5 $worst ${TRAINSIM_OPTS:-} \
	    "$tmp/ref.csv" 2>"$tmp/err" >"$tmp/s.csv" && rc=0 || rc=$?
	[ "$rc" -ne 2 ] || { cat "$tmp/err" >&2; exit 2; }
	awk -F, 'NR > 1 && (m == "" || $2 < m) { m = $2 } END { printf "%.6g\n", m }' "$tmp/s.csv" >"$tmp/g"
	# a run that stopped on a failed check after a contact still
	# answers (the contact came first); one that stopped before fails
	if [ "$rc" -ne 0 ]; then
		if awk '{ exit !($1 == "" || $1 > 0) }' "$tmp/g"; then
			cat "$tmp/err" >&2
			echo "d0-bisect.sh: the run from $1 m failed before any contact" >&2
			exit 1
		fi
		failed=$((failed + 1))
	fi
	gmin=$(cat "$tmp/g")
}
mingap "$d0r"
g0=$gmin
awk -v g="$g0" 'BEGIN { exit !(g > 0) }' ||
	{ echo "d0-bisect.sh: contact from d0calc's $d0r m at $v km/h: nothing to bisect" >&2; exit 1; }
lo=0 hi=$d0r ghi=$g0
while awk -v l="$lo" -v h="$hi" -v t="$tol" 'BEGIN { exit !(h - l > t) }'; do
	mid=$(awk -v l="$lo" -v h="$hi" 'BEGIN { printf "%.6f", (l + h) / 2 }')
	mingap "$mid"
	g=$gmin
	if awk -v g="$g" 'BEGIN { exit !(g > 0) }'; then
		hi=$mid ghi=$g
	else
		lo=$mid
	fi
done
echo "speed_kmh,d0_m,d0_rounded_m,d0_ws1_m,de1_de2_m,min_gap_at_d0_m,gap_lost_m,contact_from_m,safe_from_m,min_gap_at_safe_m,runs,failed_after_contact"
awk -v OFS=, -v v="$v" -v d0="$d0" -v d0r="$d0r" -v d0n="$d0n" -v de="$de" -v g0="$g0" \
    -v lo="$lo" -v hi="$hi" -v ghi="$ghi" -v n="$runs" -v f="$failed" 'BEGIN {
	printf "%s,%.4f,%s,%.4f,%s,%s,%.4f,%s,%s,%s,%d,%d\n", v, d0, d0r, d0n, de, g0, d0r - g0, lo, hi, ghi, n, f
}'
