#!/usr/bin/env bats
# A few representative runs under valgrind (memcheck): no invalid access,
# no use of uninitialised values, no definite leak.  --error-exitcode=99
# makes any of them fail the run.  Skipped for the sanitizer build (make
# SAN=1 check), whose binaries valgrind cannot run; ASan covers those.

setup() {
	load helper
	T="$BATS_TEST_TMPDIR"
	command -v valgrind >/dev/null || skip "valgrind not installed (scripts/install-deps.sh)"
	if grep -q __asan_init "$BIN/gapref"; then
		skip "sanitizer build: valgrind cannot run ASan binaries"
	fi
	# (Add --track-origins=yes to find where an uninitialised value
	# comes from; it doubles the time.)
	VG=(valgrind -q --error-exitcode=99 --leak-check=full
	    --errors-for-leak-kinds=definite)
}

@test "valgrind: d0calc from a file" {
	printf 'speed_kmh,ws\n80,1.3\n160,1.5\n' >"$T/sets.csv"
	run -0 "${VG[@]}" "$BIN/d0calc" "$T/sets.csv"
	[ "${#lines[@]}" -eq 3 ]
}

@test "valgrind: d0calc | gapref --d0 - | metrics, each under memcheck" {
	run -0 bash -c '"$1/d0calc" >"$2/d0.csv"' _ "$BIN" "$T"
	run -0 bash -c '"${@:3}" "$1/gapref" --shape exp --process couple --d0 - --dt 0.05 <"$2/d0.csv" >"$2/ref.csv"' _ "$BIN" "$T" "${VG[@]}"
	run -0 "${VG[@]}" "$BIN/metrics" --label case=vg "$T/ref.csv"
	assert_line --index 0 'case,max_gap_rate_mps,max_gap_acc_mps2,max_gap_jerk_mps3'
}

@test "valgrind: an error path (bad data, exit 1) is clean too" {
	printf 't_s,gap_m,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3\n0,1,0,0,0\n0,1,0,0,0\n' >"$T/bad.csv"
	run -1 "${VG[@]}" "$BIN/metrics" "$T/bad.csv"
	assert_output --partial 'time does not increase'
}

@test "valgrind: a short trainsim run (2D model, two trains coupled)" {
	run -0 bash -c '"${@:3}" "$1/trainsim" --train coupled --duration 0.2 --rate 50 >"$2/ts.csv"' _ "$BIN" "$T" "${VG[@]}"
	[ "$(wc -l <"$T/ts.csv")" -ge 10 ]
}

@test "valgrind: a short dynamic trainsim run from a gap reference" {
	# (This run leaked the reference and the dcsim's random generators
	# until trainsim freed them at the end.)
	"$BIN/gapref" --shape tanh --process couple --dt 0.1 2>/dev/null >"$T/ref.csv"
	run -0 bash -c '"${@:3}" "$1/trainsim" --model lumped --duration 0.5 --rate 20 "$2/ref.csv" >"$2/ts.csv"' _ "$BIN" "$T" "${VG[@]}"
	[ "$(wc -l <"$T/ts.csv")" -ge 10 ]
}

# Valgrind runs x87 code in double precision, so numparse's extended path
# (lib/numparse.c) must see it and leave those numbers to strtod: the
# oracle of tests/c/numparse_check.c, under valgrind, same bits.
@test "valgrind: CSV numbers read as strtod reads them (the extended path steps aside)" {
	run -0 "${VG[@]}" "$TBIN/numparse_check" 20000 5
	assert_output --partial " 0 not as strtod"
}
