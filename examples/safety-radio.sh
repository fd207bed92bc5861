#!/usr/bin/env bash
# Radio loss at the worst moments of a coupling's approach and of a
# decoupling (doc/safety.md): every leader message sent in [T, T + L)
# lost, L of LOSSES, at the instant the approach closes fastest (tanh
# 90 s, exp 55 s), the decoupling's release (30 s) and where its gap
# opens fastest (tanh 120 s, exp 55 s); each case also without a loss.
# Through dcsweep over seeds 1..SEEDS (the default disturbances, each
# tool's defaults), one row a case and loss (and a shape and process
# without one): the runs, how many tripped
# the fallback (seed 1's stream: the follower's brake), the smallest gap
# (coupling: before it; decoupling: from the decoupling on), the
# contacts and the largest contact speed, the impacts after a release,
# the couplings (the fallback's brake is released when messages
# return and the approach resumes), the mean coupling or decoupling time
# and comfort jerk (over the run and within 10 s of the coupling or
# decoupling), the cases that failed after a contact (rescued, counted)
# and before one (left out); then from seed 1's stream the fallback's
# cost: the follower's brake instant, the fallback's episodes and
# releases, the time a follower brake was demanded, the coupling's or
# decoupling's delay against the run without a loss (extra_s), the
# contact speed, the comfort jerk over the run and within 10 s of the
# coupling or decoupling.  With DIR: every case's row (DIR/safety-radio-rows.csv),
# the failed ones, the fallback's costs, and with gnuplot the gap over
# time in the first case (seed 1) for each loss (DIR/safety-radio.png).
# Usage: sh examples/safety-radio.sh [DIR]
#        SEEDS=5, LOSSES="0.1 0.2 0.5 1 2 5", CASES="tanh:couple:90
#        exp:couple:55 tanh:decouple:30 exp:decouple:30 tanh:decouple:120
#        exp:decouple:55"; extra trainsim options in $TRAINSIM_OPTS;
#        POST=90 s (a coupling's run past its transition);
#        JOBS=n for dcsweep -j
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@"    # sh x.sh too: pipefail
set -euo pipefail
dir=${1:-}	# before safety-common.sh sets the arguments to $TRAINSIM_OPTS
opts=${TRAINSIM_OPTS:-}
. "$(dirname "$0")/safety-common.sh"
seeds=${SEEDS:-5}
losses=${LOSSES:-0.1 0.2 0.5 1 2 5}
seen=""
cases=${CASES:-tanh:couple:90 exp:couple:55 tanh:decouple:30 exp:decouple:30 tanh:decouple:120 exp:decouple:55}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/all.csv"
: >"$tmp/failed.csv"
echo "shape,process,loss_from_s,loss_s,fallback_t_s,episodes,released,brake_s,extra_s,contact_speed_kmh,max_comfort_jerk_mps3,max_comfort_jerk_10s_mps3" >"$tmp/cost.csv"
# cost_col NAME FILE: column NAME of metrics' row in FILE (empty: none)
cost_col() {
	awk -F, -v n="$1" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == n) c = k; next }
	    c { print $c }' "$2"
}
# cost_time PROCESS FILE: the coupling's or the decoupling's time
cost_time() {
	if [ "$1" = couple ]; then cost_col coupling_time_s "$2"
	else cost_col decoupling_time_s "$2"; fi
}
for c in $cases; do
	IFS=: read -r shape proc t <<<"$c"
	wins=none	# each shape and process once without a loss
	case " $seen " in *" $shape:$proc "*) wins="" ;; esac
	seen="$seen $shape:$proc"
	lw=""
	for l in $losses; do
		lw="$lw $t:$(awk -v t="$t" -v l="$l" 'BEGIN { printf "%.6g", t + l }')"
	done
	# a coupling's run 90 s past the transition (gapref --post): a long
	# loss's resumed approach couples up to 40 s late
	post=30
	[ "$proc" != couple ] || post=${POST:-90}
	sweep_each "$tmp/all.csv" "$tmp/failed.csv" radio-loss "$wins$lw" \
	    shape="$shape" process="$proc" post="$post" seed=1.."$seeds"
	# seed 1's stream: the fallback's brake and what the loss cost
	# against the run without it
	gapref --shape "$shape" --process "$proc" --post "$post" --quiet >"$tmp/ref.csv"
	for w in none $lw; do
		lo=(--radio-loss "$w")
		[ "$w" != none ] || lo=()
		# shellcheck disable=SC2086
		trainsim --quiet $opts "${lo[@]}" "$tmp/ref.csv" >"$tmp/s.csv" 2>"$tmp/err" ||
			{ grep -v '^trainsim: \(leader\|follower\) brake\|radio' "$tmp/err" >&2 || :; }
		# the first case's gap and follower speed, for the chart
		[ -n "${first:-}" ] || awk -F, -v t="$t" '
			NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
			$1 >= t - 10 && $1 <= t + 30 && NR % 10 == 2 { print $1 "," $c["gap_m"] "," $c["follower_v_mps"] }' \
			"$tmp/s.csv" >"$tmp/first-${w//:/-}.dat"
		metrics "$tmp/s.csv" 2>/dev/null >"$tmp/m.csv" || :
		if [ "$w" = none ]; then
			t0=$(cost_time "$proc" "$tmp/m.csv")
			continue
		fi
		tb=$(sed -n 's/^trainsim: follower brake at \([0-9.]*\) s.*/\1/p' "$tmp/err")
		n=$(sed -n 's/^trainsim: radio timeout at .* fallback, episodes \([0-9]*\), released \([0-9]*\)/\1,\2/p' "$tmp/err")
		awk -F, -v OFS=, -v p="$shape,$proc,$t" -v w="$w" -v tb="$tb" -v n="${n:-0,0}" \
		    -v t0="$t0" -v t1="$(cost_time "$proc" "$tmp/m.csv")" \
		    -v jr="$(cost_col max_comfort_jerk_mps3 "$tmp/m.csv")" \
		    -v j="$(cost_col max_comfort_jerk_10s_mps3 "$tmp/m.csv")" \
		    -v cs="$(cost_col contact_speed_kmh "$tmp/m.csv")" '
			NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
			# the time a follower brake was demanded
			{ if (on) d += $1 - tp; on = $c["follower_brake"] > 0; tp = $1 }
			END {
				split(w, a, ":")
				printf "%s,%.6g,%s,%s,%s,%s,%s,%s,%s\n", p, a[2] - a[1], tb, n,
				    tb == "" ? "" : sprintf("%.4g", d),
				    t0 != "" && t1 != "" ? sprintf("%.4g", t1 - t0) : "", cs == "" ? "" : sprintf("%.3g", cs),
				    jr == "" ? "" : sprintf("%.4g", jr), j == "" ? "" : sprintf("%.4g", j)
			}' "$tmp/s.csv" >>"$tmp/cost.csv"
	done
	[ -n "${first:-}" ] || first="$shape $proc, the loss from $t s"
