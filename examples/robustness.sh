#!/usr/bin/env bash
# The robustness study of doc/robustness.md: how likely the follower is to
# touch the leader again after a decoupling release, against RG@DI, the
# inter-train sensor's error and the track; how long a coupling takes,
# how fast the faces meet and how often it does not couple, against
# RG@CI; the comfort jerk of both; the offsets to recommend.  Every
# number of the doc comes from this script's output.
#
# Usage: sh examples/robustness.sh [OUT [PART...]]
#   OUT   directory for the cases, the rows, the summaries and the charts
#         (default robustness-out).  A part already done there is not run
#         again, and one interrupted is resumed (dcsweep -r OUT/PART.d),
#         so the same command continues a study and, once every part is
#         done, only prints the tables and draws the charts.
#   PART  rgdi sensor rgci track track-far rgdi-more sensor-more
#         rgci-more rgci-sensor rgci-sensor-more check comfort cruise
#         (default: all, in that order: the most wanted first, so a
#         study cut short has those)
# Output: the tables (markdown) on standard output, the charts as
# OUT/robustness-*.png (CHARTS=dir puts them there instead), each part's
# cost in OUT/PART-cost.txt.
# Environment: JOBS (dcsweep -j, default 2), NICE (niceness, default 19);
#   seeds a point: SEEDS sets them all (SEEDS=2 is a smoke test of a few
#   minutes), or RGDI_SEEDS (100), SENSOR_SEEDS, TRACK_SEEDS, RGCI_SEEDS
#   (50 each), MORE_SEEDS (400, the *-more parts), CHECK_SEEDS and
#   COMFORT_SEEDS (20 each);
#   the offsets in m (dcsweep grid lists): RGDI_GRID (0-8 mm in 1 mm
#   steps, 10, 15, 20 mm), SENSOR_GRID (0:0.001:0.004), TRACK_GRID
#   (0:0.001:0.005), RGCI_GRID (0, -1, -2, -5, -10, -15, -20 mm);
#   SENSORS (0,0.005,0.0125), TRACK_CLASSES (5); COMFORT_HZ, the comfort
#   jerk's cutoffs the comfort and cruise parts compare (0.5,1,2);
#   COMFORT_LIMIT, the bound on the 10 s comfort jerk of the windows
#   (0.9 m/s^3, the article's comfort limit).
#
# Parts (the default disturbances unless said; seeds 1..N):
#   rgdi         decoupling, tanh and exp, RG@DI 0..8 mm in 1 mm steps,
#                10, 15 and 20 mm
#   rgci         coupling, tanh and exp, RG@CI 0 to -20 mm
#   sensor       exp decoupling, RG@DI 0..4 mm, inter-train sensor std 0,
#                5, 12.5 mm (25 mm, the default, is rgdi's)
#   track        exp decoupling, RG@DI 0..5 mm: a smooth track and FRA
#                class 5 (class 6, the default, is rgdi's)
#   rgci-sensor  exp coupling as rgci, sensor std 0, 5, 12.5 mm
#   track-far    for a track whose last offset still failed, the next
#                three (+1, +2, +3 mm), track's seeds
#   X-more       MORE_SEEDS further seeds (N+1..N+MORE_SEEDS) at the one
#                offset of each group of part X from which on none of
#                X's runs failed: a claim "P <= 1 %" by the upper end of
#                the Wilson interval needs at least 381 clean runs
#   check        the run lengths: CHECK_SEEDS seeds (1001..) at RG@DI 0,
#                2, 4 mm run to the study's length and to a longer one on
#                the same track
#   comfort      decoupling, tanh and exp, RG@DI 0, 4, 8 mm, the comfort
#                jerk at each COMFORT_HZ: one run without noise
#                (--no-noise, seed 1) and COMFORT_SEEDS seeds with the
#                default disturbances
#   cruise       the ride vibration alone: trainsim --train coupled, 60 s
#                at 80 km/h, the default disturbances, COMFORT_SEEDS
#                seeds, metrics' whole-run comfort jerk at each COMFORT_HZ
#                (a loop, not dcsweep: no reference)
# A failure is a decoupling run with impacts > 0 (metrics: a contact
# after the faces were 1 mm apart or 0.5 s after the release), or a
# coupling run without a coupling_time_s (not coupled within 10 s of the
# reference's end, gapref --post 10).
#
# Run lengths: the release is at 30 s (the reference's 30 s hold); a
# decoupling runs to 60 s (exp: the reference has opened 3.4 m by then)
# or 90 s (tanh, whose opening is slow: 0.35 mm at 50 s, 48 mm at 80 s).
# A seed is one rail whatever the run's length (doc/model.md section 5),
# so a longer run starts as the shorter one: the check compares 60 s
# with 110 s (exp) and 90 s with 117 s (tanh).
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@"    # sh x.sh too: pipefail
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
PATH="${DYNCOUPLE_BIN:-$top/bin}:$PATH"
out=${1:-robustness-out}
[ $# -gt 0 ] && shift
allparts="rgdi sensor rgci track track-far rgdi-more sensor-more rgci-more rgci-sensor rgci-sensor-more check comfort cruise"
parts=${*:-$allparts}
jobs=${JOBS:-2}
nice=${NICE:-19}
charts=${CHARTS:-$out}
mkdir -p "$out" "$charts"
n_rgdi=${SEEDS:-${RGDI_SEEDS:-100}}
n_sensor=${SEEDS:-${SENSOR_SEEDS:-50}}
n_track=${SEEDS:-${TRACK_SEEDS:-50}}
n_rgci=${SEEDS:-${RGCI_SEEDS:-50}}
n_more=${SEEDS:-${MORE_SEEDS:-400}}
n_check=${SEEDS:-${CHECK_SEEDS:-20}}
n_comfort=${SEEDS:-${COMFORT_SEEDS:-20}}
comfort_hz=${COMFORT_HZ:-0.5,1,2}
comfort_limit=${COMFORT_LIMIT:-0.9}
rgdi_grid=${RGDI_GRID:-0,0.001,0.002,0.003,0.004,0.005,0.006,0.007,0.008,0.01,0.015,0.02}
sensor_grid=${SENSOR_GRID:-0:0.001:0.004}
track_grid=${TRACK_GRID:-0:0.001:0.005}
rgci_grid=${RGCI_GRID:-0,-0.001,-0.002,-0.005,-0.01,-0.015,-0.02}
sensors=${SENSORS:-0,0.005,0.0125}
classes=$(echo "${TRACK_CLASSES:-5}" | sed 's/\([0-9]\)/irregularity.fra_class=\1/g')

# body ARGS...: a cases CSV without its header (for concatenating).
body() { dcsweep grid "$@" | tail -n +2; }

cases_rgdi() {
	echo "shape,process,duration,rg,seed"
	body shape=tanh process=decouple duration=90 rg="$rgdi_grid" seed=1.."$n_rgdi"
	body shape=exp process=decouple duration=60 rg="$rgdi_grid" seed=1.."$n_rgdi"
}
cases_sensor() {
	dcsweep grid shape=exp process=decouple duration=60 its-std="$sensors" \
	    rg="$sensor_grid" seed=1.."$n_sensor"
}
cases_track() {
	echo "shape,process,duration,no-irregularity,set,rg,seed"
	body shape=exp process=decouple duration=60 no-irregularity=1 set= \
	    rg="$track_grid" seed=1.."$n_track"
	body shape=exp process=decouple duration=60 no-irregularity=0 \
	    set="$classes" rg="$track_grid" seed=1.."$n_track"
}
cases_rgci() {
	dcsweep grid shape=tanh,exp process=couple post=10 rg="$rgci_grid" seed=1.."$n_rgci"
}
cases_rgci_sensor() {
	dcsweep grid shape=exp process=couple post=10 its-std="$sensors" \
	    rg="$rgci_grid" seed=1.."$n_rgci"
}
cases_check() {
	last=$((1000 + n_check))
	echo "shape,process,duration,rg,seed"
	body shape=exp process=decouple duration=60,110 rg=0,0.002,0.004 seed=1001.."$last"
	body shape=tanh process=decouple duration=90,117 rg=0,0.002,0.004 seed=1001.."$last"
}
cases_comfort() {
	echo "shape,process,duration,no-noise,comfort-hz,rg,seed"
	for sd in tanh:90 exp:60; do
		body shape="${sd%:*}" process=decouple duration="${sd#*:}" no-noise=1 \
		    comfort-hz="$comfort_hz" rg=0,0.004,0.008 seed=1
		body shape="${sd%:*}" process=decouple duration="${sd#*:}" no-noise=0 \
		    comfort-hz="$comfort_hz" rg=0,0.004,0.008 seed=1.."$n_comfort"
	done
}
# cruise: the latched trains alone, one metrics row a seed and cutoff
# (comfort-hz and seed first, so that dcsweep summary groups them).
run_cruise() {
	tmp=$out/cruise.d
	mkdir -p "$tmp"
	first=1
	for s in $(seq 1 "$n_comfort"); do
		[ -s "$tmp/$s.csv" ] || nice -n "$nice" trainsim --train coupled --duration 60 \
		    --seed "$s" --quiet >"$tmp/$s.tmp" && mv "$tmp/$s.tmp" "$tmp/$s.csv"
		for h in $(echo "$comfort_hz" | tr , ' '); do
			metrics --comfort-hz "$h" "$tmp/$s.csv" |
			    awk -v h="$h" -v s="$s" -v f="$first" \
				'NR == 1 { if (f == 1) print "comfort-hz,seed," $0; next } { print h "," s "," $0 }'
			first=0
		done
	done
}
# X-more: MORE_SEEDS further seeds at the first offset of each group
# (the grid runs from the risky end to the safe one) from which on
# none of part X's runs failed; nothing for a group without one.
# track-far: the next three offsets of each group whose last offset
# still failed (1 mm steps), the same seeds.
cases_far() {
	head -n 1 "$out/$1-cases.csv"
	awk -F, -v n="$2" '
		NR == 1 { for (k = 1; k <= NF; k++) { if (($k == "runs" || $k == "d0_m") && !nc) nc = k - 1
			if ($k ~ /_gt0$/ && !f) f = k; if ($k == "rg") r = k }; next }
		{ key = ""; for (k = 1; k <= nc; k++) if (k != r) key = key "," $k
		  if (!(key in last)) order[++m] = key; last[key] = $0; bad[key] = $f > 0 }
		END { for (i = 1; i <= m; i++) { if (!bad[order[i]]) continue
			split(last[order[i]], v, ",")
			for (j = 1; j <= 3; j++) { s = ""
				for (k = 1; k <= nc; k++) s = s (k == r ? sprintf("%.6g", v[k] + j * 0.001) : v[k]) ","
				for (seed = 1; seed <= n; seed++) print s seed } } }' \
	    "$out/$1-base-summary.csv"
}
cases_more() {
	base=$1 first=$2
	head -n 1 "$out/$base-cases.csv"
	awk -F, -v first="$first" -v n="$n_more" '
		NR == 1 { for (k = 1; k <= NF; k++) { if (($k == "runs" || $k == "d0_m") && !nc) nc = k - 1
			if ($k ~ /_gt0$/ && !f) f = k; if ($k == "rg") r = k }; next }
		{ key = ""; for (k = 1; k <= nc; k++) if (k != r) key = key "," $k
		  if (!(key in cand)) order[++m] = key
		  if ($f > 0) cand[key] = ""; else if (cand[key] == "") cand[key] = NR
		  line[NR] = $0 }
		END { for (i = 1; i <= m; i++) { j = cand[order[i]]; if (j == "") continue
			split(line[j], v, ","); s = ""; for (k = 1; k <= nc; k++) s = s v[k] ","
			for (seed = first; seed < first + n; seed++) print s seed } }' \
	    "$out/$base-base-summary.csv"
}

# rows PART [base]: the rows of the part and of its -more and -far parts
# (if run; not with base), with
# derived columns: a decoupling's contact_force_N (the larger of its
# largest impact and release-contact force, 0 without a contact) and
# force_gt_1kN (1 above 1 kN, else 0); a coupling's not_coupled (1 when
# it has no coupling_time_s).
rows() {
	{ cat "$out/$1.csv"
	  for x in more far; do
		[ "${2:-}" != base ] && [ -s "$out/$1-$x.csv" ] && tail -n +2 "$out/$1-$x.csv"
	  done
	  true; } |
	    awk -F, 'BEGIN { OFS = "," }
		NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k
			dec = ("max_impact_force_N" in c) && !("post" in c)
			print $0, dec ? "contact_force_N,force_gt_1kN" : "not_coupled"; next }
		dec { f = $c["max_impact_force_N"] + 0; g = $c["max_release_contact_force_N"] + 0
		      if (g > f) f = g; print $0, f, (f > 1000 ? 1 : 0); next }
		{ print $0, ($c["coupling_time_s"] == "" ? 1 : 0) }'
}

