#!/usr/bin/env bats
# A catalogue of bad inputs: for every file or option a user can
# give, each tool either works or stops with a non-zero status (1: bad
# data or I/O, 2: bad usage) and a message that names the place
# (file:line: column) or the option.  Never a crash (status > 128), a
# hang (timeout), or "nan"/"inf" in the output.

setup() {
	load helper
	T="$BATS_TEST_TMPDIR"
	GH='t_s,gap_m,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3'
	TH='t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2'
}

# mk NAME TEXT: writes TEXT (printf format) to T/NAME.
mk() { printf "$2" >"$T/$1"; }

# ---- malformed CSV ----

@test "bad csv: unbalanced quote -> file:line where the quote opened: unterminated quoted field" {
	mk a.csv 'speed_kmh\n"80\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:2: unterminated quoted field (open to the end of the input)"
	mk g.csv "$GH"'\n0,1,0,0,0\n1,"1,0,0,0\n2,1,0,0,0\n'
	run -1 "$BIN/metrics" "$T/g.csv"
	assert_output "metrics: $T/g.csv:3: unterminated quoted field (open to the end of the input)"
	# after blank lines, and after a quoted field that spans two lines
	mk b.csv 'speed_kmh\n\n\n"80\n\n'
	run -1 "$BIN/d0calc" "$T/b.csv"
	assert_output "d0calc: $T/b.csv:4: unterminated quoted field (open to the end of the input)"
	mk h.csv "$GH"'\n0,1,0,0,0\n1,"a\nb",0,"0,0\n3,1,0,0,0\n'
	run -1 "$BIN/metrics" "$T/h.csv"
	assert_output "metrics: $T/h.csv:4: unterminated quoted field (open to the end of the input)"
}

@test "bad csv: a quote inside an unquoted field -> malformed quoting at its line" {
	mk a.csv "$GH"'\n0,1,0,0,0\n1,1x"y,0,0,0\n'
	run -1 "$BIN/metrics" "$T/a.csv"
	assert_output --regexp "^metrics: $T/a.csv:3: malformed quoting"
}

@test "bad csv: a ragged row (too few, too many fields) names its line" {
	mk a.csv 'speed_kmh,ws\n80,1\n90\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:3: expected 2 fields, found 1"
	mk b.csv "$GH"'\n0,1,0,0,0\n1,1,0,0,0,7\n'
	run -1 "$BIN/metrics" "$T/b.csv"
	assert_output "metrics: $T/b.csv:3: expected 5 fields, found 6"
}

@test "bad csv: a header only -> no data rows (d0calc, metrics, gapref --d0 -)" {
	mk a.csv 'speed_kmh\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:1: no data rows"
	mk g.csv "$GH"'\n'
	run -1 "$BIN/metrics" "$T/g.csv"
	assert_output "metrics: $T/g.csv:1: no data rows"
	run -1 "$BIN/gapref" --shape tanh --process couple --d0 - < <(printf 'd0_m\n')
	assert_output "gapref: <stdin>:1: no data rows"
}

@test "bad csv: a UTF-8 BOM before the header is accepted (not a column name)" {
	mk a.csv '\357\273\277speed_kmh\n80\n'
	run -0 "$BIN/d0calc" "$T/a.csv"
	[ "$(echo "$output" | csv_col d0_rounded_m)" = 34 ]
	mk g.csv '\357\273\277'"$GH"'\n0,1,2,0,0\n1,1,-3,0,0\n'
	run -0 "$BIN/metrics" "$T/g.csv"
	assert_line --index 1 '3,0,0'
}

@test "bad csv: binary bytes are refused with their place and the bytes themselves" {
	# Bytes 0xff 0xfe and control characters in a column name and in a
	# number field.  (Random bytes are the fuzz harnesses' job: fuzz/.)
	bytes=$'\377\376\001\002\033'
	printf '%s,x\n1,2\n' "$bytes" >"$T/h.bin"
	run -1 timeout 10 "$BIN/d0calc" "$T/h.bin"
	assert_output "d0calc: $T/h.bin:1: $bytes: unknown column (not a parameter)"
	run -1 timeout 10 "$BIN/metrics" "$T/h.bin"
	assert_output "metrics: $T/h.bin:1: t_s: missing column (neither a gapref nor a trainsim stream)"
	run -1 timeout 10 "$BIN/gapref" --shape exp --process couple --d0 - <"$T/h.bin"
	assert_output 'gapref: <stdin>:1: d0_m: missing column (nor d0_rounded_m)'
	printf 'speed_kmh\n%s\n' "$bytes" >"$T/n.bin"
	run -1 timeout 10 "$BIN/d0calc" "$T/n.bin"
	assert_output "d0calc: $T/n.bin:2: speed_kmh: not a number: '$bytes'"
	printf '%s\n0,1,%s,0,0\n' "$GH" "$bytes" >"$T/g.bin"
	run -1 timeout 10 "$BIN/metrics" "$T/g.bin"
	assert_output "metrics: $T/g.bin:2: gap_rate_mps: not a number: '$bytes'"
}

