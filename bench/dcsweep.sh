#!/bin/sh
# dcsweep on 1000 cases of the article's tanh coupling case (seeds 1..1000),
# each run trimmed to --duration 10 s (BENCH_DURATION) so that the bench
# takes minutes: the sweep machinery's share is then larger than in a
# full 180 s run, so the cost per case measured here is an upper bound.
#
#   bare   the same 1000 pipelines d0calc | gapref | trainsim | metrics
#          from a sh loop, one after the other (the reference);
#   -j 1   dcsweep with one job slot;  -j 2  with two.
#
# Wall time and CPU time (user + system of every process, from GNU time)
# of each, and the load average before and after (what else ran).  The
# machinery's cost per case is (CPU of -j 1 - CPU of bare) / cases,
# against the bare CPU per case.  The speed-up is wall -j 1 / wall -j 2;
# on a shared machine a pass gets less than its cores, so the bench also
# prints the CPU each pass got per second of wall (1 and 2 on a quiet
# 2-core machine) and the speed-up that CPU accounts for: with -j 1 on
# one free core and -j 2 on two, the walls would be its CPU and half its
# CPU, a speed-up of 2 * cpu(-j 1) / cpu(-j 2) (below 2 by what the
# second slot costs in extra CPU).  BENCH_CASES=n for fewer cases.
# make bench-sweep runs this bench alone (make bench runs it with the
# others).
set -eu
BIN=${DYNCOUPLE_BIN:-$(cd "$(dirname "$0")/.." && pwd)/bin}
. "$(cd "$(dirname "$0")" && pwd)/lib/timeit.sh"
n=${BENCH_CASES:-1000}
dur=${BENCH_DURATION:-10}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$BIN/dcsweep" grid shape=tanh process=couple rg=-0.005 duration="$dur" seed=1.."$n" >"$tmp/cases.csv"

# bare.sh N DURATION-OPTION: the N pipelines from a sh loop.
cat >"$tmp/bare.sh" <<BARE
n=\$1 dur=\$2
i=1
while [ \$i -le \$n ]; do
	"$BIN/d0calc" </dev/null | "$BIN/gapref" --d0 - --shape tanh --process couple --quiet |
	    "$BIN/trainsim" --rg -0.005 \$dur --seed \$i 2>/dev/null | "$BIN/metrics" 2>/dev/null | tail -n 1
	i=\$((i + 1))
done
BARE
measure() {     # name command... -> "wall cpu" in $tmp/name.t
	name=$1
	shift
	timeit "$tmp/$name.time" "$@" >"$tmp/$name.out"
	awk '{ print $3, $1 + $2 }' "$tmp/$name.time" >"$tmp/$name.t"
}
load0=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)
measure bare sh "$tmp/bare.sh" "$n" "--duration $dur"
# Five whole cases (the default 180 s run): the machinery's share of one.
measure full sh "$tmp/bare.sh" 5 ""
measure j1 "$BIN/dcsweep" -j 1 "$tmp/cases.csv"
measure j2 "$BIN/dcsweep" -j 2 "$tmp/cases.csv"
load1=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)
# The rows must be the bare pipeline's, and -j 2's those of -j 1.
# 5 case columns, then d0_m, tm_s, hr_1ps, amax_mps2 and warned.
tail -n +2 "$tmp/j1.out" | cut -d, -f11- >"$tmp/j1.rows"
cmp -s "$tmp/bare.out" "$tmp/j1.rows" || { echo "dcsweep bench: rows differ from the bare pipeline's" >&2; exit 1; }
cmp -s "$tmp/j1.out" "$tmp/j2.out" || { echo "dcsweep bench: -j 2 differs from -j 1" >&2; exit 1; }
read -r bw bc <"$tmp/bare.t"
read -r w1 c1 <"$tmp/j1.t"
read -r w2 c2 <"$tmp/j2.t"
read -r _ fc <"$tmp/full.t"
awk -v n="$n" -v d="$dur" -v bw="$bw" -v bc="$bc" -v w1="$w1" -v c1="$c1" -v w2="$w2" -v c2="$c2" \
    -v l0="$load0" -v l1="$load1" -v fc="$fc" 'BEGIN {
	printf "dcsweep, %d tanh coupling cases of %g s: bare loop wall %.1f s cpu %.1f s (%.1f ms a case)\n", n, d, bw, bc, 1000 * bc / n
	printf "  -j 1: wall %.1f s, cpu %.1f s;  -j 2: wall %.1f s, cpu %.1f s\n", w1, c1, w2, c2
	over = (c1 - bc) / n
	printf "  machinery: %.1f ms cpu a case, %.1f %% of a bare case (aim: under 5 %%)\n", 1000 * over, 100 * over / (bc / n)
	printf "  against a whole case (180 s, bare, %.0f ms cpu, mean of 5): %.1f %%\n", 1000 * fc / 5, 100 * over / (fc / 5)
	printf "  speed-up -j 2 / -j 1: %.2f on wall\n", w1 / w2
	printf "  cpu per wall second: bare %.2f, -j 1 %.2f, -j 2 %.2f (1, 1, 2 on a quiet 2-core machine); load average before %s, after %s\n", bc / bw, c1 / w1, c2 / w2, l0, l1
	printf "  speed-up on the cpu each pass used, 2 * cpu(-j 1) / cpu(-j 2): %.2f\n", 2 * c1 / c2
}'