# summarise PART ROWS OUT: dcsweep summary of ROWS into OUT, with the
# Wilson intervals of every failure and event share the tables need.
summarise() {
	case "$1" in
	rgci*)
		dcsweep summary -p not_coupled \
		    -c coupling_time_s,contact_speed_kmh,max_end_coupler_force_10s_N,max_end_coupler_force_N,max_comfort_jerk_10s_mps3,max_jerk_10s_mps3,not_coupled \
		    "$2" >"$3" ;;
	*)
		dcsweep summary -c impacts,max_impact_force_N,release_contacts,max_release_contact_force_N,contact_force_N,decoupling_time_s,max_comfort_jerk_10s_mps3 \
		    "$2" >"$3.a"
		dcsweep summary -p release_contacts -c release_contacts "$2" | cols_of - release_contacts_gt0 \
		    release_contacts_p release_contacts_p_lo95 release_contacts_p_hi95 >"$3.b"
		dcsweep summary -p force_gt_1kN -c force_gt_1kN "$2" | cols_of - force_gt_1kN_gt0 \
		    force_gt_1kN_p force_gt_1kN_p_lo95 force_gt_1kN_p_hi95 >"$3.c"
		paste -d, "$3.a" "$3.b" "$3.c" >"$3"
		rm -f "$3.a" "$3.b" "$3.c" ;;
	esac
}

