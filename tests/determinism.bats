#!/usr/bin/env bats
# Output depends only on inputs, options and the seed (dyncouple(7)):
# the same command twice gives the same bytes.

setup() {
	load helper
	T="$BATS_TEST_TMPDIR"
}

# twice NAME CMD...: runs CMD twice (stdout to T/NAME.1, T/NAME.2) and
# checks the two outputs are equal and not empty.
twice() {
	local name=$1
	shift
	"$@" >"$T/$name.1" 2>/dev/null || return 1
	"$@" >"$T/$name.2" 2>/dev/null || return 1
	[ -s "$T/$name.1" ] || { echo "$name: empty output"; return 1; }
	cmp "$T/$name.1" "$T/$name.2"
}

@test "determinism: d0calc from options and from a file, twice, same bytes" {
	run -0 twice d0 "$BIN/d0calc" --speed-kmh 120
	awk 'BEGIN { srand(7); print "speed_kmh,ws"; for (i = 0; i < 300; i++) printf "%.17g,%.17g\n", 20 + 300 * rand(), 1 + rand() }' >"$T/sets.csv"
	run -0 twice d0f "$BIN/d0calc" "$T/sets.csv"
	[ "$(wc -l <"$T/d0f.1")" -eq 301 ]
}

@test "determinism: gapref (tanh, exp; couple, decouple), twice, same bytes" {
	for shape in tanh exp; do
		for p in couple decouple; do
			run -0 twice "g-$shape-$p" "$BIN/gapref" --shape "$shape" --process "$p"
		done
	done
	# The four references differ from one another (the test can see a change).
	run -1 cmp -s "$T/g-tanh-couple.1" "$T/g-exp-couple.1"
	run -1 cmp -s "$T/g-tanh-couple.1" "$T/g-tanh-decouple.1"
}

@test "determinism: d0calc | gapref --d0 - | metrics, twice, same bytes" {
	pipeline() { "$BIN/d0calc" | "$BIN/gapref" --d0 - --shape exp --process couple 2>/dev/null | "$BIN/metrics" --label run=a; }
	run -0 twice pipe pipeline
	[ "$(wc -l <"$T/pipe.1")" -eq 2 ]
}

@test "determinism: trainsim with a seed, twice, same bytes; another seed differs" {
	"$BIN/gapref" --shape tanh --process couple --dt 0.1 2>/dev/null >"$T/ref.csv"
	run -0 twice dyn "$BIN/trainsim" --model lumped --duration 20 --seed 7 "$T/ref.csv"
	run -0 twice two "$BIN/trainsim" --train coupled --duration 2 --seed 3 --full
	# The seed reaches the output (radio delays, sensors, track), so
	# the test above could see a stray source of randomness.
	"$BIN/trainsim" --model lumped --duration 20 --seed 8 "$T/ref.csv" >"$T/dyn.8" 2>/dev/null
	run -1 cmp -s "$T/dyn.1" "$T/dyn.8"
	"$BIN/trainsim" --train coupled --duration 2 --seed 4 --full >"$T/two.4"
	run -1 cmp -s "$T/two.1" "$T/two.4"
}

# --threads splits the cars over OpenMP threads: the default integrator
# steps in one parallel region (lib/ode.h), RK4 splits each evaluation.
# Every entry is computed by the same operations whatever the split
# (dyncouple(7)): the same bytes.  13 threads for 12 cars leave threads
# without a car.  The exponential coupling has wheelsets off the rolling
# form (the solve's second path); the stiff run stops in its first step.
@test "determinism: --threads 2, 3 and 13 write the bytes of 1 thread (ark4 with slip, rk4, a diverging run)" {
	"$BIN/gapref" --shape exp --process couple 2>/dev/null >"$T/ref.csv"
	"$BIN/trainsim" --seed 5 --full "$T/ref.csv" >"$T/exp.1"
	"$BIN/trainsim" --train coupled --duration 3 --integrator rk4 --dt 0.002 --full >"$T/rk4.1"
	stiff="--set trailer.primary_long_k_Npm=3e9 --set motor.primary_long_k_Npm=3e9"
	# shellcheck disable=SC2086
	run -1 --separate-stderr "$BIN/trainsim" --train coupled --duration 1 $stiff
	echo "$stderr" >"$T/div.1"
	[[ "$stderr" =~ "(diverged)" ]]
	for n in 2 3 13; do
		"$BIN/trainsim" --seed 5 --full --threads "$n" "$T/ref.csv" >"$T/exp.$n"
		run -0 cmp "$T/exp.1" "$T/exp.$n"
		"$BIN/trainsim" --train coupled --duration 3 --integrator rk4 --dt 0.002 --full \
		    --threads "$n" >"$T/rk4.$n"
		run -0 cmp "$T/rk4.1" "$T/rk4.$n"
		# shellcheck disable=SC2086
		run -1 --separate-stderr "$BIN/trainsim" --train coupled --duration 1 $stiff --threads "$n"
		[ "$stderr" = "$(cat "$T/div.1")" ]
	done
	[ "$(wc -l <"$T/exp.1")" -gt 10000 ]
}

# The hot loops have an AVX2 build chosen at start-up (lib/simd.h); the
# sanitizer build (make SAN=1) has only the baseline one.  Without FMA
# contraction or reordering (ISO C) both do the same operations: the same
# bytes.  Runs in the sanitizer pass of CI, when ./bin is built too.
@test "determinism: the build without the AVX2 clones writes the bytes of ./bin (2D, slip)" {
	[ "$BIN" != "$TOP/bin" ] && [ -x "$TOP/bin/trainsim" ] ||
	    skip "needs both builds: run under make SAN=1 check after make"
	# the exponential coupling (110 s) has wheelsets off the rolling form
	"$BIN/gapref" --shape exp --process couple 2>/dev/null >"$T/ref.csv"
	"$BIN/trainsim" --seed 5 --full "$T/ref.csv" >"$T/run.test"
	"$TOP/bin/trainsim" --seed 5 --full "$T/ref.csv" >"$T/run.top"
	run -0 cmp "$T/run.test" "$T/run.top"
	[ "$(wc -l <"$T/run.top")" -gt 10000 ]
}
