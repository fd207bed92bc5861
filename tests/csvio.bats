#!/usr/bin/env bats
# The CSV layer (lib/csvio.c) through its test driver csvcat.

setup() {
	load helper
	CAT="$TBIN/csvcat"
}

@test "csvio: CRLF and quoted fields are read, written back per RFC 4180" {
	run -0 "$CAT" < <(printf 'a,b\r\n1,2\r\n"x,y","q""z"\n')
	assert_output $'a,b\n1,2\n"x,y","q""z"'
}

@test "csvio: a UTF-8 byte-order mark before the header is skipped" {
	run -0 "$CAT" -n < <(printf '\xef\xbb\xbfa,b\n1,2\n')
	assert_line --index 0 'a,b'
}

@test "csvio: a quoted field may span lines; the next row's line is right" {
	run -1 "$CAT" -n < <(printf 'a,b\n1,"2\n"\n3,x\n')
	assert_output 'csvcat: <stdin>:2: b: not a number: '"'"'2'$'\n'"'"''
	run -1 "$CAT" < <(printf 'a,b\n1,"2\n3"\n4\n')
	assert_output 'csvcat: <stdin>:4: expected 2 fields, found 1'
}

@test "csvio: ragged row, NUL byte, bad quotes: file:line and reason" {
	run -1 "$CAT" < <(printf 'a,b\n1,2\n3\n')
	assert_output 'csvcat: <stdin>:3: expected 2 fields, found 1'
	run -1 "$CAT" < <(printf 'a,b\n1,2\n\n4,x\0y\n')
	assert_output 'csvcat: <stdin>:4: NUL byte in field'
	run -1 "$CAT" < <(printf 'a,b\n1,a"b\n')
	assert_output --partial '<stdin>:2: malformed quoting'
	run -1 "$CAT" < <(printf 'a,b\n1,"ab\n')
	assert_output --partial 'unterminated quoted field'
}

@test "csvio: header problems: empty input, duplicate, empty name, missing" {
	run -1 "$CAT" < /dev/null
	assert_output 'csvcat: <stdin>: empty input (no header)'
	run -1 "$CAT" < <(printf 'a,a\n1,2\n')
	assert_output 'csvcat: <stdin>:1: a: duplicate column name'
	run -1 "$CAT" < <(printf 'a,,c\n1,2,3\n')
	assert_output --partial 'empty column name'
	run -1 "$CAT" -c zz < <(printf 'a,b\n1,2\n')
	assert_output 'csvcat: <stdin>:1: zz: missing column'
}

@test "csvio: numbers are strict: nan, inf, hex, trailing text, empty" {
	for v in nan inf -inf 0x10 1.5abc 1e999 '"1,5"'; do
		run -1 "$CAT" -n < <(printf 'a\n%s\n' "$v")
		assert_output --partial "<stdin>:2: a: "
	done
	run -1 "$CAT" -n < <(printf 'a\nnan\n')
	assert_output "csvcat: <stdin>:2: a: not finite: 'nan'"
	run -1 "$CAT" -n < <(printf 'a,b\n1,\n')
	assert_output "csvcat: <stdin>:2: b: empty field: ''"
}

@test "csvio: oversized field and too many columns are refused, not buffered" {
	run -1 "$CAT" < <(printf 'a\n'; head -c 1048576 /dev/zero | tr '\0' x; printf '\n')
	assert_output 'csvcat: <stdin>:2: field longer than 65536 bytes'
	run -1 "$CAT" < <(seq 1 100000 | sed 's/^/c/' | paste -sd, -)
	assert_output 'csvcat: <stdin>:1: more than 4096 fields in a row'
}

@test "csvio: %.17g output round-trips and equals printf's bytes (3e6 values)" {
	# Source: csvio_format_number must equal snprintf("%.17g") exactly.
	run -0 "$TBIN/fmtcheck" 3000000 12345
	assert_output '3000000 values, 0 differ from %.17g, 0 fail to round-trip'
}

@test "csvio: numbers survive a read-write round trip bit for bit" {
	printf 'x\n0.1\n-2.5e-300\n4.9406564584124654e-324\n1.7976931348623157e+308\n123456789012345678\n' > "$BATS_TEST_TMPDIR/in.csv"
	run -0 "$CAT" -n "$BATS_TEST_TMPDIR/in.csv"
	assert_output $'x\n0.10000000000000001\n-2.5e-300\n4.9406564584124654e-324\n1.7976931348623157e+308\n1.2345678901234568e+17'
}

@test "csvio: a full disk is an error, exit 1" {
	run -1 bash -c 'printf "a\n1\n" | "$1" -n > /dev/full' _ "$CAT"
	assert_output --partial 'write error: No space left on device'
}

@test "csvio: unreadable operand and directory operand" {
	run -1 "$CAT" /nonexistent/file.csv
	assert_output 'csvcat: /nonexistent/file.csv: No such file or directory'
	run -1 "$CAT" /
	assert_output --partial 'csvcat: /: '
}
