#!/usr/bin/env bats
# Regressions for what fuzzing (fuzz/run.sh) found in the CSV layer; each
# input is also a seed in fuzz/corpus/csvio/finding-*.

setup() {
	load helper
	CAT="$TBIN/csvcat"
}

@test "fuzz finding: a one-column row with an empty field survives a round trip" {
	# Written as a blank line it was skipped by the reader: a row lost.
	run -0 bash -c 'printf "a\n\"\"\n1\n" | "$1" | "$1"' _ "$CAT"
	assert_output $'a\n""\n1'
	run -0 bash -c 'printf "a\n\"\"\n\"\"\n" | "$1" | "$1" | wc -l' _ "$CAT"
	assert_output 3
}

@test "fuzz finding: a lone CR ends a line in messages as it ends a record" {
	run -1 "$CAT" -n < <(printf 'a\r1\rb\r')
	assert_output "csvcat: <stdin>:3: a: not a number: 'b'"
	run -1 "$CAT" -n < <(printf 'a\r\n1\r\nb\r\n')
	assert_output "csvcat: <stdin>:3: a: not a number: 'b'"
	run -1 "$CAT" < <(printf 'a,b\n"x\r\ny",1\r\n\r3\n')
	assert_output "csvcat: <stdin>:5: expected 2 fields, found 1"
}

@test "fuzz finding: a field that starts with a byte-order mark is quoted" {
	# Unquoted, the reader took it for the file's BOM and dropped it.
	run -0 bash -c 'printf "\357\273\277\357\273\277a\n1\n" | "$1" | "$1"' _ "$CAT"
	assert_output "$(printf '"\357\273\277a"\n1')"
}
