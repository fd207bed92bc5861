#!/usr/bin/env bats
# dyncouple(7) documents every column every tool prints: each test runs a
# tool, takes its header and looks for each name in the rendered page
# (per-car and per-coupler columns with their number as N).  A column
# added to a tool without a line in man/dyncouple.7 fails here.
bats_require_minimum_version 1.5.0

setup() {
	load helper
	page="$BATS_TEST_TMPDIR/page.txt"
	mandoc -Tascii "$TOP/man/dyncouple.7" | col -b >"$page"
}

# check_header: reads one CSV header on stdin, fails naming every column
# that the page does not mention as a word.
check_header() {
	local missing="" name
	for name in $(head -n 1 | tr -d '\r' | tr , '\n' |
	    sed -E 's/^car[0-9]+_/carN_/; s/^coupler[0-9]+_/couplerN_/'); do
		grep -qwF -- "$name" "$page" || missing="$missing $name"
	done
	if [ -n "$missing" ]; then
		echo "not in man/dyncouple.7:$missing"
		return 1
	fi
}

@test "dyncouple.7: d0calc's columns" {
	run -0 bash -c "'$BIN/d0calc' > '$BATS_TEST_TMPDIR/o'"
	check_header <"$BATS_TEST_TMPDIR/o"
}

@test "dyncouple.7: gapref's columns, both shapes" {
	run -0 bash -c "'$BIN/gapref' --shape tanh --process couple --dt 1 > '$BATS_TEST_TMPDIR/t'"
	check_header <"$BATS_TEST_TMPDIR/t"
	run -0 bash -c "'$BIN/gapref' --shape exp --process decouple --dt 1 > '$BATS_TEST_TMPDIR/e'"
	check_header <"$BATS_TEST_TMPDIR/e"
}

@test "dyncouple.7: trainsim's columns, --full, a brake event's, and --print-params'" {
	run -0 bash -c "'$BIN/gapref' --shape exp --process couple --dt 0.1 |
	    '$BIN/trainsim' --model lumped --duration 0.2 --full > '$BATS_TEST_TMPDIR/d'"
	check_header <"$BATS_TEST_TMPDIR/d"
	run -0 bash -c "'$BIN/gapref' --shape exp --process couple --dt 0.1 |
	    '$BIN/trainsim' --model lumped --duration 0.2 --leader-brake 0.1 > '$BATS_TEST_TMPDIR/e' 2>/dev/null"
	check_header <"$BATS_TEST_TMPDIR/e"
	run -0 bash -c "'$BIN/trainsim' --train single --model lumped --duration 0.1 > '$BATS_TEST_TMPDIR/s'"
	check_header <"$BATS_TEST_TMPDIR/s"
	run -0 bash -c "'$BIN/trainsim' --print-params > '$BATS_TEST_TMPDIR/p'"
	check_header <"$BATS_TEST_TMPDIR/p"
}

@test "dyncouple.7: metrics' columns on a gapref and a trainsim stream" {
	run -0 bash -c "'$BIN/gapref' --shape tanh --process couple --dt 0.5 2>/dev/null |
	    '$BIN/metrics' > '$BATS_TEST_TMPDIR/g'"
	check_header <"$BATS_TEST_TMPDIR/g"
	run -0 bash -c "'$BIN/gapref' --shape exp --process couple --dt 0.1 2>/dev/null |
	    '$BIN/trainsim' --model lumped --duration 1 2>/dev/null |
	    '$BIN/metrics' > '$BATS_TEST_TMPDIR/m'"
	check_header <"$BATS_TEST_TMPDIR/m"
}

@test "dyncouple.7: dcsweep's own columns, when dcsweep is built" {
	[ -x "$BIN/dcsweep" ] || skip "no dcsweep in $BIN"
	run -0 bash -c "'$BIN/dcsweep' grid shape=exp process=couple > '$BATS_TEST_TMPDIR/c'"
	check_header <"$BATS_TEST_TMPDIR/c"
}

@test "dyncouple.7: the check finds an undocumented column" {
	run -1 check_header <<<"t_s,no_such_column_xyz"
	[[ "$output" == *no_such_column_xyz* ]]
}
