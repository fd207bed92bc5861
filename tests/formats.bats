#!/usr/bin/env bats
# Every tool's full output read by the usual tools (tests/readers.py):
# Python's csv module (every row the header's field count, every numeric
# field a finite C number), GNU datamash (-t, -H max on every numeric
# column, the same maxima as Python) and gnuplot (separator ',',
# columnheader: the same values counted in every column, each plotted to
# a dumb terminal on /dev/null without an error).  An empty field is
# allowed only where dyncouple(7) says when a column is empty; the text
# columns (metrics labels, dcsweep's case columns shape, process, model)
# are named and must hold words.
bats_require_minimum_version 1.5.0

setup_file() {
	load helper
	local top="$TOP" bin="$BIN" d="$BATS_FILE_TMPDIR"
	"$bin/d0calc" >"$d/d0calc.csv"
	printf 'speed_kmh\n80\n120\n160\n' | "$bin/d0calc" >"$d/d0calc-speeds.csv"
	"$bin/gapref" --shape tanh --process couple >"$d/gapref-tanh-couple.csv" 2>/dev/null
	"$bin/gapref" --shape tanh --process decouple >"$d/gapref-tanh-decouple.csv" 2>/dev/null
	"$bin/gapref" --shape exp --process couple >"$d/gapref-exp-couple.csv" 2>/dev/null
	"$bin/gapref" --shape exp --process decouple >"$d/gapref-exp-decouple.csv" 2>/dev/null
	# The 2D model over the exponential references' whole runs (110 s each).
	"$bin/trainsim" --track "$top/data/track-synthetic.csv" "$d/gapref-exp-couple.csv" >"$d/trainsim-couple.csv" 2>/dev/null
	"$bin/trainsim" --track "$top/data/track-synthetic.csv" "$d/gapref-exp-decouple.csv" >"$d/trainsim-decouple.csv" 2>/dev/null
	"$bin/trainsim" --full --duration 5 "$d/gapref-exp-couple.csv" >"$d/trainsim-full.csv" 2>/dev/null
	# 10 rows a second: every column of --full (82) still, a tenth of the
	# rows (gnuplot reads the file twice a column: 40 s at 100 Hz)
	"$bin/trainsim" --model lumped --full --rate 10 "$d/gapref-tanh-couple.csv" >"$d/trainsim-lumped.csv" 2>/dev/null
	"$bin/trainsim" --train single --duration 5 >"$d/trainsim-single.csv" 2>/dev/null
	"$bin/trainsim" --train coupled --duration 5 >"$d/trainsim-coupled.csv" 2>/dev/null
	"$bin/metrics" "$d/gapref-tanh-couple.csv" >"$d/metrics-gapref.csv"
	"$bin/metrics" "$d/trainsim-couple.csv" >"$d/metrics-couple.csv" 2>/dev/null
	"$bin/metrics" "$d/trainsim-decouple.csv" >"$d/metrics-decouple.csv" 2>/dev/null
	# and a leader brake during the coupling's approach (2D, 50 s, every
	# coupler's column): the safety events' columns, a contact after the
	# brake among them
	"$bin/trainsim" --duration 110 --full --rate 20 --leader-brake 50 "$d/gapref-exp-couple.csv" >"$d/trainsim-brake.csv" 2>/dev/null
	{ "$bin/metrics" --label shape=exp --label process=couple "$d/trainsim-couple.csv"
	  "$bin/metrics" --label shape=exp --label process=decouple "$d/trainsim-decouple.csv" | tail -n +2
	  "$bin/metrics" --label shape=exp --label process=brake "$d/trainsim-brake.csv" | tail -n +2
	} >"$d/metrics-table.csv" 2>/dev/null
	"$bin/dcsweep" grid shape=tanh,exp process=couple,decouple seed=1,2 model=lumped >"$d/cases.csv"
	"$bin/dcsweep" -j 2 "$d/cases.csv" >"$d/dcsweep.csv" 2>/dev/null
	"$bin/dcsweep" summary "$d/dcsweep.csv" >"$d/summary.csv"
}

setup() {
	load helper
	D="$BATS_FILE_TMPDIR"
}

# reads NAME SECTION [TEXT_COLUMNS]: the checks of tests/readers.py on
# $D/NAME.csv; its column report in $output.
reads() {
	run -0 python3 "$TOP/tests/readers.py" "$D/$1.csv" "$2" "${3:-}"
}

# columns_with_empties: the columns of the last report with an empty field.
columns_with_empties() { echo "$output" | awk '$4 > 0 { print $1 }' | tr '\n' ' '; }

@test "formats: d0calc, one row and a stream of three speeds" {
	reads d0calc d0calc
	[ "$(columns_with_empties)" = "" ]
	reads d0calc-speeds d0calc
	[ "$(columns_with_empties)" = "" ]
}