# cols_of FILE NAME...: the named columns of a CSV (plain fields).
cols_of() {
	f=$1
	shift
	awk -F, -v want="$*" 'NR == 1 { n = split(want, w, " ")
		for (i = 1; i <= n; i++) for (k = 1; k <= NF; k++) if ($k == w[i]) c[i] = k
		for (i = 1; i <= n; i++) if (!c[i]) { print "no column " w[i] > "/dev/stderr"; exit 1 } }
		{ s = ""; for (i = 1; i <= n; i++) s = s (i > 1 ? "," : "") $c[i]; print s }' "$f"
}

# cost PART: the part's cases, wall and CPU from its GNU time lines.
cost() {
	awk -v p="$1" -v n="$(($(wc -l <"$out/$1-cases.csv") - 1))" \
	    '$1 ~ /^[0-9.]+$/ { w += $1; c += $2 + $3; r++ }
	    END { printf "%s: %d cases, wall %.0f s, cpu %.0f s (%.3f s a case), %d run(s)\n",
		p, n, w, c, c / n, r }' "$out/$1-time.txt"
}

for p in $parts; do
	case "$p" in
	rgdi|sensor|track|rgci|rgci-sensor|check|comfort) gen="cases_$(echo "$p" | tr - _)" ;;
	cruise) gen="" ;;
	track-far) gen="cases_far track $n_track" ;;
	rgdi-more) gen="cases_more rgdi $((n_rgdi + 1))" ;;
	sensor-more) gen="cases_more sensor $((n_sensor + 1))" ;;
	rgci-more|rgci-sensor-more) gen="cases_more ${p%-more} $((n_rgci + 1))" ;;
	*) echo "robustness.sh: unknown part '$p'" >&2; exit 2 ;;
	esac
	case "$p" in
	*-more|*-far) [ -s "$out/${p%-*}-base-summary.csv" ] ||
		{ echo "robustness.sh: $p: part ${p%-*} not done" >&2; continue; } ;;
	esac
	if [ -s "$out/$p.csv" ]; then
		echo "robustness.sh: $p: done before ($out/$p.csv)" >&2
	elif [ "$p" = cruise ]; then
		echo "robustness.sh: cruise: $n_comfort seeds, $(date -u +%H:%M:%S) UTC" >&2
		{ echo seed; seq 1 "$n_comfort"; } >"$out/cruise-cases.csv"
		/usr/bin/time -a -f '%e %U %S' -o "$out/cruise-time.txt" bash -c \
		    "$(declare -f run_cruise); out='$out' n_comfort=$n_comfort comfort_hz='$comfort_hz' nice=$nice run_cruise" \
		    >"$out/cruise.csv.tmp"
		mv "$out/cruise.csv.tmp" "$out/cruise.csv"
		cost "$p" >"$out/$p-cost.txt"
		cat "$out/$p-cost.txt" >&2
	else
		[ -s "$out/$p-cases.csv" ] || $gen >"$out/$p-cases.csv"
		if [ "$(wc -l <"$out/$p-cases.csv")" -gt 1 ]; then
			echo "robustness.sh: $p: $(($(wc -l <"$out/$p-cases.csv") - 1)) cases, $(date -u +%H:%M:%S) UTC" >&2
			# GNU time: wall, and the CPU of dcsweep and every process it
			# waited for (parallel and the cases), one line a (resumed) run.
			/usr/bin/time -a -f '%e %U %S' -o "$out/$p-time.txt" \
			    nice -n "$nice" dcsweep -j "$jobs" -r "$out/$p.d" "$out/$p-cases.csv" \
			    >"$out/$p.csv.tmp"
			mv "$out/$p.csv.tmp" "$out/$p.csv"
			cost "$p" >"$out/$p-cost.txt"
		else
			head -n 1 "$out/$p-cases.csv" >"$out/$p.csv"
			echo "$p: 0 cases" >"$out/$p-cost.txt"
		fi
		cat "$out/$p-cost.txt" >&2
	fi
	case "$p" in
	check|comfort|cruise|*-more|*-far) ;;
	*) # the base summary (this part's own rows) chooses the -more points
	   rows "$p" base >"$out/$p-base-rows.csv.tmp"
	   summarise "$p" "$out/$p-base-rows.csv.tmp" "$out/$p-base-summary.csv"
	   rm -f "$out/$p-base-rows.csv.tmp" ;;
	esac