@test "bad csv: a NUL byte in a field -> file:line: NUL byte in field" {
	mk a.csv 'speed_kmh\n80\n8\0000\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:3: NUL byte in field"
	mk g.csv "$GH"'\n0,1,0\000,0,0\n'
	run -1 "$BIN/metrics" "$T/g.csv"
	assert_output "metrics: $T/g.csv:2: NUL byte in field"
}

@test "bad csv: a 1 MB field is refused at its line, not buffered" {
	{ printf '%s\n0,1,' "$GH"; head -c 1048576 /dev/zero | tr '\0' 7; printf ',0,0\n'; } >"$T/g.csv"
	run -1 "$BIN/metrics" "$T/g.csv"
	assert_output "metrics: $T/g.csv:2: field longer than 65536 bytes"
	{ printf 'speed_kmh\n'; head -c 1048576 /dev/zero | tr '\0' 8; printf '\n'; } >"$T/a.csv"
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:2: field longer than 65536 bytes"
}

@test "bad csv: a million columns are refused at the header" {
	awk 'BEGIN { for (i = 1; i <= 1000000; i++) printf "c%d%s", i, i < 1000000 ? "," : "\n" }' >"$T/wide.csv"
	for t in d0calc metrics; do
		run -1 "$BIN/$t" "$T/wide.csv"
		assert_output "$t: $T/wide.csv:1: more than 4096 fields in a row"
	done
}

@test "bad csv: CRLF line ends are accepted, the numbers unchanged" {
	mk g.csv "$GH"'\r\n0,1,2,0,0\r\n1,1,-3,0.5,0\r\n'
	run -0 "$BIN/metrics" "$T/g.csv"
	assert_output $'max_gap_rate_mps,max_gap_acc_mps2,max_gap_jerk_mps3\n3,0.5,0'
}

# ---- empty, missing, unreadable operands ----

@test "bad file: an empty file or empty stdin -> empty input (no header)" {
	: >"$T/e.csv"
	run -1 "$BIN/d0calc" "$T/e.csv"
	assert_output "d0calc: $T/e.csv: empty input (no header)"
	run -1 "$BIN/metrics" </dev/null
	assert_output 'metrics: <stdin>: empty input (no header)'
	run -1 "$BIN/gapref" --shape tanh --process couple --d0 - </dev/null
	assert_output 'gapref: <stdin>: empty input (no header)'
}

@test "bad file: a missing file is named with the system's reason" {
	run -1 "$BIN/d0calc" "$T/none.csv"
	assert_output "d0calc: $T/none.csv: No such file or directory"
	run -1 "$BIN/metrics" "$T/none.csv"
	assert_output "metrics: $T/none.csv: No such file or directory"
	run -1 "$BIN/trainsim" --train coupled --track "$T/none.csv"
	assert_output "trainsim: $T/none.csv: No such file or directory"
}

@test "bad file: a directory as operand -> read error: Is a directory" {
	run -1 "$BIN/d0calc" "$T"
	assert_output "d0calc: $T: read error: Is a directory"
	run -1 "$BIN/metrics" "$T"
	assert_output "metrics: $T: read error: Is a directory"
	run -1 "$BIN/trainsim" --train coupled --consist "$T"
	assert_output "trainsim: $T: read error: Is a directory"
}

@test "bad file: an unreadable file -> read error (root reads mode 000: /proc/self/mem)" {
	# The tests run as root, for whom chmod 000 changes nothing; reading
	# /proc/self/mem at offset 0 fails with EIO for anyone.
	run -1 "$BIN/d0calc" /proc/self/mem
	assert_output 'd0calc: /proc/self/mem: read error: Input/output error'
	run -1 "$BIN/metrics" /proc/self/mem
	assert_output 'metrics: /proc/self/mem: read error: Input/output error'
	run -1 "$BIN/trainsim" --train coupled --vehicle /proc/self/mem
	assert_output 'trainsim: /proc/self/mem: read error: Input/output error'
}

