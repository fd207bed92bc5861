#!/usr/bin/env bats
# examples/robustness.sh (doc/robustness.md) on a tiny study: one seed,
# two offsets a part, so that the script, its tables, its Wilson
# intervals, its resuming and its charts are exercised in seconds.
bats_require_minimum_version 1.5.0

setup() {
	load helper
	export DYNCOUPLE_BIN="$BIN" SEEDS=1 NICE=0 JOBS=2
	export RGDI_GRID=0,0.008 RGCI_GRID=0,-0.01
}

@test "robustness.sh: a one-seed study prints its tables, resumes to the same bytes, draws its charts" {
	O="$BATS_TEST_TMPDIR/o"
	run -0 --separate-stderr bash "$TOP/examples/robustness.sh" "$O" rgdi rgci
	echo "$output" >"$BATS_TEST_TMPDIR/first"
	# 1 of 1: the Wilson interval of 1/1 is [1/(1 + z^2), 1] = [0.207, 1]
	# (z = 1.959964); of 0/1 [0, z^2/(1 + z^2)] = [0, 0.793].
	assert_line --regexp '^\| tanh \| 0 \| 1/1 = 1\.000 \(0\.207-1\.000\) \|'
	assert_line --regexp '^\| (tanh|exp) \| 8 \| 0/1 = 0\.000 \(0\.000-0\.793\) \|'
	assert_line --regexp '^\| RG@DI, sensor 25 mm, tanh \| not shown \(lowest upper end 0\.793: 0/1 at 8 mm\)'
	assert_line --regexp '^\| (tanh|exp) \| -10 \| 0/1 = 0\.000 \(0\.000-0\.793\) \|'
	assert_line --regexp '^\| all \| 8 \| '
	[ -s "$O/rgdi-summary.csv" ]
	[ -s "$O/rgci-summary.csv" ]
	[[ "$stderr" == *"rgdi: 4 cases"* ]]
	# The same command again runs nothing and prints the same tables.
	run -0 --separate-stderr bash "$TOP/examples/robustness.sh" "$O" rgdi rgci
	[[ "$stderr" == *"rgdi: done before"*"rgci: done before"* ]]
	[ "$output" = "$(cat "$BATS_TEST_TMPDIR/first")" ]
	command -v gnuplot >/dev/null ||
		skip "gnuplot not installed: the tables are checked, the charts not"
	[ "$(head -c 4 "$O/robustness-rgdi.png" | od -An -tx1 | tr -d ' \n')" = 89504e47 ]
	[ "$(head -c 4 "$O/robustness-rgci.png" | od -An -tx1 | tr -d ' \n')" = 89504e47 ]
}

@test "robustness.sh: the comfort and cruise parts print the cutoff table, no-noise jerk rising with RG@DI" {
	O="$BATS_TEST_TMPDIR/o"
	COMFORT_HZ=0.5 run -0 --separate-stderr bash "$TOP/examples/robustness.sh" "$O" comfort cruise
	[[ "$stderr" == *"comfort: 12 cases"* ]]
	# The no-noise exponential decoupling at 0.5 Hz, RG@DI 0, 4, 8 mm:
	# 0.048, 0.050, 0.061 m/s^3 (doc/robustness.md, the cutoff table);
	# allowed 0.005 m/s^3, and rising from 0 to 8 mm.
	row=$(echo "$output" | grep '^| exp | none (--no-noise) | 0.5 |')
	awk -F'|' '{ a = $5 + 0; b = $6 + 0; c = $7 + 0
		exit !(a > 0.043 && a < 0.053 && b > 0.045 && b < 0.055 && c > 0.056 && c < 0.066 && c > a) }' <<<"$row"
	# The cruise's column is filled on the rows with the disturbances.
	assert_line --regexp '^\| tanh \| default, p50 \(max\) \| 0\.5 \| .* \| [0-9.]+ \([0-9.]+\) \|$'
}

