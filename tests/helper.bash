# Common setup for every tests/*.bats file: `load helper` in setup().
# The binaries under test come from $DYNCOUPLE_BIN (make check sets it;
# by default ../bin), test programs from $DYNCOUPLE_TBIN.
export LC_ALL=C
bats_require_minimum_version 1.5.0
TOP="$(cd "$BATS_TEST_DIRNAME/.." && pwd)"
BIN="${DYNCOUPLE_BIN:-$TOP/bin}"
TBIN="${DYNCOUPLE_TBIN:-$TOP/build/obj/t}"
load /usr/lib/bats/bats-support/load.bash
load /usr/lib/bats/bats-assert/load.bash

# assert_close ACTUAL EXPECTED RELTOL [ABSTOL]: |a-e| <= max(reltol*|e|, abstol)
assert_close() {
	awk -v a="$1" -v e="$2" -v r="$3" -v t="${4:-0}" 'BEGIN {
		d = a - e; if (d < 0) d = -d; m = e < 0 ? -e : e;
		lim = r * m; if (t > lim) lim = t;
		if (a == "" || d > lim) { printf "expected %s within %s (rel %s, abs %s), got %s\n", e, lim, r, t, a; exit 1 } }' ||
		return 1
}

# csv_col NAME < csv: prints column NAME of each data row (plain CSV, no
# quotes).  Not "col", which would hide col(1).
csv_col() {
	awk -F, -v n="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; if (!c) exit 3; next } { print $c }'
}

# synopsis_of_help TOOL, synopsis_of_man TOOL: the usage text and the man
# page's SYNOPSIS, white space folded, for comparing the two.
# --help's synopsis is its lines up to the first empty one.
synopsis_of_help() { "$BIN/$1" --help | sed '/^$/,$d; s/^usage: //' | tr -s ' \t\n' '   ' | sed 's/^ //; s/ $//'; }

# assert_help_and_version TOOL: --help starts "usage: TOOL" and its synopsis
# is the man page's; --version prints "TOOL x.y.z".
assert_help_and_version() {
	run -0 "$BIN/$1" --help
	assert_line --index 0 --partial "usage: $1"
	[ "$(synopsis_of_help "$1")" = "$(synopsis_of_man "$1")" ]
	run -0 "$BIN/$1" --version
	assert_output --regexp "^$1 [0-9]+\.[0-9]+\.[0-9]+\$"
}

# help_lists_options TOOL: every --option of --help's synopsis has its own
# option line in --help (two spaces, the option; -h with --help), and -h
# prints the same help.
help_lists_options() {
	local help opt missing=""
	help=$("$BIN/$1" --help) || return 1
	[ "$help" = "$("$BIN/$1" -h)" ] || { echo "-h differs from --help"; return 1; }
	for opt in $(echo "$help" | sed '/^$/,$d' | grep -o -- '--[a-z][a-z0-9-]*' | sort -u); do
		echo "$help" | grep -qE -- "^  (-h, )?$opt( |\$)" || missing="$missing $opt"
	done
	[ -z "$missing" ] || { echo "no option line in $1 --help:$missing"; return 1; }
}
synopsis_of_man() {
	mandoc -Tascii "$TOP/man/$1.1" | col -b |
		sed -n '/^SYNOPSIS/,/^DESCRIPTION/p' | sed '1d;$d' |
		tr -s ' \t\n' '   ' | sed 's/^ //; s/ $//'
}

# man_examples TOOL: the commands of the man page's EXAMPLES ("$ " lines).
man_examples() {
	mandoc -Tascii "$TOP/man/$1.1" | col -b | sed -n '/^EXAMPLES/,/^SEE ALSO/p' |
		sed -n 's/^[[:space:]]*\$ //p'
}

# run_man_examples TOOL MIN: at least MIN commands in the man page's
# EXAMPLES, run in order by sh -e with the tools under test first in PATH
# (bats' run: the caller asserts on $output).
run_man_examples() {
	man_examples "$1" >"$BATS_TEST_TMPDIR/ex.sh"
	[ "$(wc -l <"$BATS_TEST_TMPDIR/ex.sh")" -ge "$2" ] || { echo "fewer than $2 examples in $1(1)"; return 1; }
	run -0 env PATH="$BIN:$PATH" sh -e "$BATS_TEST_TMPDIR/ex.sh"
}

# long_study: first line of a test that is a long study (a million random
# numbers, an independent evaluation of every sample, a full run): make
# check-quick (DYNCOUPLE_QUICK=1) skips it, make check runs it.
long_study() {
	[ -z "${DYNCOUPLE_QUICK:-}" ] || skip "a long study: make check runs it, make check-quick does not"
}

# kv NAME: the value of NAME=... in $output (the unit-check programs'
# "name=value" reports).
kv() { echo "$output" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