@test "bad file: two operands are bad usage" {
	: >"$T/e.csv"
	run -2 "$BIN/d0calc" "$T/e.csv" "$T/e.csv"
	assert_line --index 0 "d0calc: $T/e.csv: extra operand"
	run -2 "$BIN/metrics" "$T/e.csv" "$T/e.csv"
	assert_line --index 0 "metrics: $T/e.csv: extra operand"
	run -2 "$BIN/gapref" --shape tanh --process couple "$T/e.csv"
	assert_line --index 0 "gapref: $T/e.csv: extra operand"
}

# ---- wrong types, non-finite and extreme numbers ----

@test "bad number: text, hex, a decimal comma, blanks -> not a number with column" {
	# (Blanks around an unquoted field are trimmed by libcsv; quoted,
	# they are part of the field and refused.)
	# Each case: the field as written, then the field as the message
	# quotes it (without the CSV quotes).
	while IFS='|' read -r v shown; do
		mk a.csv "speed_kmh\n$v\n"
		run -1 "$BIN/d0calc" "$T/a.csv"
		assert_output "d0calc: $T/a.csv:2: speed_kmh: not a number: '$shown'"
	done <<-'CASES'
	abc|abc
	0x50|0x50
	"80,5"|80,5
	" 80"| 80
	"80 "|80 
	8e|8e
	1..2|1..2
	CASES
	mk a.csv 'speed_kmh\n""\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:2: speed_kmh: empty field: ''"
}

@test "bad number: nan, inf, -inf, 1e999 -> not finite / not a number, never echoed out" {
	for v in nan NaN inf -inf Infinity 1e999 -1e999; do
		mk g.csv "$GH\n0,1,$v,0,0\n"
		run -1 "$BIN/metrics" "$T/g.csv"
		assert_output "metrics: $T/g.csv:2: gap_rate_mps: not finite: '$v'"
	done
}

@test "bad number: an empty field where a number is needed -> empty field" {
	mk g.csv "$GH"'\n0,1,,0,0\n'
	run -1 "$BIN/metrics" "$T/g.csv"
	assert_output "metrics: $T/g.csv:2: gap_rate_mps: empty field: ''"
	mk t.csv "$TH"'\n0,1,,0,0\n'
	run -1 "$BIN/metrics" "$T/t.csv"
	assert_output "metrics: $T/t.csv:2: coupled: empty field: ''"
}

@test "bad number: denormal and huge finite values pass through exactly" {
	mk g.csv "$GH"'\n0,1,4.9406564584124654e-324,0,0\n1,1,-1.7976931348623157e+308,0,0\n'
	run -0 "$BIN/metrics" "$T/g.csv"
	assert_line --index 1 '1.7976931348623157e+308,0,0'
}

@test "bad number: out-of-range parameters in a d0calc file name line and column" {
	mk a.csv 'speed_kmh,ab_mps2\n80,1\n80,0\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:3: ab_mps2: must be greater than 0: '0'"
	mk b.csv 'speed_kmh,es_mps\n1,5\n'
	run -1 "$BIN/d0calc" "$T/b.csv"
	assert_output "d0calc: $T/b.csv:2: es_mps: must be less than the speed in m/s: '5'"
	mk c.csv 'speed_kmh\n-80\n'
	run -1 "$BIN/d0calc" "$T/c.csv"
	assert_output "d0calc: $T/c.csv:2: speed_kmh: must be greater than 0: '-80'"
}

@test "bad number: coupled must be 0 or 1" {
	for v in 2 0.5 -1; do
		mk t.csv "$TH\n0,1,$v,0,0\n"
		run -1 "$BIN/metrics" "$T/t.csv"
		assert_output "metrics: $T/t.csv:2: coupled: must be 0 or 1: '$v'"
	done
}

@test "bad number: a d0 stream with d0 <= 0 is refused by gapref --d0 -" {
	run -1 "$BIN/gapref" --shape tanh --process couple --d0 - < <(printf 'd0_m\n0\n')
	assert_output "gapref: <stdin>:2: d0_m: must be greater than 0: '0'"
	run -1 "$BIN/gapref" --shape tanh --process couple --d0 - < <(printf 'd0_rounded_m\n-3\n')
	assert_output "gapref: <stdin>:2: d0_rounded_m: must be greater than 0: '-3'"
}

# ---- columns ----

@test "bad columns: a duplicate column name is refused at line 1" {
	mk a.csv 'speed_kmh,speed_kmh\n80,80\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:1: speed_kmh: duplicate column name"
	mk g.csv 't_s,gap_m,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3,t_s\n0,1,0,0,0,0\n'
	run -1 "$BIN/metrics" "$T/g.csv"
	assert_output "metrics: $T/g.csv:1: t_s: duplicate column name"
}