done

# Every part's summary, with its -more rows where they ran.
for p in rgdi sensor track rgci rgci-sensor; do
	[ -s "$out/$p.csv" ] || continue
	rows "$p" >"$out/$p-rows.csv"
	summarise "$p" "$out/$p-rows.csv" "$out/$p-summary.csv"
done
[ -s "$out/comfort.csv" ] && dcsweep summary -c max_comfort_jerk_10s_mps3,max_comfort_jerk_mps3 \
    "$out/comfort.csv" >"$out/comfort-summary.csv"
[ -s "$out/cruise.csv" ] && dcsweep summary -c max_comfort_jerk_mps3 -p max_comfort_jerk_mps3 \
    "$out/cruise.csv" >"$out/cruise-summary.csv"

# ---- tables (markdown) ----

# table PART NAME... : the summary's named columns, one row each,
# through the awk program FMT (fields $1.. in the order named).
table() {
	f=$out/$1-summary.csv fmt=$2
	shift 2
	cols_of "$f" "$@" | tail -n +2 | awk -F, "$fmt"
}
# A probability with its interval: "k/n = p (lo-hi)".
pfmt='function pr(k, n, p, lo, hi) { return sprintf("%d/%d = %.3f (%.3f-%.3f)", k, n, p, lo, hi) }'
mm='function mm(x) { return sprintf("%g", x * 1000) }'

if [ -s "$out/rgdi-summary.csv" ]; then
	echo "### P(impact after the release) against RG@DI, default disturbances"
	echo
	echo "| shape | RG@DI mm | P(impact): k/n = p (95 % Wilson) | P(release contact) | P(F > 1 kN) | F p95 (N) | largest F (N) | comfort jerk 10 s p50 / p95 / max (m/s^3) |"
	echo "|---|---|---|---|---|---|---|---|"
	table rgdi "$pfmt $mm"'{ printf "| %s | %s | %s | %.3f (%.3f-%.3f) | %.3f (%.3f-%.3f) | %.0f | %.0f | %.3f / %.3f / %.3f |\n",
	    $1, mm($2), pr($4, $3, $5, $6, $7), $8, $9, $10, $11, $12, $13, $14, $15, $16, $17, $18 }' \
	    shape rg runs impacts_gt0 impacts_p impacts_p_lo95 impacts_p_hi95 \
	    release_contacts_p release_contacts_p_lo95 release_contacts_p_hi95 \
	    force_gt_1kN_p force_gt_1kN_p_lo95 force_gt_1kN_p_hi95 contact_force_N_p95 contact_force_N_max \
	    max_comfort_jerk_10s_mps3_p50 max_comfort_jerk_10s_mps3_p95 max_comfort_jerk_10s_mps3_max
	echo
fi
if [ -s "$out/sensor-summary.csv" ]; then
	echo "### exp: P(impact) against RG@DI for each inter-train sensor std (25 mm: the rgdi table)"
	echo
	echo "| sensor std mm | RG@DI mm | P(impact): k/n = p (95 % Wilson) | P(F > 1 kN) | largest F (N) |"
	echo "|---|---|---|---|---|"
	table sensor "$pfmt $mm"'{ printf "| %s | %s | %s | %.3f | %.0f |\n", mm($1), mm($2),
	    pr($4, $3, $5, $6, $7), $8, $9 }' \
	    its-std rg runs impacts_gt0 impacts_p impacts_p_lo95 impacts_p_hi95 force_gt_1kN_p contact_force_N_max
	echo
fi
if [ -s "$out/track-summary.csv" ]; then
	echo "### exp: P(impact) against RG@DI on a smooth track and a rougher FRA class (class 6: the rgdi table)"
	echo
	echo "| track | RG@DI mm | P(impact): k/n = p (95 % Wilson) | P(F > 1 kN) | largest F (N) |"
	echo "|---|---|---|---|---|"
	table track "$pfmt $mm"'{ t = $1 == 1 ? "smooth" : "FRA class " substr($2, length($2));
	    printf "| %s | %s | %s | %.3f | %.0f |\n", t, mm($3), pr($5, $4, $6, $7, $8), $9, $10 }' \
	    no-irregularity set rg runs impacts_gt0 impacts_p impacts_p_lo95 impacts_p_hi95 force_gt_1kN_p contact_force_N_max
	echo