@test "robustness.sh: an unknown part is a usage error" {
	run -2 bash "$TOP/examples/robustness.sh" "$BATS_TEST_TMPDIR/o" nosuch
	assert_output "robustness.sh: unknown part 'nosuch'"
}

@test "probit-fit.sh: the maximum likelihood probit through two points is their exact fit" {
	# Two RG@DI points: the fit passes through both, P = k/n at each.
	# 5000/10000 at 2 mm gives mu = 2 mm; 1587/10000 at 3 mm gives
	# (3 - 2)/Q^-1(0.1587) = 1.00018 mm (the normal quantile).  Allowed
	# 0.002 mm (the printed precision and the grid's step).  The
	# profile-likelihood interval holds the estimate.
	printf 'shape,process,rg,impacts_n,impacts_gt0\nexp,decouple,0.002,10000,5000\nexp,decouple,0.003,10000,1587\n' >"$BATS_TEST_TMPDIR/s.csv"
	run -0 sh "$TOP/examples/probit-fit.sh" "$BATS_TEST_TMPDIR/s.csv"
	[ "${#lines[@]}" -eq 2 ]
	assert_close "$(echo "$output" | csv_col mu_mm)" 2 0 0.002
	assert_close "$(echo "$output" | csv_col sigma_mm)" 1.00018 0 0.002
	[ "$(echo "$output" | csv_col n)" = 20000 ]
	awk -F, 'NR == 2 { exit !($6 < $5 && $5 < $7 && $9 < $8 && $8 < $10) }' <<<"$output"
	# BY: one fit a group of that column, named in the last field.
	printf 'shape,process,its-std,rg,impacts_n,impacts_gt0\nexp,decouple,0,0.002,10000,5000\nexp,decouple,0,0.003,10000,1587\nexp,decouple,0.005,0.002,10000,5000\nexp,decouple,0.005,0.004,10000,1587\n' >"$BATS_TEST_TMPDIR/by.csv"
	BY=its-std run -0 sh "$TOP/examples/probit-fit.sh" "$BATS_TEST_TMPDIR/by.csv"
	[ "${#lines[@]}" -eq 3 ]
	[ "$(echo "${lines[0]}" | awk -F, '{ print $NF }')" = by ]
	[ "$(echo "${lines[2]}" | awk -F, '{ print $NF }')" = its-std=0.005 ]
	# 1587/10000 at 4 mm: sigma (4 - 2)/1.00018 mm; allowed 0.004 mm.
	assert_close "$(echo "${lines[2]}" | awk -F, '{ print $8 }')" 1.99964 0 0.004
	BY=nosuch run -1 sh "$TOP/examples/probit-fit.sh" "$BATS_TEST_TMPDIR/by.csv"
	assert_output "probit-fit.sh: BY: no column nosuch"
	printf 'shape,rg\nexp,1\n' >"$BATS_TEST_TMPDIR/bad.csv"
	run -1 sh "$TOP/examples/probit-fit.sh" "$BATS_TEST_TMPDIR/bad.csv"
	assert_output "probit-fit.sh: need the columns rg, impacts_n, impacts_gt0"
}

@test "face-vibration.sh: one seed's face, difference and gap std, in millimetres" {
	# Shape only (one seed, 5-10 s): five fields; each std positive and
	# below 5 mm (measured 20-120 s, seeds 1-10: 0.23-0.79 mm,
	# doc/robustness.md); the difference at most the sum of the faces'.
	run -0 sh "$TOP/examples/face-vibration.sh" 1 5 10
	[ "${#lines[@]}" -eq 2 ]
	[ "${lines[0]}" = "seed,leader_face_mm,follower_face_mm,difference_mm,gap_mm" ]
	awk -F, 'NR == 2 { for (i = 2; i <= 5; i++) if (!($i > 0 && $i < 5)) exit 1
		exit !(NF == 5 && $4 <= $2 + $3) }' <<<"${lines[1]}"
}
