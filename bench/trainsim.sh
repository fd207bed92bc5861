#!/bin/sh
# trainsim speed (issues 3 and 11): CPU time (user + system) and real-time
# factor (simulated seconds per CPU second), output included (100 Hz rows
# written to a file), one core, each case the best of REPEAT (default 3)
# runs; every case with the default integrator and with RK4 at 2e-3 s in
# the same run, and their ratio (the figure that holds on a shared
# machine); the right-hand-side evaluations (trainsim --stats) and the CPU
# time per car and evaluation (the whole run's, output and start
# included, divided by evaluations times cars).
# Targets (issue 11): 12-car 2D >= 1000x and >= 3x RK4 at 2e-3 s; 214-car
# 2D >= 60x; lumped not slower than before (about 5000x, 1800 s).
set -eu
BIN=${DYNCOUPLE_BIN:-$(cd "$(dirname "$0")/.." && pwd)/bin}
TOP=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
REPEAT=${REPEAT:-3}
. "$TOP/bench/lib/timeit.sh"

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
# The hot loops have an AVX2 build chosen at start-up (lib/simd.h); the
# same bits either way, but not the same speed.
grep -qw avx2 /proc/cpuinfo 2>/dev/null && echo "vector code: AVX2" || echo "vector code: baseline (no AVX2)"

# best DURATION NREPEAT ARGS...: the least CPU time of NREPEAT runs in
# $tmp/cpu, the --stats line of that run in $tmp/stats
best() {
	dur=$1 n=$2
	shift 2
	b=""
	i=0
	while [ "$i" -lt "$n" ]; do
		timeit "$tmp/time" "$BIN/trainsim" --duration "$dur" --stats "$@" \
		    >"$tmp/out.csv" 2>"$tmp/err"
		c=$(awk '{ print $1 + $2 }' "$tmp/time")
		if [ -z "$b" ] || awk -v c="$c" -v b="$b" 'BEGIN { exit !(c < b) }'; then
			b=$c
			grep -- '--stats\|right-hand-side' "$tmp/err" >"$tmp/stats" || true
		fi
		i=$((i + 1))
	done
	echo "$b" >"$tmp/cpu"
}

# row NAME DURATION TARGET: one line from $tmp/cpu and $tmp/stats
row() {
	awk -v w="$1" -v d="$2" -v t="$3" -v c="$(cat "$tmp/cpu")" -v st="$(cat "$tmp/stats")" 'BEGIN {
		if (c < 0.01) c = 0.01
		split(st, f, " "); integ = f[3]; dt = f[5]; ev = f[8]; cars = f[14]
		ns = ev > 0 && cars > 0 ? 1e9 * c / (ev * cars) : 0
		printf "  %-6s dt %-7s cpu %6.3f s = %6.0fx  %9d evaluations  %5.0f ns per car and evaluation%s\n",
		    integ, dt, c, d / c, ev, ns, t == 0 ? "" : (d / c >= t ? " (meets " t "x)" : " (BELOW " t "x)") }'
}

# pair NAME DURATION TARGET ARGS...: the default integrator against RK4 at 2e-3 s
pair() {
	name=$1 dur=$2 target=$3
	shift 3
	n=$REPEAT
	[ "$name" = "${name#214-car}" ] || n=1
	echo "$name, $dur s:"
	best "$dur" "$n" "$@"
	row "$name" "$dur" "$target"
	cp "$tmp/cpu" "$tmp/cpu.new"
	cp "$tmp/stats" "$tmp/stats.new"
	best "$dur" "$n" "$@" --integrator rk4 --dt 0.002
	row "$name" "$dur" 0
	awk -v a="$(cat "$tmp/cpu.new")" -v b="$(cat "$tmp/cpu")" 'BEGIN {
		printf "  ratio RK4 at 2e-3 s / default: %.2f%s\n", b / a, "" }'
}