@test "bad columns: an empty column name is refused" {
	mk a.csv 'speed_kmh,\n80,1\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:1: empty column name (column 2)"
}

@test "bad columns: a missing required column is named" {
	mk g.csv 't_s,gap_m,gap_rate_mps,gap_acc_mps2\n0,1,0,0\n'
	run -1 "$BIN/metrics" "$T/g.csv"
	assert_output "metrics: $T/g.csv:1: gap_jerk_mps3: missing column (neither a gapref nor a trainsim stream)"
	mk t.csv 't_s,gap_m,coupled,f1_acc_mps2\n0,1,0,0\n'
	run -1 "$BIN/metrics" "$T/t.csv"
	assert_output "metrics: $T/t.csv:1: end_coupler_force_N: missing column (a trainsim stream needs it)"
	run -1 "$BIN/gapref" --shape tanh --process couple --d0 - < <(printf 'speed_kmh\n80\n')
	assert_output "gapref: <stdin>:1: d0_m: missing column (nor d0_rounded_m)"
}

@test "bad columns: an unknown column in a d0calc file is named" {
	mk a.csv 'speed_kmh,spede_kmh\n80,80\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_output "d0calc: $T/a.csv:1: spede_kmh: unknown column (not a parameter)"
}

# ---- time ----

@test "bad time: a repeated time is refused at its line" {
	mk g.csv "$GH"'\n0,1,0,0,0\n0.5,1,0,0,0\n0.5,1,0,0,0\n'
	run -1 "$BIN/metrics" "$T/g.csv"
	assert_output "metrics: $T/g.csv:4: t_s: time does not increase: '0.5'"
}

@test "bad time: a time going backwards is refused (gapref and trainsim streams)" {
	mk g.csv "$GH"'\n1,1,0,0,0\n0,1,0,0,0\n'
	run -1 "$BIN/metrics" "$T/g.csv"
	assert_output "metrics: $T/g.csv:3: t_s: time does not increase: '0'"
	mk t.csv "$TH"'\n0,1,0,0,0\n2,1,0,0,0\n1,1,1,0,0\n'
	run -1 "$BIN/metrics" "$T/t.csv"
	assert_output "metrics: $T/t.csv:4: t_s: time does not increase: '1'"
}

# ---- options: d0calc ----

@test "bad option d0calc: a missing value names the option" {
	for o in --speed-kmh --at --ws --round --precision; do
		run -2 "$BIN/d0calc" "$o"
		assert_line --index 0 "d0calc: $o: missing value"
	done
}

@test "bad option d0calc: malformed values name the option and the value" {
	for v in abc nan inf 1e999 0x10 '' 1,5; do
		run -2 "$BIN/d0calc" --speed-kmh "$v"
		assert_line --index 0 "d0calc: --speed-kmh: not a finite number: '$v'"
	done
}

@test "bad option d0calc: out-of-range values" {
	run -2 "$BIN/d0calc" --at 0
	assert_line --index 0 "d0calc: --at: must be greater than 0: '0'"
	run -2 "$BIN/d0calc" --ed -1
	assert_line --index 0 "d0calc: --ed: must be at least 0: '-1'"
	run -2 "$BIN/d0calc" --speed-kmh 0.5 --es 1
	assert_line --index 0 "d0calc: --es: must be less than the speed in m/s: '1'"
	for p in 0 18 -3; do
		run -2 "$BIN/d0calc" --precision "$p"
		assert_line --index 0 "d0calc: --precision: must be in [1, 17]: '$p'"
	done
	run -2 "$BIN/d0calc" --precision 1.5
	assert_line --index 0 "d0calc: --precision: not a whole number: '1.5'"
}

@test "bad option d0calc: an unknown option; a repeated option: the last wins" {
	# --speed abbreviates --speed-kmh (getopt_long), which needs a value.
	run -2 "$BIN/d0calc" --speed
	assert_line --index 0 'd0calc: --speed: missing value'
	run -2 "$BIN/d0calc" --bogus
	assert_line --index 0 'd0calc: --bogus: unknown option'
	run -0 "$BIN/d0calc" --speed-kmh 80 --speed-kmh 120
	[ "$(echo "$output" | csv_col speed_kmh)" = 120 ]
}

# ---- options: gapref ----