done
echo "shape,process,loss_from_s,loss_s,cases,min_gap_m,contacts,max_contact_speed_kmh,impacts_runs,couplings,mean_coupling_or_decoupling_s,mean_comfort_jerk_mps3,mean_comfort_jerk_10s_mps3,rescued,failed"
awk -F, '
	FNR == 1 { delete c; for (k = 1; k <= NF; k++) c[$k] = k; next }
	{
		w = $c["radio-loss"]
		if (w == "") { t = ""; l = 0 } else { split(w, a, ":"); t = a[1]; l = a[2] - a[1] }
		g = $c["shape"] "," $c["process"] "," t "," sprintf("%.6g", l)
	}
	FILENAME == failed { if ($c["rescued"] == 1) rs[g]++; else nf[g]++; if (!(g in n)) { order[++ng] = g; n[g] = 0 } next }
	{
		if (!(g in n)) order[++ng] = g
		n[g]++
		m = $c["min_gap_m"]
		if (m != "" && (!(g in mg) || m + 0 < mg[g])) mg[g] = m
		v = $c["contact_speed_kmh"]
		if (v != "") { hit[g]++; if (!(g in best) || v + 0 > best[g]) best[g] = v }
		if ($c["impacts"] + 0 > 0) imp[g]++
		tc = $c["process"] == "couple" ? $c["coupling_time_s"] : $c["decoupling_time_s"]
		if ($c["coupling_time_s"] != "") cp[g]++
		if (tc != "") { st[g] += tc; sn[g]++ }
		sj[g] += $c["max_comfort_jerk_mps3"]
		if ($c["max_comfort_jerk_10s_mps3"] != "") { sj10[g] += $c["max_comfort_jerk_10s_mps3"]; nj10[g]++ }
	}
	END {
		for (i = 1; i <= ng; i++) {
			g = order[i]
			printf "%s,%d,%s,%d,%s,%d,%d,%s,%s,%s,%d,%d\n", g, n[g],
			    mg[g] == "" ? "" : sprintf("%.4g", mg[g]), hit[g],
			    best[g] == "" ? "" : sprintf("%.4g", best[g]), imp[g], cp[g],
			    sn[g] ? sprintf("%.5g", st[g] / sn[g]) : "",
			    n[g] ? sprintf("%.4g", sj[g] / n[g]) : "",
			    nj10[g] ? sprintf("%.4g", sj10[g] / nj10[g]) : "", rs[g], nf[g]
		}
	}' failed="$tmp/failed.csv" "$tmp/all.csv" "$tmp/failed.csv" | tee "$tmp/summary.csv"
echo
cat "$tmp/cost.csv"
[ -n "$dir" ] || exit 0
mkdir -p "$dir"
cp "$tmp/all.csv" "$dir/safety-radio-rows.csv"
cp "$tmp/failed.csv" "$dir/safety-radio-failed.csv"
cp "$tmp/cost.csv" "$dir/safety-radio-cost.csv"
. "$(dirname "$0")/plot-common.sh"
no_gnuplot safety-radio.sh && exit 0
plot=""
for f in "$tmp"/first-*.dat; do
	w=${f#"$tmp"/first-}; w=${w%.dat}
	if [ "$w" = none ]; then title="no loss"
	else title=$(awk -v w="$w" 'BEGIN { split(w, a, "-"); printf "%.6g s lost", a[2] - a[1] }'); fi
	plot="$plot\"$f\" using 1:2 with lines title \"$title\", "
done
{
	png_terminal 800 500 "$dir/safety-radio.png"
	cat <<GP
set title "Radio loss, seed 1: $first (the follower's emergency fallback, then the resumed approach)"
set xlabel "time, s"
set ylabel "gap, m (to 40 m)"
set yrange [0:40]
plot ${plot%, }
GP
} | "$gp"
echo "safety-radio.sh: $dir/safety-radio.png" >&2