track="--track $TOP/data/track-synthetic.csv"
# shellcheck disable=SC2086
pair "12-car 2D, synthetic track" 180 1000 --train coupled $track
# kept for the profile's bounds on the ratio (below)
cp "$tmp/cpu.new" "$tmp/cpu12.default"
cp "$tmp/cpu" "$tmp/cpu12.rk4"
cp "$tmp/stats.new" "$tmp/stats12.default"
cp "$tmp/stats" "$tmp/stats12.rk4"
# The lumped model is too fast for 180 s to time (10 ms clock): 1800 s on
# the level default track (the synthetic one is 12.5 km).
pair "12-car lumped, level track (default rk4 1e-2)" 1800 0 --train coupled --model lumped
echo "12-car lumped, level track, ark4 at 1e-2 s, 1800 s:"
best 1800 "$REPEAT" --train coupled --model lumped --integrator ark4
row lumped 1800 0
pair "214-car 2D, level straight track" 180 60 --train single --cars 214 --start-m 6000

# 214 cars on 2 threads: CPU and wall clock of one 30 s run each, with
# the OpenMP threads waiting passively (asleep: what a loaded machine
# needs) and actively (spinning), the output compared byte for byte.
echo "214-car 2D, 30 s, --threads 1 and 2 (wall clock needs 2 free cores):"
for run in 1:passive 2:passive 2:active; do
	th=${run%%:*} pol=${run#*:}
	timeit "$tmp/time" env OMP_WAIT_POLICY="$pol" "$BIN/trainsim" \
	    --duration 30 --train single --cars 214 --start-m 6000 --threads "$th" >"$tmp/th$th.csv"
	[ "$th" = 1 ] && cp "$tmp/time" "$tmp/time1"
	awk -v th="$th" -v pol="$pol" -v w1="$(awk '{ print $3 }' "$tmp/time1")" '{
	    w = $3 > 0.01 ? $3 : 0.01
	    printf "  threads %d (%s waits): cpu %.3f s, wall %.3f s = %.0fx real time", th, pol, $1 + $2, $3, 30 / w
	    if (th > 1) printf ", speed-up (wall) %.2f", w1 / w
	    printf "\n" }' "$tmp/time"
	if [ "$th" != 1 ]; then
		cmp -s "$tmp/th1.csv" "$tmp/th$th.csv" && echo "  same bytes as 1 thread: yes" ||
		    echo "  same bytes as 1 thread: NO"
	fi
done

# The same 214 cars over 180 s on 2 threads, active waits (the start's
# share is smaller than in 30 s).
echo "214-car 2D, 180 s, --threads 2, active waits:"
timeit "$tmp/time" env OMP_WAIT_POLICY=active "$BIN/trainsim" \
    --duration 180 --train single --cars 214 --start-m 6000 --threads 2 >/dev/null
timeit "$tmp/time1" "$BIN/trainsim" \
    --duration 180 --train single --cars 214 --start-m 6000 >/dev/null
awk -v w1="$(awk '{ print $3 }' "$tmp/time1")" '{
    printf "  wall %.3f s against %.3f s on 1 thread: speed-up %.2f\n", $3, w1, w1 / ($3 > 0.01 ? $3 : 0.01) }' \
    "$tmp/time"

# The coupling pipeline (d0calc | gapref | trainsim | metrics, tanh, 2D, the
# disturbances at their defaults), all four processes' CPU time, best of
# REPEAT: free to use both cores, and on one core (taskset -c 0: what the
# target names; the pipes' data then stays in one core's caches).
for run in default rk4 default:pinned; do
	integ=${run%%:*} opt="" pin=""
	[ "$integ" = rk4 ] && opt="--integrator rk4 --dt 0.002"
	if [ "$run" != "$integ" ]; then
		command -v taskset >/dev/null 2>&1 || { echo "pipeline on one core: no taskset (skipped)"; continue; }
		pin="taskset -c 0"
	fi
	b=""
	i=0
	while [ "$i" -lt "$REPEAT" ]; do
		timeit "$tmp/time" $pin sh -c "'$BIN/d0calc' </dev/null | '$BIN/gapref' --d0 - \
		    --shape tanh --process couple --quiet | '$BIN/trainsim' $opt | '$BIN/metrics' >/dev/null"
		c=$(awk '{ print $1 + $2 }' "$tmp/time")
		if [ -z "$b" ] || awk -v c="$c" -v b="$b" 'BEGIN { exit !(c < b) }'; then b=$c; fi
		i=$((i + 1))
	done
	awk -v i="$integ${pin:+, one core}" -v c="$b" -v d="$integ" 'BEGIN { if (c < 0.01) c = 0.01
		printf "pipeline d0calc|gapref|trainsim|metrics (tanh coupling, 180 s), %s: cpu %.3f s = %.0fx%s\n",
		    i, c, 180 / c, d == "default" ? (180 / c >= 800 ? " (meets 800x)" : " (BELOW 800x)") : "" }'
