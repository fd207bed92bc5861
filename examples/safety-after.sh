#!/usr/bin/env bash
# Braking right after the coupling and during a decoupling
# (doc/safety.md).  Part 1: both shapes couple at RG@CI -5 mm; the leader
# brakes (each kind of KINDS) AFTER seconds after the coupling time
# (measured on the same seed without the brake), and the coupled 12-car
# train brakes as one.  One row a case: the coupling time, the brake
# instant, the largest end coupler force before the brake (the coupling)
# and after it, the largest force of any coupler after it and which
# (1-5 the leader's, 6 the end coupler, 7-11 the follower's), whether the
# train stayed latched, the train's stop (to |v| < 0.05 m/s) after the
# brake.  Part 2: both shapes decouple (RG@DI 2 mm, the release at 30 s)
# and the leader brakes at instants while the gap opens; one row a case:
# the brake instant, the gap and opening speed at it, the follower's
# brake after it, the smallest gap from the decoupling on, the contacts
# after the release (impacts), the largest impact force and the speed of
# the first contact after the brake.  Seeds 1..SEEDS, the 2D model; a
# run that stops on a failed check is summarised up to there, its
# status in the row.
# Usage: sh examples/safety-after.sh [DIR]
#        SEEDS=3, KINDS="service emergency", AFTER="1 5",
#        TANH_OPEN="30.5 31 32 35 60 120", EXP_OPEN="30.5 31 32 35 45 55";
#        extra trainsim options in $TRAINSIM_OPTS.  With DIR the two
#        tables are also in DIR/safety-after-coupled.csv and
#        DIR/safety-after-decouple.csv.
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@"    # sh x.sh too: pipefail
set -euo pipefail
dir=${1:-}	# before safety-common.sh sets the arguments to $TRAINSIM_OPTS
opts=${TRAINSIM_OPTS:-}
. "$(dirname "$0")/safety-common.sh"
seeds=${SEEDS:-3}
kinds=${KINDS:-service emergency}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# sim REF STREAM TRAINSIM-OPTION...: rc, trainsim's status (a usage
# error ends the script; a failed check's stream is cut to its end)
# shellcheck disable=SC2086
sim() {
	trainsim --quiet $opts "${@:3}" "$1" >"$2" 2>"$tmp/err" && rc=0 || rc=$?
	[ "$rc" -ne 2 ] || { cat "$tmp/err" >&2; exit 2; }
	[ -s "$2" ] || { cat "$tmp/err" >&2; exit 1; }
	if [ "$rc" -ne 0 ]; then
		grep -v '^trainsim: \(leader\|follower\) brake\|did not couple' "$tmp/err" >&2 || :
		cut_end "$2"
	fi
}
# seconds AFTER: T + AFTER to the 0.01 s step
plus() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a + b }'; }
{
echo "shape,kind,after_s,seed,coupling_time_s,brake_t_s,max_end_coupler_force_coupling_N,max_end_coupler_force_after_N,max_coupler_force_after_N,coupler,latched,stop_s,trainsim_status"
for shape in tanh exp; do
	gapref --shape "$shape" --process couple --post 150 --quiet >"$tmp/ref.csv"
	for seed in $(seq 1 "$seeds"); do
		d=180; [ "$shape" = tanh ] || d=110
		sim "$tmp/ref.csv" "$tmp/s.csv" --rg -0.005 --seed "$seed" --duration "$d"
		tc=$(metrics "$tmp/s.csv" 2>/dev/null | field coupling_time_s)
		[ -n "$tc" ] || { echo "safety-after.sh: $shape seed $seed: no coupling in $d s" >&2; exit 1; }
		for kind in $kinds; do
			for a in ${AFTER:-1 5}; do
				tb=$(plus "$tc" "$a")
				sim "$tmp/ref.csv" "$tmp/s.csv" --rg -0.005 --seed "$seed" --full \
				    --leader-brake "$tb:$kind" --duration "$(plus "$tb" 30)"
				awk -F, -v OFS=, -v p="$shape,$kind,$a,$seed,$tc,$tb" -v tb="$tb" -v rc="$rc" '
					NR == 1 {
						for (k = 1; k <= NF; k++) {
							c[$k] = k
							if ($k ~ /^coupler[0-9]+_force_N$/) { cn[++nc] = k; nm[k] = substr($k, 8) + 0 }
						}
						next
					}
					{ f = $c["end_coupler_force_N"]; f = f < 0 ? -f : f }
					$1 < tb - 1e-9 { if (f > fb) fb = f; next }
					{
						if (f > fa) fa = f
						for (i = 1; i <= nc; i++) {
							x = $cn[i]; x = x < 0 ? -x : x
							if (x > fm) { fm = x; cm = nm[cn[i]] }
						}
						if ($c["coupled"] != 1) lat = 0
						v = $c["follower_v_mps"]
						if (ts == "" && v < 0.05 && $c["leader_v_mps"] < 0.05) ts = $1 - tb
					}
					END {
						printf "%s,%.0f,%.0f,%.0f,%d,%s,%s,%s\n", p, fb, fa, fm, cm,
						    lat == "" ? 1 : 0, ts == "" ? "" : sprintf("%.4g", ts), rc
					}' "$tmp/s.csv"
			done
		done
	done
done
} | tee "$tmp/coupled.csv"
echo
{
echo "shape,kind,brake_t_s,seed,gap_at_brake_m,opening_speed_at_brake_mps,follower_brake_after_s,min_gap_m,impacts,max_impact_force_N,first_contact_after_brake_kmh,trainsim_status"
for shape in tanh exp; do
	gapref --shape "$shape" --process decouple --quiet >"$tmp/ref.csv"
	if [ "$shape" = tanh ]; then open=${TANH_OPEN:-30.5 31 32 35 60 120}
	else open=${EXP_OPEN:-30.5 31 32 35 45 55}; fi
	for seed in $(seq 1 "$seeds"); do
		for kind in $kinds; do
			for t in $open; do
				sim "$tmp/ref.csv" "$tmp/s.csv" --seed "$seed" --leader-brake "$t:$kind" \
				    --duration "$(plus "$t" 30)"
				fb=$(sed -n 's/.*follower brake at .*, \([0-9.]*\) s after the leader.*/\1/p' "$tmp/err")
				at=$(awk -F, -v t="$t" '
					NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
					$1 >= t - 1e-9 { printf "%.6g,%.6g\n", $c["gap_m"], $c["gap_rate_mps"]; exit }' "$tmp/s.csv")
				# the first touch after the brake: the closing speed on
				# the last row with a gap
				hit=$(awk -F, -v t="$t" '
					NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
					$1 >= t - 1e-9 {
						if ($c["gap_m"] <= 0 && pg > 0) { printf "%.4g", -3.6 * pr; exit }
						pg = $c["gap_m"]; pr = $c["gap_rate_mps"]
					}' "$tmp/s.csv")
				metrics "$tmp/s.csv" 2>/dev/null | awk -F, -v OFS=, -v p="$shape,$kind,$t,$seed,$at,$fb" \
				    -v hit="$hit" -v rc="$rc" '
					NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
					{ print p, $c["min_gap_m"], $c["impacts"], $c["max_impact_force_N"], hit, rc }'
			done
		done
	done
done
} | tee "$tmp/decouple.csv"
[ -n "$dir" ] || exit 0
mkdir -p "$dir"
cp "$tmp/coupled.csv" "$dir/safety-after-coupled.csv"
cp "$tmp/decouple.csv" "$dir/safety-after-decouple.csv"