@test "bad option gapref: --shape and --process missing, unknown, without value" {
	run -2 "$BIN/gapref" --process couple
	assert_line --index 0 'gapref: --shape: missing (one of tanh, exp)'
	run -2 "$BIN/gapref" --shape tanh
	assert_line --index 0 'gapref: --process: missing (one of couple, decouple)'
	run -2 "$BIN/gapref" --shape sine --process couple
	assert_line --index 0 "gapref: --shape: unknown value (one of tanh, exp): 'sine'"
	run -2 "$BIN/gapref" --shape tanh --process merge
	assert_line --index 0 "gapref: --process: unknown value (one of couple, decouple): 'merge'"
	run -2 "$BIN/gapref" --process couple --shape
	assert_line --index 0 'gapref: --shape: missing value'
}

@test "bad option gapref: malformed and non-positive numbers name the option" {
	for o in --d0 --hr --tm --dt; do
		run -2 "$BIN/gapref" --shape tanh --process couple "$o" abc
		assert_line --index 0 "gapref: $o: not a finite number: 'abc'"
		run -2 "$BIN/gapref" --shape tanh --process couple "$o" 0
		assert_line --index 0 "gapref: $o: must be greater than 0: '0'"
	done
	for o in --pre --post; do
		run -2 "$BIN/gapref" --shape tanh --process couple "$o" -1
		assert_line --index 0 "gapref: $o: must be at least 0: '-1'"
	done
}

@test "bad option gapref: options of the other shape, and the exp closure" {
	run -2 "$BIN/gapref" --shape tanh --process couple --amax 1
	assert_line --index 0 "gapref: --amax: only for --shape exp: '1'"
	run -2 "$BIN/gapref" --shape exp --process couple --hr 0.2
	assert_line --index 0 "gapref: --hr: only for --shape tanh: '0.2'"
	run -2 "$BIN/gapref" --shape exp --process couple --tm 10
	assert_line --index 0 --partial "gapref: --tm: must be greater than 10 for --shape exp"
	run -2 "$BIN/gapref" --shape exp --process couple --d0 30 --amax 1 --tm 40
	assert_line --index 0 --partial 'gapref: --d0, --amax, --tm: give at most two'
}

@test "bad option gapref: a --dt too small for the duration is refused, not run" {
	run -2 timeout 10 "$BIN/gapref" --shape tanh --process couple --dt 1e-300
	assert_output --partial "gapref: --dt: too small for a duration of 180 s: '1e-300'"
	run -2 timeout 10 "$BIN/gapref" --shape tanh --process couple --pre 1e300
	assert_output --partial 'gapref: --dt: too small'
}

@test "bad option gapref: unknown option, extra operand, precision" {
	run -2 "$BIN/gapref" --shape tanh --process couple --bogus
	assert_line --index 0 'gapref: --bogus: unknown option'
	run -2 "$BIN/gapref" --shape tanh --process couple --precision 0
	assert_line --index 0 "gapref: --precision: must be in [1, 17]: '0'"
}

# ---- options: metrics ----

@test "bad option metrics: --label malformed, duplicate, a metric's name" {
	run -2 "$BIN/metrics" --label
	assert_line --index 0 'metrics: --label: missing value'
	run -2 "$BIN/metrics" --label novalue
	assert_line --index 0 "metrics: --label: not key=value: 'novalue'"
	run -2 "$BIN/metrics" --label =x
	assert_line --index 0 "metrics: --label: not key=value: '=x'"
	run -2 "$BIN/metrics" --label 9a=x
	assert_line --index 0 "metrics: --label: key must start with a letter: '9a=x'"
	run -2 "$BIN/metrics" --label a-b=x
	assert_line --index 0 "metrics: --label: key may hold only letters, digits, '_' and '.': 'a-b=x'"
	run -2 "$BIN/metrics" --label a=1 --label a=2
	assert_line --index 0 "metrics: --label: duplicate key: 'a=2'"
	run -2 "$BIN/metrics" --label max_gap_rate_mps=1
	assert_line --index 0 "metrics: --label: key is a metric's column: 'max_gap_rate_mps=1'"
}

@test "bad option metrics: --label too long, too many" {
	run -2 "$BIN/metrics" --label "k=$(head -c 300 /dev/zero | tr '\0' v)"
	assert_line --index 0 --partial 'metrics: --label: label too long:'
	args=()
	for i in $(seq 1 65); do args+=(--label "k$i=$i"); done
	run -2 "$BIN/metrics" "${args[@]}"
	assert_line --index 0 "metrics: --label: more than 64 labels: 'k65=65'"
}