@test "formats: gapref, both shapes, both processes: nothing empty" {
	local s p
	for s in tanh exp; do
		for p in couple decouple; do
			reads "gapref-$s-$p" gapref
			[ "$(columns_with_empties)" = "" ]
		done
	done
}

# gap_meas_m and gap_est_m have a value from t = 0 on.
@test "formats: trainsim, dynamic coupling and decoupling (2D): every field of every row has a value" {
	reads trainsim-couple trainsim
	[ "$(columns_with_empties)" = "" ]
	echo "$output" | grep -qx 'gap_meas_m num 11001 0'
	echo "$output" | grep -qx 'gap_est_m num 11001 0'
	reads trainsim-decouple trainsim
	[ "$(columns_with_empties)" = "" ]
	# The first row is the first control instant: the estimate starts
	# from the measurement.
	run -0 awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	    NR == 2 { print $c["t_s"], ($c["gap_est_m"] == $c["gap_meas_m"]); exit }' "$D/trainsim-couple.csv"
	[ "$output" = "0 1" ]
}

@test "formats: trainsim --full (2D, 5 s) and the lumped model with --full: nothing empty" {
	local f
	for f in trainsim-full trainsim-lumped; do
		reads "$f" trainsim
		[ "$(columns_with_empties)" = "" ]
		# 17 + 12 cars x 3 + 11 couplers x 2 + 8 motor cars' T/B
		[ "$(echo "$output" | wc -l)" -eq 83 ]
	done
}

# One train, or two latched without a reference: the columns of two trains
# or of the reference are empty in every row (none partly), as
# dyncouple(7) says.
@test "formats: trainsim --train single and coupled: the documented columns empty in every row" {
	local single="gap_m gap_ref_m gap_meas_m coupled end_coupler_force_N follower_v_mps follower_tb_N f1_acc_mps2 gap_target_m gap_rate_mps f1_jerk_mps3 gap_est_m transition "
	local coupled="gap_ref_m gap_meas_m gap_target_m gap_est_m transition " f
	for f in single coupled; do
		reads "trainsim-$f" trainsim
		[ "$(columns_with_empties)" = "${!f}" ]
		[ "$(echo "$output" | awk '$4 > 0 && $3 > 0' | wc -l)" -eq 0 ]
	done
}

@test "formats: metrics of a reference, a coupling, a decoupling, and a labelled table of both" {
	reads metrics-gapref metrics
	[ "$(columns_with_empties)" = "" ]
	reads metrics-couple metrics
	[[ "$(columns_with_empties)" == *decoupling_time_s* ]]
	reads metrics-decouple metrics
	[[ "$(columns_with_empties)" == *coupling_time_s* ]]
	reads metrics-table metrics shape,process
	# The three runs together leave no column without a value.
	[ "$(echo "$output" | awk '$2 == "num" && $3 == 0' | wc -l)" -eq 0 ]
}

@test "formats: dcsweep rows and dcsweep summary (lumped, 2 seeds of the 4 base cases)" {
	reads dcsweep metrics,dcsweep shape,process,model
	[ "$(echo "$output" | awk '$1 == "coupling_time_s" { print $3, $4 }')" = "4 4" ]
	reads summary summary,dcsweep shape,process,model
	[ "$(echo "$output" | awk '$1 == "runs" { print $3 }')" = 4 ]
}

# The checks must be able to fail: a short row, a NaN, an empty field in
# an undocumented column, a number in a text column.
@test "formats: the checker rejects what the tools must never write" {
	printf 't_s,gap_m\n0,1\n0.1\n' >"$BATS_TEST_TMPDIR/short.csv"
	run -1 python3 "$TOP/tests/readers.py" "$BATS_TEST_TMPDIR/short.csv" trainsim
	assert_output --partial '1 fields, the header has 2'
	printf 't_s,gap_m\n0,1\n0.1,nan\n' >"$BATS_TEST_TMPDIR/nan.csv"
	run -1 python3 "$TOP/tests/readers.py" "$BATS_TEST_TMPDIR/nan.csv" trainsim
	assert_output --partial "not a finite C number: 'nan'"
	printf 'gap_m,t_s\n1,0\n2,\n' >"$BATS_TEST_TMPDIR/empty.csv"
	run -1 python3 "$TOP/tests/readers.py" "$BATS_TEST_TMPDIR/empty.csv" trainsim
	assert_output --partial 't_s has 1 empty fields; dyncouple(7) section trainsim does not say'
	printf 'shape,t_s\n1,0\n' >"$BATS_TEST_TMPDIR/text.csv"
	run -1 python3 "$TOP/tests/readers.py" "$BATS_TEST_TMPDIR/text.csv" trainsim shape
	assert_output --partial "a number in a text column: '1'"
}
