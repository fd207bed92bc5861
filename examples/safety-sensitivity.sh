#!/usr/bin/env bash
# How the follower's reaction time and the radio delay move the contact
# after a leader emergency brake during the approach (doc/safety.md):
# both shapes at RG@CI -5 mm, the leader braking at instants around
# where the approach closes fastest (tanh 90 s, exp 50-60 s), through
# dcsweep over seeds 1..SEEDS; the reaction time swept at the default
# delay, then the delay's mean at the default 0.4 s reaction (the radio
# timeout raised to the link's age bound, mean + 0.09 s, past 0.2 s).  One row a
# shape and setting: the cases, the contacts and those over the
# coupler's 5 km/h, the largest contact speed, the brake instant and seed
# it came from, the mean over seeds of each seed's largest, the smallest
# gap in the contact-free runs, the cases that failed after a contact
# (rescued: summarised up to the failure, counted in the cases) and
# those that failed before one (left out).  With DIR: the
# rows of every case (DIR/safety-sensitivity-rows.csv), the failed cases
# (DIR/safety-sensitivity-failed.csv) and, with gnuplot, the largest
# contact speed against the reaction time and the delay
# (DIR/safety-sensitivity.png).
# Usage: sh examples/safety-sensitivity.sh [DIR]
#        SEEDS=3, REACTIONS="0.2 0.4 0.8 1.2", DELAYS="0.045 0.1 0.125 0.2",
#        TANH_BRAKES="80 85 90 95 100", EXP_BRAKES="45 50 55 60 65",
#        DURATION=180 s (the runs' length: the last brake plus the stop);
#        extra trainsim options in $TRAINSIM_OPTS; JOBS=n for dcsweep -j
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@"    # sh x.sh too: pipefail
set -euo pipefail
dir=${1:-}	# before safety-common.sh sets the arguments to $TRAINSIM_OPTS
. "$(dirname "$0")/safety-common.sh"
seeds=${SEEDS:-3}
reactions=${REACTIONS:-0.2 0.4 0.8 1.2}
delays=${DELAYS:-0.045 0.1 0.125 0.2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/all.csv"
: >"$tmp/failed.csv"
for shape in tanh exp; do
	if [ "$shape" = tanh ]; then brakes=${TANH_BRAKES:-80 85 90 95 100}
	else brakes=${EXP_BRAKES:-45 50 55 60 65}; fi
	common="shape=$shape process=couple rg=-0.005 post=150 duration=${DURATION:-180} seed=1..$seeds"
	# shellcheck disable=SC2086
	sweep_each "$tmp/all.csv" "$tmp/failed.csv" leader-brake "$brakes" $common \
	    reaction-time="${reactions// /,}" delay-mean=0.045 radio-timeout=0.2
	for x in $delays; do
		[ "$x" != 0.045 ] || continue
		# the timeout at least the link's age bound at that delay (its
		# mean + 8 std + the 0.01 s send period), else the fallback
		# trips on a healthy link
		to=$(awk -v d="$x" 'BEGIN { t = d + 0.09; printf "%.6g", (t > 0.2 ? t : 0.2) }')
		# shellcheck disable=SC2086
		sweep_each "$tmp/all.csv" "$tmp/failed.csv" leader-brake "$brakes" $common \
		    reaction-time=0.4 delay-mean="$x" radio-timeout="$to"
	done
done
echo "shape,reaction_time_s,delay_mean_s,cases,contacts,over_5kmh,max_contact_speed_kmh,at_brake_s,at_seed,mean_seed_max_kmh,min_gap_no_contact_m,rescued,failed"
awk -F, '
	FNR == 1 { delete c; for (k = 1; k <= NF; k++) c[$k] = k; next }
	{ g = $c["shape"] "," $c["reaction-time"] "," $c["delay-mean"] }
	FILENAME == failed { if ($c["rescued"] == 1) rs[g]++; else nf[g]++; if (!(g in n)) { order[++ng] = g; n[g] = 0 } next }
	{
		if (!(g in n)) order[++ng] = g
		n[g]++
		v = $c["contact_speed_kmh"]
		if (v != "") {
			hit[g]++
			if (v > 5) over[g]++
			if (!(g in best) || v + 0 > best[g]) { best[g] = v; bt[g] = $c["leader-brake"]; bs[g] = $c["seed"] }
			s = g SUBSEP $c["seed"]
			if (!(s in sm) || v + 0 > sm[s]) sm[s] = v
		} else if (!(g in ming) || $c["min_gap_m"] + 0 < ming[g])
			ming[g] = $c["min_gap_m"]
	}
	END {
		for (i = 1; i <= ng; i++) {
			g = order[i]; t = 0; m = 0
			for (s in sm) { split(s, p, SUBSEP); if (p[1] == g) { t += sm[s]; m++ } }
			printf "%s,%d,%d,%d,%s,%s,%s,%s,%s,%d,%d\n", g, n[g], hit[g], over[g],
			    best[g] == "" ? "" : sprintf("%.4g", best[g]), bt[g], bs[g],
			    m ? sprintf("%.4g", t / m) : "", ming[g] == "" ? "" : sprintf("%.4g", ming[g]), rs[g], nf[g]
		}
	}' failed="$tmp/failed.csv" "$tmp/all.csv" "$tmp/failed.csv" | tee "$tmp/summary.csv"
[ -n "$dir" ] || exit 0
mkdir -p "$dir"
cp "$tmp/all.csv" "$dir/safety-sensitivity-rows.csv"
cp "$tmp/failed.csv" "$dir/safety-sensitivity-failed.csv"
. "$(dirname "$0")/plot-common.sh"
no_gnuplot safety-sensitivity.sh && exit 0
for shape in tanh exp; do
	awk -F, -v s="$shape" '$1 == s && $3 == 0.045 { print $2 "," ($7 == "" ? 0 : $7) }' \
	    "$tmp/summary.csv" >"$tmp/$shape-r.dat"
	awk -F, -v s="$shape" '$1 == s && $2 == 0.4 { print $3 "," ($7 == "" ? 0 : $7) }' \
	    "$tmp/summary.csv" >"$tmp/$shape-d.dat"
done
{
	png_terminal 1000 450 "$dir/safety-sensitivity.png"
	cat <<GP
set multiplot layout 1,2 title "Largest contact speed after a leader emergency brake near the approach's fastest closing ($seeds seeds)"
set ylabel "largest contact speed, km/h"
set yrange [0:*]
set key bottom right
set xlabel "follower's reaction time, s (delay 0.045 s)"
plot "$tmp/tanh-r.dat" using 1:2 with linespoints title "tanh", \
     "$tmp/exp-r.dat" using 1:2 with linespoints title "exp", \
     5 with lines dashtype 2 title "coupler limit 5 km/h"
set xlabel "radio delay's mean, s (reaction 0.4 s)"
plot "$tmp/tanh-d.dat" using 1:2 with linespoints title "tanh", \
     "$tmp/exp-d.dat" using 1:2 with linespoints title "exp", \
     5 with lines dashtype 2 title "coupler limit 5 km/h"
unset multiplot
GP
} | "$gp"
echo "safety-sensitivity.sh: $dir/safety-sensitivity.png" >&2