@test "bad option metrics: --jerk-cutoff out of range or malformed" {
	run -2 "$BIN/metrics" --jerk-cutoff 0
	assert_line --index 0 "metrics: --jerk-cutoff: must be in (0, 1000000000]: '0'"
	run -2 "$BIN/metrics" --jerk-cutoff 10Hz
	assert_line --index 0 "metrics: --jerk-cutoff: not a finite number: '10Hz'"
	run -2 "$BIN/metrics" --jerk-cutoff
	assert_line --index 0 'metrics: --jerk-cutoff: missing value'
}

# ---- options: trainsim ----

@test "bad option trainsim: choices and whole numbers" {
	run -2 "$BIN/trainsim" --train coupled --model 3d
	assert_line --index 0 "trainsim: --model: unknown value (one of 2d, lumped): '3d'"
	run -2 "$BIN/trainsim" --train triple
	assert_line --index 0 --regexp "^trainsim: --train: unknown value \(one of .*single.*\): 'triple'$"
	run -2 "$BIN/trainsim" --train coupled --cars 0
	assert_line --index 0 "trainsim: --cars: must be in [1, 100000]: '0'"
	run -2 "$BIN/trainsim" --train coupled --cars 2.5
	assert_line --index 0 "trainsim: --cars: not a whole number: '2.5'"
	run -2 "$BIN/trainsim" --train coupled --seed -1
	assert_line --index 0 "trainsim: --seed: not a non-negative whole number: '-1'"
	run -2 "$BIN/trainsim" --train coupled --seed 18446744073709551616
	assert_line --index 0 "trainsim: --seed: not a non-negative whole number: '18446744073709551616'"
}

@test "bad option trainsim: numbers out of range or malformed" {
	run -2 "$BIN/trainsim" --train coupled --speed-kmh 401
	assert_line --index 0 "trainsim: --speed-kmh: must be in (5, 400]: '401'"
	run -2 "$BIN/trainsim" --train coupled --dt 0
	assert_line --index 0 --regexp "^trainsim: --dt: must be in \(0, 0\.1[0-9]*\]: '0'$"
	run -2 "$BIN/trainsim" --train coupled --rate -5
	assert_line --index 0 --regexp "^trainsim: --rate: must be in \(0, .*\]: '-5'$"
	run -2 "$BIN/trainsim" --train coupled --duration nan
	assert_line --index 0 "trainsim: --duration: not a finite number: 'nan'"
	run -2 "$BIN/trainsim" --train coupled --gap-m -1
	assert_line --index 0 --regexp "^trainsim: --gap-m: must be in \[0, .*\]: '-1'$"
	run -2 "$BIN/trainsim" --release-span -0.1
	assert_line --index 0 "trainsim: --release-span: must be in [0, 1000]: '-0.1'"
	run -2 "$BIN/trainsim" --release-blend inf
	assert_line --index 0 "trainsim: --release-blend: not a finite number: 'inf'"
}

@test "bad option trainsim: --set unknown key, not a number, not key=value" {
	run -2 "$BIN/trainsim" --train coupled --set trailer.body_mass_kg=heavy
	assert_line --index 0 "trainsim: --set: not a number: 'trailer.body_mass_kg=heavy'"
	run -2 "$BIN/trainsim" --train coupled --set no.such_kg=1
	assert_line --index 0 "trainsim: --set: unknown parameter: 'no.such_kg'"
	run -2 "$BIN/trainsim" --train coupled --set trailer.body_mass_kg=-5
	assert_line --index 0 "trainsim: --set: trailer.body_mass_kg: must be > 0: '-5'"
	# Quoted as typed, not as the double reads back ('-5').
	run -2 "$BIN/trainsim" --train coupled --set trailer.body_mass_kg=-5.00
	assert_line --index 0 "trainsim: --set: trailer.body_mass_kg: must be > 0: '-5.00'"
	run -2 "$BIN/trainsim" --train coupled --set nosuch=1
	assert_line --index 0 "trainsim: --set: unknown parameter: 'nosuch'"
	# Each value valid, the set inconsistent: --set's fault, a usage error;
	# the same inconsistency from a vehicle file is bad data (status 1).
	run -2 "$BIN/trainsim" --train coupled --set irregularity.step_m=100
	assert_line --index 0 "trainsim: --set: parameters: irregularity.step_m must be at most lambda_min_m/4"
	mk veh.csv 'parameter,value\nirregularity.step_m,100\n'
	run -1 "$BIN/trainsim" --train coupled --vehicle "$T/veh.csv"
	assert_line --index 0 "trainsim: parameters: irregularity.step_m must be at most lambda_min_m/4"
	run -1 "$BIN/trainsim" --train coupled --vehicle "$T/veh.csv" --set trailer.body_mass_kg=30000
	assert_line --index 0 "trainsim: parameters: irregularity.step_m must be at most lambda_min_m/4"
	run -2 "$BIN/trainsim" --train coupled --set mass
	assert_line --index 0 "trainsim: --set: not key=value: 'mass'"
	run -2 "$BIN/trainsim" --train coupled --set =1
	assert_line --index 0 "trainsim: --set: not key=value: '=1'"
}

