#!/usr/bin/env bash
# Emergency braking during the approach: for both coupling shapes at
# RG@CI -5 mm (seed 1, default disturbances), the leader brakes in
# emergency at instants from the approach's start (gapref's 30 s
# pre-hold) every $STEP s up to the coupling (measured in a run without
# the brake); each run lasts to 80 s after the brake (the stop from
# 80 km/h). One CSV row a case: the gap and closing speed at the brake
# (the trainsim stream), the smallest gap, whether the faces touched,
# the contact speed and the largest end coupler force (metrics), and
# trainsim's exit status (1: the run stopped on a failed check; the row
# then summarises its stream up to there). With DIR and gnuplot,
# DIR/safety.png: the contact speed against the brake instant.
# Usage: sh examples/safety.sh [DIR]
#        SHAPES="tanh exp", STEP=10 s, BRAKES="30 40" (instead of the
#        steps); extra trainsim options in $TRAINSIM_OPTS, gapref's in
#        $GAPREF_OPTS (--max-rate-kmh 3: a slower approach)
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@"    # sh x.sh too: pipefail
set -euo pipefail
. "$(dirname "$0")/paths-common.sh"
dir=${1:-}
step=${STEP:-10}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck disable=SC2086
run() {	# run REF TRAINSIM-OPTION...: the stream
	trainsim --rg -0.005 --quiet ${TRAINSIM_OPTS:-} "${@:2}" "$1"
}
echo "shape,brake_t_s,gap_at_brake_m,closing_speed_at_brake_mps,min_gap_m,contact,contact_speed_kmh,max_end_coupler_force_N,trainsim_status"
for shape in ${SHAPES:-tanh exp}; do
	# shellcheck disable=SC2086
	gapref --shape "$shape" --process couple --post 150 --quiet ${GAPREF_OPTS:-} >"$tmp/ref.csv"
	if [ -n "${BRAKES:-}" ]; then
		brakes=$BRAKES
	else
		run "$tmp/ref.csv" >"$tmp/s.csv"	# to the reference's end
		tc=$(metrics "$tmp/s.csv" | awk -F, '
			NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
			{ print $c["coupling_time_s"] }')
		[ -n "$tc" ] || { echo "safety.sh: $shape: no coupling within the reference" >&2; exit 1; }
		brakes=$(awk -v s="$step" -v e="$tc" 'BEGIN { for (t = 30; t < e; t += s) print t }')
	fi
	for t in $brakes; do
		run "$tmp/ref.csv" --leader-brake "$t:emergency" \
		    --duration "$(awk -v t="$t" 'BEGIN { print t + 80 }')" \
		    >"$tmp/s.csv" 2>"$tmp/err" && rc=0 || rc=$?
		# a usage error ends the study; a run that fails (exit 1) is
		# summarised up to its failure, its status in the row
		[ "$rc" -ne 2 ] || { cat "$tmp/err" >&2; exit 2; }
		[ "$rc" -eq 0 ] || grep -v '^trainsim: \(leader\|follower\) brake' "$tmp/err" >&2 || :
		[ -s "$tmp/s.csv" ] || { cat "$tmp/err" >&2; exit 1; }
		if [ "$rc" -ne 0 ]; then	# the stream's planned end: its last sample
			awk -F, -v e="$(tail -n 1 "$tmp/s.csv" | cut -d, -f1)" '
				NR == 1 { for (k = 1; k <= NF; k++) if ($k == "t_end_s") c = k }
				NR > 1 && c { $c = e } { print }' OFS=, "$tmp/s.csv" >"$tmp/cut.csv"
			mv "$tmp/cut.csv" "$tmp/s.csv"
		fi
		at=$(awk -F, -v t="$t" '
			NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
			$1 >= t - 1e-9 { printf "%s,%.6g\n", $c["gap_m"], -$c["gap_rate_mps"]; exit }' "$tmp/s.csv")
		[ -n "$at" ] || at=,	# the run ended before the brake
		# metrics' warnings name the case, not the temporary stream
		metrics <"$tmp/s.csv" 2> >(sed "s/<stdin>/$shape braked at $t s/" >&2) |
		    awk -F, -v p="$shape,$t,$at" -v rc="$rc" '
			NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
			{
				v = $c["contact_speed_kmh"]
				print p "," $c["min_gap_m"] "," (v != "") "," v "," $c["max_end_coupler_force_N"] "," rc
			}'
	done
done | tee "$tmp/rows.csv"
[ -n "$dir" ] || exit 0
. "$(dirname "$0")/plot-common.sh"
no_gnuplot safety.sh && exit 0
mkdir -p "$dir"
plot=""
for shape in ${SHAPES:-tanh exp}; do
	awk -F, -v s="$shape" '$1 == s { print $2 "," ($7 == "" ? 0 : $7) }' \
	    "$tmp/rows.csv" >"$tmp/$shape.dat"
	plot="$plot\"$tmp/$shape.dat\" using 1:2 with linespoints title \"$shape\", "
done
{
	png_terminal 800 500 "$dir/safety.png"
	cat <<GP
set title "Leader emergency brake during the approach (RG at CI -5 mm, seed 1${GAPREF_OPTS:+, gapref $GAPREF_OPTS})"
set xlabel "leader's brake instant, s"
set ylabel "contact speed, km/h (0: no contact)"
plot $plot 5 with lines dashtype 2 title "coupler limit 5 km/h"
GP
} | "$gp"
echo "safety.sh: $dir/safety.png" >&2