fi
for p in rgci rgci-sensor; do
	[ -s "$out/$p-summary.csv" ] || continue
	if [ "$p" = rgci ]; then
		echo "### Coupling against RG@CI, default disturbances"
		g=shape
	else
		echo "### exp coupling against RG@CI for each inter-train sensor std (25 mm: the table above)"
		g=its-std
	fi
	echo
	echo "| $([ "$g" = shape ] && echo shape || echo "sensor std mm") | RG@CI mm | P(not coupled 10 s after the reference): k/n = p (95 % Wilson) | time p50 / p95 of the coupled (s) | contact speed p50 / p95 / max (km/h) | coupler force 10 s p95 / max (kN) | comfort jerk 10 s p95 / max (m/s^3) |"
	echo "|---|---|---|---|---|---|---|"
	table "$p" "$pfmt $mm"'{ g = $1 ~ /^[0-9.]+$/ ? mm($1) : $1
	    printf "| %s | %s | %s | %.2f / %.2f | %.3f / %.3f / %.3f | %.2f / %.2f | %.3f / %.3f |\n", g, mm($2),
	    pr($4, $3, $5, $6, $7), $8, $9, $10, $11, $12, $13 / 1000, $14 / 1000, $15, $16 }' \
	    "$g" rg runs not_coupled_gt0 not_coupled_p not_coupled_p_lo95 not_coupled_p_hi95 \
	    coupling_time_s_p50 coupling_time_s_p95 contact_speed_kmh_p50 contact_speed_kmh_p95 \
	    contact_speed_kmh_max max_end_coupler_force_10s_N_p95 max_end_coupler_force_10s_N_max \
	    max_comfort_jerk_10s_mps3_p95 max_comfort_jerk_10s_mps3_max
	echo
done

# The recommendation of a group: the first offset in grid order (risky
# to safe) whose upper Wilson end is <= the bound, provided no later
# offset's share of failures is above the bound (the share falls with
# the offset, so a bound shown at one offset holds beyond it).
# recommend FILE GROUP-COLUMN PROB PREFIX [m]: a table row a group,
# "| PREFIX group | at 5 % | at 1 % |" (m: the group is in m, print mm).
recommend() {
	cols_of "$1" "$2" rg runs "$3_gt0" "$3_p_hi95" | tail -n +2 | awk -F, -v pre="$4" -v unit="${5:-}" '
		{ if (!($1 in seen)) { seen[$1] = 1; order[++m] = $1 }
		  n[$1]++; i = n[$1]; rg[$1, i] = $2; runs[$1, i] = $3; k[$1, i] = $4; hi[$1, i] = $5 }
		function rec(g, b,   i, i2, j, ok, best, bi) {
			j = 0
			for (i = 1; i <= n[g] && !j; i++) if (hi[g, i] <= b) {
				ok = 1
				for (i2 = i + 1; i2 <= n[g]; i2++) if (k[g, i2] > b * runs[g, i2]) ok = 0
				if (ok) j = i
			}
			if (j) return sprintf("**%g mm** (%d/%d, upper end %.3f)", rg[g, j] * 1000, k[g, j], runs[g, j], hi[g, j])
			best = 2
			for (i = 1; i <= n[g]; i++) if (hi[g, i] < best) { best = hi[g, i]; bi = i }
			return sprintf("not shown (lowest upper end %.3f: %d/%d at %g mm)", best, k[g, bi], runs[g, bi], rg[g, bi] * 1000)
		}
		END { for (i = 1; i <= m; i++) { g = order[i]
			name = unit == "m" ? (g * 1000) " mm" : (g == "" ? "smooth" : g)
			sub(/irregularity\.fra_class=/, "FRA class ", name)
			printf "| %s %s | %s | %s |\n", pre, name, rec(g, 0.05), rec(g, 0.01) } }'
}
if [ -s "$out/rgdi-summary.csv" ]; then
	echo "### Recommended offsets (the upper end of the 95 % Wilson interval at and beyond them)"
	echo
	echo "| case | P(impact) <= 5 % | P(impact) <= 1 % |"
	echo "|---|---|---|"
	recommend "$out/rgdi-summary.csv" shape impacts "RG@DI, sensor 25 mm,"
	[ -s "$out/sensor-summary.csv" ] &&
	    recommend "$out/sensor-summary.csv" its-std impacts "RG@DI, exp, sensor" m
	[ -s "$out/track-summary.csv" ] &&
	    recommend "$out/track-summary.csv" set impacts "RG@DI, exp, track:"
	echo
fi
if [ -s "$out/rgci-summary.csv" ]; then
	echo "| case | P(not coupled) <= 5 % | P(not coupled) <= 1 % |"
	echo "|---|---|---|"
	recommend "$out/rgci-summary.csv" shape not_coupled "RG@CI, sensor 25 mm,"
	[ -s "$out/rgci-sensor-summary.csv" ] &&
	    recommend "$out/rgci-sensor-summary.csv" its-std not_coupled "RG@CI, exp, sensor" m
	echo