@test "bad option trainsim: an operand is bad usage" {
	run -2 "$BIN/trainsim" --train coupled extra
	assert_line --index 0 "trainsim: extra: extra operand"
}

# ---- trainsim's files ----

# bad_files CMD...: for each line "OPTION|NAME|CONTENT|MESSAGE" of standard
# input, writes CONTENT (a printf format) to $T/NAME, runs CMD... OPTION
# $T/NAME and expects exit 1 with MESSAGE as the whole output, @ standing
# for the file's path.
bad_files() {
	local opt name content msg
	while IFS='|' read -r opt name content msg; do
		mk "$name" "$content"
		echo "case: $opt $name"
		run -1 "$@" "$opt" "$T/$name"
		assert_output "${msg//@/$T/$name}"
	done
}

@test "bad file trainsim: track positions, radius, grade, columns, length" {
	bad_files "$BIN/trainsim" --train coupled <<'EOF'
--track|tr1.csv|x_m,grade_permille,radius_m\n0,0,0\n0,1,0\n|trainsim: @:3: x_m: positions must increase: '0'
--track|tr2.csv|x_m,grade_permille,radius_m\n0,0,0\n3000,1,0\n2000,0,0\n20000,0,0\n|trainsim: @:4: x_m: positions must increase: '2000'
--track|tr3.csv|x_m,grade_permille,radius_m\n0,0,0\n10,1,-5\n|trainsim: @:3: radius_m: radius must be 0 (straight) or positive: '-5'
--track|tr4.csv|x_m,grade_permille,radius_m\n0,0,0\n3000,1,50\n20000,0,0\n|trainsim: @:3: radius_m: radius below 100 m (0 means straight): '50'
--track|tr5.csv|x_m,grade_permille,radius_m\n0,1e308,0\n1e5,0,0\n|trainsim: @:2: grade_permille: gradient beyond +-100 per mille: '1e308'
--track|tr6.csv|x_m,grade_permille\n0,0\n|trainsim: @:1: radius_m: missing column
--track|tr7.csv|x_m,grade_permille,radius_m\n0,0,0\n|trainsim: @: a track needs at least two rows (start and end)
EOF
	mk short.csv 'x_m,grade_permille,radius_m\n0,0,0\n8000,0,0\n'
	run -1 "$BIN/trainsim" --train single --track "$T/short.csv" --duration 180
	assert_output "trainsim: $T/short.csv: track ends at 8000 m; the run needs it up to 9500.0 m (start + 1.1*speed*duration + 100 m): track shorter than the run; at this start and speed a duration of at most 118.6 s fits; at this duration and speed a start of at most 3500.0 m fits"
	# the duration it names fits, and 0.1 s more does not: (8000 - 100 - 5000) / (1.1 * 80 / 3.6)
	run -0 "$BIN/trainsim" --train single --track "$T/short.csv" --duration 118.6 --rate 1
	assert_success
	run -1 "$BIN/trainsim" --train single --track "$T/short.csv" --duration 118.7 --rate 1
	assert_output --partial "track shorter than the run"
	# so does the start it names (8000 - 100 - 1.1 * 80 / 3.6 * 180), and 0.1 m more does not
	run -0 "$BIN/trainsim" --train single --track "$T/short.csv" --duration 180 --start-m 3500 --rate 1
	run -1 "$BIN/trainsim" --train single --track "$T/short.csv" --duration 180 --start-m 3500.1 --rate 1
	assert_output --partial "a start of at most 3500.0 m fits"
	# and a start too near the track's beginning names the start that fits
	run -1 "$BIN/trainsim" --train single --track "$T/short.csv" --start-m 100 --duration 1
	assert_output "trainsim: $T/short.csv: track starts at 0 m; the train at t = 0 needs it from -54.0 m (start 100 m minus its length and 10 m): a start of at least 154.0 m fits"
	run -0 "$BIN/trainsim" --train single --track "$T/short.csv" --start-m 154 --duration 1
	assert_success
}