done

# Where the time goes (perf, when it can sample here): 12-car 2D, 180 s.
if command -v perf >/dev/null 2>&1 &&
    perf record -q -F 10000 -o "$tmp/perf.data" "$BIN/trainsim" --duration 180 --train coupled \
    $track >/dev/null 2>"$tmp/perf.err"; then
	echo "profile, 12-car 2D, default integrator (perf, share of the samples):"
	perf report -i "$tmp/perf.data" --no-children --stdio 2>/dev/null >"$tmp/perf.txt"
	awk '/^ +[0-9.]+%/ && n < 10 { printf "  %7s  %s\n", $1, $NF; n++ }' "$tmp/perf.txt"
	# The most the 3x target could get from the stage solves, RK4 as timed
	# above: the ratio if they took no time at all (the rest of the
	# default step alone), and if each cost only the wheel-rail contacts
	# that RK4 evaluates in its right-hand side (RK4's train2d_cars per
	# evaluation less the default's, whose evaluations include the step's
	# first, with the contacts: so this underestimates the contacts and
	# overestimates the ratio).  Below 3, no cheaper solve reaches 3x at
	# this step and method.
	: >"$tmp/perf-rk4.txt"
	if perf record -q -F 10000 -o "$tmp/perf-rk4.data" "$BIN/trainsim" --duration 180 --train coupled \
	    $track --integrator rk4 --dt 0.002 >/dev/null 2>>"$tmp/perf.err"; then
		perf report -i "$tmp/perf-rk4.data" --no-children --stdio 2>/dev/null >"$tmp/perf-rk4.txt"
	fi
	awk -v a="$(cat "$tmp/cpu12.default")" -v b="$(cat "$tmp/cpu12.rk4")" \
	    -v sa="$(cat "$tmp/stats12.default")" -v sr="$(cat "$tmp/stats12.rk4")" '
	    function pct(x) { sub("%", "", x); return x + 0 }
	    FNR == 1 { file++ }
	    /^ +[0-9.]+%/ && file == 1 && $NF ~ /^stiff_solve_range/ { share += pct($1) }
	    /^ +[0-9.]+%/ && file == 1 && $NF ~ /^train2d_cars/ { cars_a += pct($1) }
	    /^ +[0-9.]+%/ && file == 2 && $NF ~ /^train2d_cars/ { cars_r += pct($1) }
	    END { if (share > 0 && share < 100) {
		rest = a * (1 - share / 100)
		printf "  stage solves %.1f %% of the samples: the rest of the step %.3f s, so with free solves the ratio would be at most %.2f\n",
		    share, rest, b / rest
		split(sa, f, " "); ea = f[8]; ns = f[11]
		split(sr, g, " "); er = g[8]
		if (cars_r > 0 && ea > 0 && er > 0 && ns > 0) {
			c = cars_r / 100 * b / er - cars_a / 100 * a / ea
			if (c > 0)
				printf "  the contacts of a right-hand side %.3f us (RK4 %.3f, default %.3f an evaluation); solves at that cost: at most %.2f\n",
				    1e6 * c, 1e6 * cars_r / 100 * b / er, 1e6 * cars_a / 100 * a / ea, b / (rest + ns * c)
		} } }' "$tmp/perf.txt" "$tmp/perf-rk4.txt"
else
	echo "profile: perf not available or not allowed here (skipped)"
fi