fi
if [ -s "$out/comfort-summary.csv" ]; then
	echo "### The comfort jerk's cutoff: 10 s comfort jerk of a decoupling (m/s^3) against RG@DI, and the cruise alone"
	echo
	echo "| shape | disturbances | cutoff Hz | RG@DI 0 mm | 4 mm | 8 mm | cruise alone, 60 s |"
	echo "|---|---|---|---|---|---|---|"
	{ [ -s "$out/cruise-summary.csv" ] && cols_of "$out/cruise-summary.csv" comfort-hz \
	    max_comfort_jerk_mps3_p50 max_comfort_jerk_mps3_max | tail -n +2 | sed 's/^/cruise,/'
	  cols_of "$out/comfort-summary.csv" shape no-noise comfort-hz rg runs \
	    max_comfort_jerk_10s_mps3_p50 max_comfort_jerk_10s_mps3_max | tail -n +2; } |
	    awk -F, '$1 == "cruise" { cr[$2 + 0] = sprintf("%.3f (%.3f)", $3, $4); next }
		{ k = $1 "," $2 "," $3; if (!(k in seen)) { seen[k] = 1; order[++m] = k }
		  v[k, $4 + 0] = $5 == 1 ? sprintf("%.3f", $6) : sprintf("%.3f (%.3f)", $6, $7) }
		END { for (i = 1; i <= m; i++) { split(order[i], f, ",")
			printf "| %s | %s | %s | %s | %s | %s | %s |\n", f[1],
			    f[2] == 1 ? "none (--no-noise)" : "default, p50 (max)", f[3],
			    v[order[i], 0], v[order[i], 0.004], v[order[i], 0.008],
			    f[2] == 1 ? "" : ((f[3] + 0) in cr ? cr[f[3] + 0] : "") } }'
	echo
fi
# windows FILE PROB [COLUMNS]: a row a shape, the window of offsets where
# every bound holds: from the recommendation's offset (recommend, at 5 %
# and at 1 %) on, as long as the largest 10 s comfort jerk of the runs is
# <= COMFORT_LIMIT and (COLUMNS: the largest contact speed and force)
# below 5 km/h and 10 kN.
windows() {
	cols_of "$1" shape rg runs "$2_gt0" "$2_p_hi95" max_comfort_jerk_10s_mps3_max ${3:-} | tail -n +2 |
	    awk -F, -v lim="$comfort_limit" '
		{ if (!($1 in seen)) { seen[$1] = 1; order[++m] = $1 }
		  i = ++n[$1]; rg[$1, i] = $2 * 1000; runs[$1, i] = $3; k[$1, i] = $4; hi[$1, i] = $5
		  ok[$1, i] = $6 <= lim && (NF < 7 || ($7 < 5 && $8 < 10000))
		  if ($6 > jmax[$1] + 0) jmax[$1] = $6 }
		function win(g, b,   i, i2, j, e) {
			j = 0
			for (i = 1; i <= n[g] && !j; i++) if (hi[g, i] <= b) {
				j = i
				for (i2 = i + 1; i2 <= n[g]; i2++) if (k[g, i2] > b * runs[g, i2]) j = 0
			}
			if (!j || !ok[g, j]) return "none of the grid"
			for (e = j; e < n[g] && ok[g, e + 1]; e++) ;
			return sprintf("%g to %g mm%s", rg[g, j], rg[g, e], e == n[g] ? " (the end of the grid)" : "")
		}
		END { for (i = 1; i <= m; i++) { g = order[i]
			printf "| %s | %s | %s | %.3f |\n", g, win(g, 0.05), win(g, 0.01), jmax[g] } }'
}
if [ -s "$out/rgdi-summary.csv" ]; then
	echo "### The acceptable RG@DI: P(impact) by the upper Wilson end, and the 10 s comfort jerk of every run <= $comfort_limit m/s^3"
	echo
	echo "| shape | window, P(impact) <= 5 % | window, P(impact) <= 1 % | largest comfort jerk of the part (m/s^3) |"
	echo "|---|---|---|---|"
	windows "$out/rgdi-summary.csv" impacts
	echo
fi
if [ -s "$out/rgci-summary.csv" ]; then
	echo "### The acceptable RG@CI: P(not coupled) by the upper Wilson end, every run's contact speed < 5 km/h, coupler force within 10 s < 10 kN and 10 s comfort jerk <= $comfort_limit m/s^3"
	echo
	echo "| shape | window, P(not coupled) <= 5 % | window, P(not coupled) <= 1 % | largest comfort jerk of the part (m/s^3) |"
	echo "|---|---|---|---|"
	windows "$out/rgci-summary.csv" not_coupled "contact_speed_kmh_max max_end_coupler_force_10s_N_max"
	echo
fi
if [ -s "$out/rgdi-summary.csv" ]; then
	echo "### Probit fits P(impact) = Q((RG@DI - mu)/sigma) (examples/probit-fit.sh, 95 % profile-likelihood intervals)"
	echo
	echo "| group | points | runs | mu mm (95 %) | sigma mm (95 %) | mu + 3.09 sigma mm |"
	echo "|---|---|---|---|---|---|"
	{ sh "$top/examples/probit-fit.sh" "$out/rgdi-summary.csv" | tail -n +2 | sed 's/$/,sensor 25 mm/'
	  [ -s "$out/sensor-summary.csv" ] && BY=its-std sh "$top/examples/probit-fit.sh" "$out/sensor-summary.csv" | tail -n +2
	  [ -s "$out/track-summary.csv" ] && BY=no-irregularity,set sh "$top/examples/probit-fit.sh" "$out/track-summary.csv" | tail -n +2
	  true; } |
	    awk -F, '{ b = $12; sub(/its-std=/, "sensor ", b); if (b ~ /^sensor [0-9.]+$/) b = "sensor " substr(b, 8) * 1000 " mm"
		sub(/no-irregularity=1 set=.*/, "smooth track", b); sub(/no-irregularity=0 set=irregularity.fra_class=/, "FRA class ", b)
		printf "| %s, %s | %d | %d | %.2f (%.2f-%.2f) | %.2f (%.2f-%.2f) | %.1f |\n", $1, b, $3, $4, $5, $6, $7, $8, $9, $10, $5 + 3.09 * $8 }'
	echo