@test "bad file trainsim: consist numbering, type, resistance, no cars, no motor" {
	bad_files "$BIN/trainsim" --train coupled <<'EOF'
--consist|c1.csv|car,type,aero_Ns2pm2\n1,motor,1\n3,motor,1\n|trainsim: @:3: car: cars must be numbered 1, 2, ... in order: '3'
--consist|c2.csv|car,type,aero_Ns2pm2\n1,boat,1\n|trainsim: @:2: type: must be trailer or motor: 'boat'
--consist|c3.csv|car,type,aero_Ns2pm2\n1,trailer,3\n2,trailer,-1\n|trainsim: @:3: aero_Ns2pm2: must be >= 0: '-1'
--consist|c4.csv|car,type,aero_Ns2pm2\n|trainsim: @: no cars
--consist|c5.csv|car,type,aero_Ns2pm2\n1,trailer,1\n|trainsim: consist: every train needs at least one motor car
EOF
}

@test "bad file trainsim: vehicle files: missing column, empty field, bad value, unknown parameter" {
	bad_files "$BIN/trainsim" --train coupled <<'EOF'
--vehicle|v1.csv|parameter\nmotor.body_mass_kg\n|trainsim: @:1: value: missing column
--vehicle|v2.csv|parameter,value\nmotor.body_mass_kg,\n|trainsim: @:2: value: empty field: ''
--vehicle|v3.csv|parameter,value\ntrailer.wheel_radius_m,0.43\nmotor.body_mass_kg,-32000\n|trainsim: @:3: value: must be > 0: '-32000'
--vehicle|v4.csv|parameter,value\nno.such_kg,1\n|trainsim: @:2: parameter: unknown parameter: 'no.such_kg'
EOF
}

# ---- outputs are never non-finite ----

@test "bad number: extreme but valid inputs never put nan or inf in an output" {
	run -0 "$BIN/d0calc" --speed-kmh 1e-3 --es 0 --round 1e-300
	refute_output --regexp '(nan|inf)'
	run ! "$BIN/gapref" --shape tanh --process couple --hr 1e308
	refute_output --regexp '(^|,)-?(nan|inf)(,|$)'
	(( status < 128 ))
}

@test "bad number: parameters so large that d0 would overflow name the row or the options" {
	# Found by fuzz/d0calc_fuzz.c: the message was only "refusing to write
	# a non-finite value (inf) in field 14".  Now every parameter has an
	# upper bound (speed 1000 km/h, the rest 1e6) under which Eqs 2-4 stay
	# finite, and the bound is what the message names.
	run -2 "$BIN/d0calc" --ws 1e308
	assert_line --index 0 "d0calc: --ws: must be at most 1e6: '1e308'"
	run -2 "$BIN/d0calc" --speed-kmh 1e308
	assert_line --index 0 "d0calc: --speed-kmh: must be at most 1000 (km/h): '1e308'"
	mk a.csv 'ws\n1.3\n1e308\n'
	run -1 "$BIN/d0calc" "$T/a.csv"
	assert_line --index 0 --partial 'd0calc: '"$T"'/a.csv:3: ws: must be at most 1e6'
	refute_output --regexp '(nan|inf)'
}

@test "bad file trainsim: a gap reference without its columns, repeated time, too short, empty" {
	mk r1.csv 't_s,gap_m\n0,30\n1,29\n'
	run -1 "$BIN/trainsim" --model lumped "$T/r1.csv"
	assert_output --regexp "^trainsim: $T/r1.csv:1: gap_rate_mps: missing column"
	mk r3.csv "$GH"'\n0,30,0,0,0\n0,29,0,0,0\n'
	run -1 "$BIN/trainsim" --model lumped "$T/r3.csv"
	assert_output "trainsim: $T/r3.csv:3: t_s: time does not increase: '0'"
	mk r5.csv "$GH"'\n0,30,0,0,0\n'
	run -1 "$BIN/trainsim" --model lumped "$T/r5.csv"
	assert_output "trainsim: $T/r5.csv: the reference needs at least two rows"
	run -1 "$BIN/trainsim" --model lumped </dev/null
	assert_output 'trainsim: <stdin>: empty input (no header)'
	run -2 "$BIN/trainsim" --model lumped "$T/r3.csv" "$T/r5.csv"
	assert_line --index 0 "trainsim: $T/r5.csv: extra operand"
}

@test "bad option trainsim: unknown option and missing value name the option, not the path" {
	run -2 "$BIN/trainsim" --bogus
	assert_line --index 0 "trainsim: --bogus: unknown option"
	run -2 "$BIN/trainsim" --rg
	assert_line --index 0 "trainsim: --rg: missing value"
}