fi
if [ -s "$out/check.csv" ]; then
	echo "### Run-length check"
	echo
	awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
		{ key = $c["shape"] "," $c["rg"] "," $c["seed"]
		  v = $c["impacts"] "/" $c["release_contacts"] "/" $c["max_impact_force_N"]
		  if ($c["duration"] == 60 || $c["duration"] == 90) s[key] = v; else l[key] = v }
		END { for (k in s) { n++; if (s[k] == l[k]) same++; else print "differs: " k ": " s[k] " vs " l[k] }
		      printf "%d of %d pairs count the same impacts, release contacts and largest impact force\n", same, n }' \
	    "$out/check.csv"
	echo
fi
if ls "$out"/*-cost.txt >/dev/null 2>&1; then
	echo "### Cost (GNU time of each part's dcsweep: wall, and CPU of every process)"
	echo
	echo "| part | cases | wall (s) | CPU (s) | CPU a case (s) |"
	echo "|---|---|---|---|---|"
	for p in $allparts; do
		[ -s "$out/$p-time.txt" ] || continue
		awk -v p="$p" -v n="$(($(wc -l <"$out/$p-cases.csv") - 1))" '$1 ~ /^[0-9.]+$/ { w += $1; c += $2 + $3 }
		    END { printf "| %s | %d | %.0f | %.0f | %.3f |\n", p, n, w, c, c / n }' "$out/$p-time.txt"
	done
	for p in $allparts; do
		[ -s "$out/$p-time.txt" ] || continue
		awk -v n="$(($(wc -l <"$out/$p-cases.csv") - 1))" \
		    '$1 ~ /^[0-9.]+$/ { w += $1; c += $2 + $3 } END { print n, w, c }' "$out/$p-time.txt"
	done | awk '{ n += $1; w += $2; c += $3 }
	    END { printf "| all | %d | %.0f | %.0f | %.3f |\n\n", n, w, c, c / n }'
fi

# ---- charts (gnuplot PNG) ----
command -v gnuplot >/dev/null || exit 0
# dat PART FILTER-AWK NAME...: space-separated columns for gnuplot.
dat() {
	f=$out/$1-summary.csv flt=$2
	shift 2
	cols_of "$f" "$@" | tail -n +2 | awk -F, "$flt" | tr , ' '
}
if [ -s "$out/rgdi-summary.csv" ]; then
	for s in tanh exp; do
		dat rgdi "\$1 == \"$s\" { \$2 *= 1000; print }" shape rg impacts_p impacts_p_lo95 \
		    impacts_p_hi95 release_contacts_p force_gt_1kN_p contact_force_N_p95 contact_force_N_max \
		    max_comfort_jerk_10s_mps3_p50 max_comfort_jerk_10s_mps3_p95 max_comfort_jerk_10s_mps3_max |
		    cut -d' ' -f2- >"$out/rgdi-$s.dat"
	done
	gnuplot <<-EOF
	set terminal pngcairo size 1500,420 font ",10" noenhanced
	set output "$charts/robustness-rgdi.png"
	set multiplot layout 1,3
	set xlabel "RG@DI (mm)"; set grid; set xrange [-0.3:*]
	set title "Impact after the release (95 % Wilson interval)"
	set ylabel "P(impact)"; set yrange [0:1]; set key top right
	plot "$out/rgdi-tanh.dat" u 1:2:3:4 w yerrorlines t "tanh", \
	     "$out/rgdi-exp.dat" u 1:2:3:4 w yerrorlines t "exp", \
	     0.05 w l dt 2 lc rgb "gray" t "5 %", 0.01 w l dt 3 lc rgb "gray" t "1 %"
	set title "Release contacts and contact forces"
	set ylabel "share of runs"; set y2label "contact force (N)"
	set y2tics; set ytics nomirror; set y2range [0:*]
	plot "$out/rgdi-tanh.dat" u 1:5 w lp lc 1 pt 4 t "tanh: release contact", \
	     "$out/rgdi-exp.dat" u 1:5 w lp lc 2 pt 4 t "exp: release contact", \
	     "$out/rgdi-tanh.dat" u 1:6 w lp lc 1 pt 6 t "tanh: P(F > 1 kN)", \
	     "$out/rgdi-exp.dat" u 1:6 w lp lc 2 pt 6 t "exp: P(F > 1 kN)", \
	     "$out/rgdi-tanh.dat" u 1:8 axes x1y2 w lp lc 1 dt 2 pt 7 t "tanh: largest F", \
	     "$out/rgdi-exp.dat" u 1:8 axes x1y2 w lp lc 2 dt 2 pt 7 t "exp: largest F", \
	     "$out/rgdi-tanh.dat" u 1:7 axes x1y2 w lp lc 1 dt 3 pt 1 t "tanh: F p95", \
	     "$out/rgdi-exp.dat" u 1:7 axes x1y2 w lp lc 2 dt 3 pt 1 t "exp: F p95"
	unset y2tics; unset y2label; set ytics mirror
	set title "Comfort jerk within 10 s of the release (${comfort_limit} m/s^3: the comfort limit)"
	set ylabel "m/s^3"; set logscale y; set yrange [0.005:2]; set key bottom right
	plot "$out/rgdi-tanh.dat" u 1:9 w lp lc 1 t "tanh p50", "$out/rgdi-tanh.dat" u 1:11 w lp lc 1 dt 2 t "tanh max", \
	     "$out/rgdi-exp.dat" u 1:9 w lp lc 2 t "exp p50", "$out/rgdi-exp.dat" u 1:11 w lp lc 2 dt 2 t "exp max", \
	     $comfort_limit w l dt 2 lc rgb "gray" t "comfort limit"
	unset multiplot
	EOF
fi
if [ -s "$out/rgdi-summary.csv" ] && { [ -s "$out/sensor-summary.csv" ] || [ -s "$out/track-summary.csv" ]; }; then
	if [ -s "$out/sensor-summary.csv" ]; then
		for sd in $(echo "$sensors" | tr , ' '); do
			dat sensor "\$1 == $sd { \$2 *= 1000; print }" its-std rg impacts_p \
			    impacts_p_lo95 impacts_p_hi95 | cut -d' ' -f2- >"$out/sensor-$sd.dat"
		done
	fi
	if [ -s "$out/track-summary.csv" ]; then
		for tr in smooth $(echo "${TRACK_CLASSES:-5}" | tr , ' '); do
			dat track "(\$1 == 1 && \"$tr\" == \"smooth\") || (\$1 == 0 && \$2 ~ /=$tr\$/) { \$3 *= 1000; print }" \
			    no-irregularity set rg impacts_p impacts_p_lo95 impacts_p_hi95 |
			    cut -d' ' -f3- >"$out/track-$tr.dat"
		done
	fi
	# One curve for each sensor and each track class the study ran (an
	# empty file when its part has not).
	sensor_curves="" track_curves=""
	for sd in $(echo "$sensors" | tr , ' '); do
		touch "$out/sensor-$sd.dat"
		sensor_curves="$sensor_curves \"$out/sensor-$sd.dat\" u 1:2:3:4 w yerrorlines t \"$(awk -v s="$sd" 'BEGIN { print s * 1000 }') mm\","
	done
	touch "$out/track-smooth.dat"
	for tr in $(echo "${TRACK_CLASSES:-5}" | tr , ' '); do
		touch "$out/track-$tr.dat"
		track_curves="$track_curves \"$out/track-$tr.dat\" u 1:2:3:4 w yerrorlines t \"FRA class $tr\","
	done
	gnuplot <<-EOF
	set terminal pngcairo size 1000,420 font ",10" noenhanced
	set output "$charts/robustness-sensor-track.png"
	set multiplot layout 1,2
	set xlabel "RG@DI (mm)"; set ylabel "P(impact after the release)"
	set yrange [0:1]; set xrange [-0.3:8.3]; set grid; set key top right
	set title "exp: inter-train sensor std (95 % Wilson interval)"
	plot $sensor_curves \
	     "$out/rgdi-exp.dat" u 1:2:3:4 w yerrorlines t "25 mm (default)", \
	     0.05 w l dt 2 lc rgb "gray" t "5 %"
	set title "exp: track (95 % Wilson interval)"
	plot "$out/track-smooth.dat" u 1:2:3:4 w yerrorlines t "smooth", \
	     "$out/rgdi-exp.dat" u 1:2:3:4 w yerrorlines t "FRA class 6 (default)", \
	     $track_curves \
	     0.05 w l dt 2 lc rgb "gray" t "5 %"
	unset multiplot
	EOF
fi
if [ -s "$out/rgci-summary.csv" ]; then
	for s in tanh exp; do
		dat rgci "\$1 == \"$s\" { \$2 *= 1000; print }" shape rg coupling_time_s_p50 \
		    coupling_time_s_p95 contact_speed_kmh_p50 contact_speed_kmh_p95 not_coupled_p \
		    not_coupled_p_lo95 not_coupled_p_hi95 max_end_coupler_force_10s_N_p95 \
		    max_end_coupler_force_10s_N_max contact_speed_kmh_max | cut -d' ' -f2- >"$out/rgci-$s.dat"
	done
	gnuplot <<-EOF
	set terminal pngcairo size 1000,760 font ",10" noenhanced
	set output "$charts/robustness-rgci.png"
	set multiplot layout 2,2
	set xlabel "RG@CI (mm)"; set grid; set key top left; set xrange [*:0.3]
	set title "Coupling time"; set ylabel "s"
	plot "$out/rgci-tanh.dat" u 1:2 w lp lc 1 t "tanh p50", "$out/rgci-tanh.dat" u 1:3 w lp lc 1 dt 2 t "tanh p95", \
	     "$out/rgci-exp.dat" u 1:2 w lp lc 2 t "exp p50", "$out/rgci-exp.dat" u 1:3 w lp lc 2 dt 2 t "exp p95"
	set title "Relative speed at the first contact"; set ylabel "km/h"
	plot "$out/rgci-tanh.dat" u 1:4 w lp lc 1 t "tanh p50", "$out/rgci-tanh.dat" u 1:11 w lp lc 1 dt 2 t "tanh max", \
	     "$out/rgci-exp.dat" u 1:4 w lp lc 2 t "exp p50", "$out/rgci-exp.dat" u 1:11 w lp lc 2 dt 2 t "exp max"
	set title "End coupler force within 10 s of the coupling"; set ylabel "kN"
	plot "$out/rgci-tanh.dat" u 1:(\$9/1000) w lp lc 1 t "tanh p95", "$out/rgci-tanh.dat" u 1:(\$10/1000) w lp lc 1 dt 2 t "tanh max", \
	     "$out/rgci-exp.dat" u 1:(\$9/1000) w lp lc 2 t "exp p95", "$out/rgci-exp.dat" u 1:(\$10/1000) w lp lc 2 dt 2 t "exp max"
	set title "Not coupled 10 s after the reference (95 % Wilson)"; set ylabel "P(not coupled)"
	set yrange [0:1]; set key top right
	plot "$out/rgci-tanh.dat" u 1:6:7:8 w yerrorlines lc 1 t "tanh", \
	     "$out/rgci-exp.dat" u 1:6:7:8 w yerrorlines lc 2 t "exp", \
	     0.05 w l dt 2 lc rgb "gray" t "5 %"
	unset multiplot
	EOF
fi
