#!/usr/bin/env bats
# dcsweep: cases through the pipeline on GNU parallel, grid, summary.
# Runs are short decouplings (--duration 31 to 33 s: the release is at
# 30 s), a few tenths of a second each.

setup() {
	load helper
	T="$BATS_TEST_TMPDIR"
	TRACK="$TOP/data/track-synthetic.csv"
	export PATH="$BIN:$PATH"
}

# cases N DURATION: N seeds of the exponential decoupling at RG@DI 2 mm.
cases() {
	"$BIN/dcsweep" grid shape=exp process=decouple rg=0.002 seed=1.."$1" \
	    duration="$2" track="$TRACK" >"$T/cases.csv"
}

@test "dcsweep: --help is the man page's synopsis; --version" {
	assert_help_and_version dcsweep
	run -2 "$BIN/dcsweep" -j 0 x.csv
	assert_line --index 0 "dcsweep: -j: must be in [1, 100000]: '0'"
}

# The synopsis of "dcsweep SUB --help", white space folded.
sub_synopsis() { "$BIN/dcsweep" "$1" --help | sed '/^$/,$d; s/^usage: //' | tr -s ' \t\n' '   ' | sed 's/^ //; s/ $//'; }

@test "dcsweep: --help and -h list every option, and so does each subcommand's; the man page has each synopsis" {
	help_lists_options dcsweep
	run -0 "$BIN/dcsweep" --help
	for o in "-j, --jobs n" "-r, --results dir" "-S, --sshloginfile file" "--ssh command" \
	    "-c, --columns column,..." "-p, --probability column" "--precision n"; do
		assert_line --regexp "^  $(printf '%s' "$o" | sed 's/[.]/[.]/g')( |\$)"
	done
	man=$(synopsis_of_man dcsweep)
	for sub in grid summary run; do
		run -0 "$BIN/dcsweep" "$sub" --help
		assert_line --index 0 --partial "usage: dcsweep $sub"
		[ "$output" = "$("$BIN/dcsweep" "$sub" -h)" ]
		syn=$(sub_synopsis "$sub")
		case "$man" in *"$syn"*) ;; *) echo "not in the man page: $syn"; return 1 ;; esac
	done
	run -0 "$BIN/dcsweep" summary --help
	assert_line "  -c, --columns column,..."
	assert_line --partial "  --precision n           significant digits written, 1-17"
	assert_line --regexp "^ +impacts\)\$"
	# A usage error names the program in its "Try".
	run -2 "$BIN/dcsweep" -x
	assert_output "$(printf "dcsweep: -x: unknown option\nTry 'dcsweep --help'.")"
	run -2 "$BIN/dcsweep" summary --nope
	assert_output "$(printf "dcsweep: --nope: unknown option\nTry 'dcsweep summary --help'.")"
	run -2 "$BIN/dcsweep" grid
	assert_output "$(printf "dcsweep: grid: no key=values\nTry 'dcsweep grid --help'.")"
}

@test "dcsweep grid: the cross product, the last key fastest" {
	run -0 "$BIN/dcsweep" grid shape=tanh,exp seed=1..3
	assert_output "$(printf 'shape,seed\ntanh,1\ntanh,2\ntanh,3\nexp,1\nexp,2\nexp,3')"
}

@test "dcsweep grid: a floating range is first + i*step, readable, last value included" {
	# 0.1 + 2*0.1 is 0.30000000000000004 in binary; the grid prints 0.3.
	run -0 "$BIN/dcsweep" grid rg=0:0.001:0.006
	assert_output "$(printf 'rg\n0\n0.001\n0.002\n0.003\n0.004\n0.005\n0.006')"
	run -0 "$BIN/dcsweep" grid tm=0.1:0.1:0.7
	assert_output "$(printf 'tm\n0.1\n0.2\n0.3\n0.4\n0.5\n0.6\n0.7')"
	run -0 "$BIN/dcsweep" grid rg=0:-0.0025:-0.01
	assert_output "$(printf 'rg\n0\n-0.0025\n-0.005\n-0.0075\n-0.01')"
	# 1e-9 of a step is the tolerance on the last value: 1e-12 off is on
	# the grid (and printed as written), 1e-6 off is not.
	run -0 "$BIN/dcsweep" grid rg=0:0.001:0.002000000000001
	assert_line --index 3 "0.002000000000001"
	run -2 "$BIN/dcsweep" grid rg=0:0.001:0.0020001
	assert_output "dcsweep: grid: rg: the last value is not the first plus a whole number of steps: 'rg=0:0.001:0.0020001'"
	run -2 "$BIN/dcsweep" grid rg=0:0:1
	assert_output "dcsweep: grid: rg: the step is 0: 'rg=0:0:1'"
	run -2 "$BIN/dcsweep" grid rg=0:-1:1
	assert_output "dcsweep: grid: rg: the step leads away from the last value: 'rg=0:-1:1'"
	run -0 "$BIN/dcsweep" grid seed=3..1 hr=
	assert_output "$(printf 'seed,hr\n3,\n2,\n1,')"
}

@test "dcsweep grid: a key that is no tool's option is named" {
	run -2 "$BIN/dcsweep" grid speed=80,100
	assert_output "dcsweep: grid: speed: not an option of d0calc, gapref, trainsim or metrics: 'speed'"
	run -2 "$BIN/dcsweep" grid seed=1,2 seed=3
	assert_output "dcsweep: grid: seed: given twice: 'seed'"
	run -2 "$BIN/dcsweep" grid seed
	assert_output "dcsweep: grid: not key=values: 'seed'"
	run -2 "$BIN/dcsweep" grid trainsim.hr=1
	assert_output "dcsweep: grid: trainsim.hr: not an option of trainsim: 'trainsim.hr'"
}

@test "dcsweep: each row is the case's columns, what the tools derived, its warnings, the bare pipeline's metrics row" {
	"$BIN/dcsweep" grid shape=exp,tanh process=decouple hr= rg=0.002 seed=4 duration=33 \
	    track="$TRACK" | sed '3s/tanh,decouple,,/tanh,decouple,0.082,/' >"$T/c.csv"
	run -0 --separate-stderr "$BIN/dcsweep" -j 2 "$T/c.csv"
	[ "${#lines[@]}" -eq 3 ]
	exp=$(d0calc | gapref --shape exp --process decouple --d0 - 2>"$T/exp.err" |
	    trainsim --rg 0.002 --seed 4 --duration 33 --track "$TRACK" 2>>"$T/exp.err" | metrics 2>>"$T/exp.err")
	tanh=$(d0calc | gapref --shape tanh --process decouple --d0 - --hr 0.082 2>"$T/tanh.err" |
	    trainsim --rg 0.002 --seed 4 --duration 33 --track "$TRACK" 2>>"$T/tanh.err" | metrics 2>>"$T/tanh.err")
	we=$(grep -c 'warning: ' "$T/exp.err") || true
	wt=$(grep -c 'warning: ' "$T/tanh.err") || true
	# d0 34 m (d0calc's d0_rounded_m at 80 km/h); exp: tm 25 s, amax the
	# closure's d0/(tm*I) (gapref: "implied amax 0.217025"); tanh
	# decoupling: tm 90 s.
	assert_line --index 0 "shape,process,hr,rg,seed,duration,track,d0_m,tm_s,hr_1ps,amax_mps2,warned,$(echo "$exp" | head -1)"
	assert_line --index 1 "exp,decouple,,0.002,4,33,$TRACK,34,25,,0.2170247249593365,$we,$(echo "$exp" | tail -1)"
	assert_line --index 2 "tanh,decouple,0.082,0.002,4,33,$TRACK,34,90,0.082,,$wt,$(echo "$tanh" | tail -1)"
	[ "$we" -ge 1 ]
	[ "$wt" -ge 1 ]
}

@test "dcsweep: d0_m, tm_s, hr_1ps and amax_mps2 are what d0calc and gapref derive for the case" {
	{
		echo "shape,process,speed-kmh,max-rate-kmh,max-jerk,tm,amax,d0,duration,track"
		echo "exp,couple,120,5,,,,,31,$TRACK"
		echo "tanh,couple,160,5,,,,,31,$TRACK"
		echo "tanh,couple,80,,0.01,70,,,31,$TRACK"
		echo "exp,decouple,80,,,,0.25,,31,$TRACK"
		echo "exp,couple,80,,,30,,40,31,$TRACK"
	} >"$T/c.csv"
	run -0 --separate-stderr "$BIN/dcsweep" -j 2 "$T/c.csv"
	echo "$output" >"$T/rows.csv"
	d0=$(csv_col d0_m <"$T/rows.csv" | tr '\n' ' ')
	# d0: d0calc's d0_rounded_m at 120, 160, 80 km/h, and the case's own 40.
	[ "$d0" = "$(d0calc --speed-kmh 120 | csv_col d0_rounded_m) $(d0calc --speed-kmh 160 | csv_col d0_rounded_m) 34 34 40 " ]
	# The rest against gapref's own report on standard error, to its six
	# significant digits (%.6g), for the same options.
	six() { awk -v x="$1" 'BEGIN { printf "%.6g\n", x }'; }
	field() { sed -n "$(($1 + 1))p" "$T/rows.csv" | cut -d, -f"$2"; }  # row, column
	rep=$(d0calc --speed-kmh 120 | gapref --shape exp --process couple --d0 - --max-rate-kmh 5 2>&1 >/dev/null)
	echo "$rep" | grep -qF "tm = $(six "$(field 1 12)") s, amax = $(six "$(field 1 14)") m/s^2"
	[ -z "$(field 1 13)" ]
	rep=$(d0calc --speed-kmh 160 | gapref --shape tanh --process couple --d0 - --max-rate-kmh 5 2>&1 >/dev/null)
	echo "$rep" | grep -qF "hr = $(six "$(field 2 13)") 1/s, tm = $(six "$(field 2 12)") s"
	[ -z "$(field 2 14)" ]
	rep=$(d0calc | gapref --shape tanh --process couple --d0 - --max-jerk 0.01 --tm 70 2>&1 >/dev/null)
	echo "$rep" | grep -qF "hr = $(six "$(field 3 13)") 1/s"
	[ "$(field 3 12)" = 70 ]
	rep=$(d0calc | gapref --shape exp --process decouple --d0 - --amax 0.25 2>&1 >/dev/null)
	echo "$rep" | grep -qF "implied tm $(six "$(field 4 12)") s"
	[ "$(field 4 14)" = 0.25 ]
	rep=$(gapref --shape exp --process couple --d0 40 --tm 30 2>&1 >/dev/null)
	echo "$rep" | grep -qF "implied amax $(six "$(field 5 14)") m/s^2"
	[ "$(field 5 12)" = 30 ]
}

@test "dcsweep: the warnings of cases that succeed are kept and counted" {
	cases 2 31
	run -0 --separate-stderr "$BIN/dcsweep" -r "$T/res" "$T/cases.csv"
	echo "$output" >"$T/rows.csv"
	for n in 1 2; do
		# Every message of the case's tools, in pipeline order.
		grep -q '^metrics: <stdin>: warning: the run ends ' "$T/res/out/$n.err"
		[ "$(sed -n "$((n + 1))p" "$T/rows.csv" | cut -d, -f11)" = "$(grep -c 'warning: ' "$T/res/out/$n.err")" ]
	done
	[ -z "$stderr" ]
	# summary: warned is the count of the group's runs that warned.
	run -0 "$BIN/dcsweep" summary -c impacts "$T/rows.csv"
	assert_line --index 0 "shape,process,rg,duration,track,d0_m,tm_s,hr_1ps,amax_mps2,runs,warned,impacts_n,impacts_mean,impacts_p50,impacts_p95,impacts_max,impacts_gt0,impacts_p,impacts_p_lo95,impacts_p_hi95"
	assert_line --index 1 --regexp "^exp,decouple,0.002,31,$TRACK,34,25,,0.2170247249593365,2,2,2,"
}

@test "dcsweep: an unqualified precision goes to metrics only; gapref.precision to gapref" {
	"$BIN/dcsweep" grid shape=exp process=decouple duration=31 track="$TRACK" precision=4 >"$T/c.csv"
	run -0 --separate-stderr "$BIN/dcsweep" "$T/c.csv"
	want=$(d0calc | gapref --shape exp --process decouple --d0 - 2>/dev/null |
	    trainsim --process decouple --duration 31 --track "$TRACK" 2>/dev/null | metrics --precision 4 2>/dev/null | tail -1)
	assert_line --index 1 --regexp "^exp,decouple,31,$TRACK,4,34,25,,0.2170247249593365,[0-9]+,$want\$"
	# To gapref alone it rounds the times trainsim reads (as asked).
	"$BIN/dcsweep" grid shape=exp process=decouple duration=31 track="$TRACK" gapref.precision=4 >"$T/g.csv"
	run -1 --separate-stderr "$BIN/dcsweep" "$T/g.csv"
	[ "${stderr_lines[0]}" = "dcsweep: $T/g.csv:2: trainsim: <stdin>:10003: t_s: time does not increase: '100'" ]
}

@test "dcsweep: -j 1 and -j 2 give the same bytes" {
	cases 6 31
	"$BIN/dcsweep" -j 1 "$T/cases.csv" >"$T/j1.csv"
	"$BIN/dcsweep" -j 2 "$T/cases.csv" >"$T/j2.csv"
	[ "$(wc -l <"$T/j1.csv")" -eq 7 ]
	cmp "$T/j1.csv" "$T/j2.csv"
}

@test "dcsweep: a sweep killed halfway and resumed gives the bytes of one that was not" {
	cases 8 32
	"$BIN/dcsweep" -j 2 "$T/cases.csv" >"$T/whole.csv"
	"$BIN/dcsweep" -j 1 -r "$T/res" "$T/cases.csv" >"$T/part.csv" 2>"$T/part.err" &
	pid=$!
	# Kill it once two cases are in the joblog (header + 2 lines).
	for _ in $(seq 600); do
		[ "$(cat "$T/res/joblog" 2>/dev/null | wc -l)" -ge 3 ] && break
		sleep 0.05
	done
	kill -TERM "$pid"
	rc=0
	wait "$pid" || rc=$?
	[ "$rc" -eq 143 ]       # 128 + SIGTERM
	done_before=$(($(wc -l <"$T/res/joblog") - 1))
	[ "$done_before" -ge 2 ]
	[ "$done_before" -lt 8 ]
	[ ! -s "$T/part.csv" ]
	run -0 cat "$T/part.err"
	assert_output --regexp "^dcsweep: interrupted: [0-9] of 8 cases not run; the same command again runs only those$"
	run -0 --separate-stderr "$BIN/dcsweep" -j 2 -r "$T/res" "$T/cases.csv"
	echo "$output" >"$T/resumed.csv"
	cmp "$T/whole.csv" "$T/resumed.csv"
	# The resumed run ran only the missing cases: one joblog line each.
	[ "$(($(wc -l <"$T/res/joblog") - 1))" -eq 8 ]
	# A third start runs nothing and writes the same table.
	run -0 --separate-stderr "$BIN/dcsweep" -r "$T/res" "$T/cases.csv"
	[ "$output" = "$(cat "$T/whole.csv")" ]
	[ "$(($(wc -l <"$T/res/joblog") - 1))" -eq 8 ]
	# Other cases in the same directory are refused.
	cases 3 32
	run -1 "$BIN/dcsweep" -r "$T/res" "$T/cases.csv"
	assert_output "dcsweep: $T/res: holds another sweep (its cases differ); give a new directory"
}

@test "dcsweep: a failing case is named with its line and trainsim's message, the rest written, exit 1" {
	{
		echo "shape,process,speed-kmh,duration,track"
		echo "exp,decouple,80,31,$TRACK"
		echo "exp,decouple,400,100,$TRACK"
		echo "exp,decouple,60,31,$TRACK"
	} >"$T/c.csv"
	run -1 --separate-stderr "$BIN/dcsweep" -j 2 "$T/c.csv"
	[ "${#lines[@]}" -eq 3 ]
	assert_line --index 1 --partial "exp,decouple,80,31,"
	assert_line --index 2 --partial "exp,decouple,60,31,"
	[ "${stderr_lines[0]}" = "dcsweep: $T/c.csv:3: trainsim: $TRACK: track ends at 12500 m; the run needs it up to 17322.2 m (start + 1.1*speed*duration + 100 m): track shorter than the run; at this start and speed a duration of at most 60.5 s fits" ]
	[ "${stderr_lines[1]}" = "dcsweep: 1 of 3 cases failed (named above); the table has the other 2" ]
	[ "${#stderr_lines[@]}" -eq 2 ]
}

@test "dcsweep: a case whose stream ended early is failed, named with metrics' message; one stopped by a signal runs again" {
	# The suite beside a stand-in trainsim that ends its stream mid-row
	# (exit 0) for seed 2, and ends like an interrupted tool (exit 143,
	# 128 + SIGTERM) for seed 3 while the file $T/stop exists.
	mkdir "$T/b"
	for t in dcsweep d0calc gapref metrics; do cp "$BIN/$t" "$T/b/"; done
	cat >"$T/b/trainsim" <<-EOF
	#!/bin/sh
	case "\$*" in
	*"--seed 2"*) "$BIN/trainsim" "\$@" | head -c 300000; exit 0 ;;
	*"--seed 3"*) [ -e "$T/stop" ] && { cat >/dev/null; exit 143; } ;;
	esac
	exec "$BIN/trainsim" "\$@"
	EOF
	chmod +x "$T/b/trainsim"
	cases 3 31
	touch "$T/stop"
	run -1 --separate-stderr "$T/b/dcsweep" -r "$T/res" "$T/cases.csv"
	[ -z "$output" ]
	[ "$stderr" = "dcsweep: incomplete: 1 of 3 cases not run (see GNU parallel's messages above); the same command again runs only those" ]
	rm "$T/stop"
	run -1 --separate-stderr "$T/b/dcsweep" -r "$T/res" "$T/cases.csv"
	[ "${#lines[@]}" -eq 3 ]
	[[ "${stderr_lines[0]}" =~ ^"dcsweep: $T/cases.csv:3: metrics: <stdin>:"[0-9]+": expected 17 fields, found "[0-9]+$ ]]
	[ "${stderr_lines[1]}" = "dcsweep: 1 of 3 cases failed (named above); the table has the other 2" ]
}

@test "dcsweep: bad cases files: file:line: column: reason: 'value'" {
	printf 'shape,process,speed\nexp,decouple,3\n' >"$T/a.csv"
	run -1 "$BIN/dcsweep" "$T/a.csv"
	assert_output "dcsweep: $T/a.csv:1: speed: not an option of d0calc, gapref, trainsim or metrics: 'speed'"
	printf 'shape,process,label\nexp,decouple,a=1\n' >"$T/a.csv"
	run -1 "$BIN/dcsweep" "$T/a.csv"
	assert_output "dcsweep: $T/a.csv:1: label: an option no case may set: 'label'"
	: >"$T/e.csv"
	run -1 "$BIN/dcsweep" "$T/e.csv"
	assert_output "dcsweep: $T/e.csv: empty input (no header)"
	printf 'shape,process\n' >"$T/h.csv"
	run -1 "$BIN/dcsweep" "$T/h.csv"
	assert_output "dcsweep: $T/h.csv:1: no cases (a header and no rows)"
	# A value trainsim refuses, at its first row, before anything runs.
	printf 'shape,process,seed\nexp,decouple,3\nexp,decouple,3\nexp,decouple,x1\nexp,decouple,x1\n' >"$T/s.csv"
	run -1 "$BIN/dcsweep" "$T/s.csv"
	assert_output "dcsweep: $T/s.csv:4: seed: not a non-negative whole number: 'x1'"
	printf 'shape,process,speed-kmh\nexp,decouple,-80\n' | { run -1 "$BIN/dcsweep" -; echo "$output" >"$T/out"; }
	run -0 cat "$T/out"
	assert_output --regexp "^dcsweep: <stdin>:2: speed-kmh: .*: '-80'$"
	printf 'shape,process,no-irregularity\nexp,decouple,maybe\n' >"$T/f.csv"
	run -1 "$BIN/dcsweep" "$T/f.csv"
	assert_output "dcsweep: $T/f.csv:2: no-irregularity: a flag takes yes or no (1 or 0): 'maybe'"
	printf 'shape,process\nexp,decouple,1\n' >"$T/w.csv"
	run -1 "$BIN/dcsweep" "$T/w.csv"
	assert_output "dcsweep: $T/w.csv:2: expected 2 fields, found 3"
	run -1 "$BIN/dcsweep" "$T/missing.csv"
	assert_output --partial "dcsweep: $T/missing.csv: "
}

@test "dcsweep: a column of an option trainsim takes once a run (leader-brake): each value checked on its own, a bad one named at its row" {
	# trainsim refuses --leader-brake twice in one run; the batch check
	# of a column's values falls back to one value a call.
	"$BIN/dcsweep" grid shape=tanh process=couple model=lumped duration=45 \
	    leader-brake=40,41:service >"$T/c.csv"
	run -0 --separate-stderr "$BIN/dcsweep" -j 1 "$T/c.csv"
	[ "${#lines[@]}" -eq 3 ]
	# each row's brake reached its run: metrics' leader_brake_time_s
	b=$(echo "$output" | awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == "leader_brake_time_s") c = k; next }
	    { printf "%s=%s ", $5, $c }')
	[ "$b" = "40=40 41:service=41 " ]
	printf 'shape,process,leader-brake\ntanh,couple,40\ntanh,couple,50\ntanh,couple,40:slow\n' >"$T/b.csv"
	run -1 "$BIN/dcsweep" "$T/b.csv"
	assert_output "dcsweep: $T/b.csv:4: leader-brake: unknown brake level (emergency, service or service:F): '40:slow'"
}

@test "dcsweep: a flag column and a tool.option column reach their tools" {
	"$BIN/dcsweep" grid shape=exp process=decouple no-irregularity=1 trainsim.dt=0.001 \
	    duration=31 track="$TRACK" >"$T/c.csv"
	run -0 --separate-stderr "$BIN/dcsweep" "$T/c.csv"
	want=$(d0calc | gapref --shape exp --process decouple --d0 - 2>/dev/null |
	    trainsim --no-irregularity --dt 0.001 --duration 31 --track "$TRACK" | metrics 2>/dev/null | tail -1)
	assert_line --index 1 --regexp "^exp,decouple,1,0.001,31,$TRACK,34,25,,0.2170247249593365,[0-9]+,$want\$"
}

@test "dcsweep: several hosts through an ssh stand-in give the local bytes" {
	cases 3 31
	# The stand-in runs "host -- words..." here, as ssh would there.
	printf '#!/bin/sh\nshift\n[ "$1" = -- ] && shift\nexec sh -c "$*"\n' >"$T/ssh"
	chmod +x "$T/ssh"
	printf '2/nodeA\n1/nodeB\n' >"$T/hosts"
	"$BIN/dcsweep" -j 1 "$T/cases.csv" >"$T/local.csv"
	run -0 --separate-stderr "$BIN/dcsweep" -S "$T/hosts" --ssh "$T/ssh" -r "$T/res" "$T/cases.csv"
	echo "$output" >"$T/remote.csv"
	cmp "$T/local.csv" "$T/remote.csv"
	# The joblog shows the cases ran on the stand-in hosts, not here.
	run -0 awk -F'\t' 'NR > 1 { print $2 }' "$T/res/joblog"
	refute_output --regexp '^:$'
	assert_output --regexp 'node[AB]'
}

@test "dcsweep: a progress bar on a terminal, nothing on a pipe" {
	command -v script >/dev/null || skip "script(1) not installed"
	cases 2 31
	"$BIN/dcsweep" "$T/cases.csv" >/dev/null 2>"$T/pipe.err"
	[ ! -s "$T/pipe.err" ]
	script -qec "'$BIN/dcsweep' '$T/cases.csv' >/dev/null" /dev/null >"$T/tty.out"
	grep -q '100%' "$T/tty.out"
}

@test "dcsweep summary: count, mean, type-7 quantiles, max and the Wilson interval, by hand" {
	# Group a (rg 1): impacts 0,0,2,0,1,0,0,3,0,0 (3 of 10 > 0); forces
	# 10..100.  Group b (rg 2): impacts all 0, forces 1..4 and one empty.
	{
		echo "rg,seed,impacts,max_impact_force_N"
		for i in 1 2 3 4 5 6 7 8 9 10; do
			echo "1,$i,$(echo 0 0 2 0 1 0 0 3 0 0 | cut -d' ' -f"$i"),$((i * 10))"
		done
		for i in 1 2 3 4; do echo "2,$i,0,$i"; done
		echo "2,5,0,"
	} >"$T/rows.csv"
	run -0 "$BIN/dcsweep" summary "$T/rows.csv"
	assert_line --index 0 "rg,runs,impacts_n,impacts_mean,impacts_p50,impacts_p95,impacts_max,max_impact_force_N_n,max_impact_force_N_mean,max_impact_force_N_p50,max_impact_force_N_p95,max_impact_force_N_max,impacts_gt0,impacts_p,impacts_p_lo95,impacts_p_hi95"
	a=${lines[1]} b=${lines[2]}
	f() { echo "$1" | cut -d, -f"$2"; }
	# Forces 10..100: mean 55; type 7: p50 at h = 4.5 -> 55, p95 at
	# h = 8.55 -> 90 + 0.55*10 = 95.5; impacts mean 0.6, p95 at h = 8.55
	# of 0,0,0,0,0,0,0,1,2,3 -> 2 + 0.55 = 2.55.
	# (Tolerance 1e-12 relative: the sums' rounding, nothing else.)
	close_fields() {        # row first-field expected...
		local row=$1 k=$2 e
		shift 2
		for e in "$@"; do
			assert_close "$(f "$row" "$k")" "$e" 1e-12 || return 1
			k=$((k + 1))
		done
	}
	close_fields "$a" 1 1 10 10 0.6 0 2.55 3 10 55 55 95.5 100 3 0.3
	# Wilson 95 % for 3 of 10 in closed form (z = 1.959963984540054).
	lo=$(awk 'BEGIN { z = 1.959963984540054; n = 10; p = 0.3; z2 = z*z
		printf "%.17g\n", (p + z2/(2*n) - z*sqrt(p*(1-p)/n + z2/(4*n*n))) / (1 + z2/n) }')
	hi=$(awk 'BEGIN { z = 1.959963984540054; n = 10; p = 0.3; z2 = z*z
		printf "%.17g\n", (p + z2/(2*n) + z*sqrt(p*(1-p)/n + z2/(4*n*n))) / (1 + z2/n) }')
	assert_close "$(f "$a" 15)" "$lo" 1e-12
	assert_close "$(f "$a" 16)" "$hi" 1e-12
	# Published to four places (Newcombe 1998, Table I: 0.1078-0.6032).
	assert_close "$(f "$a" 15)" 0.1078 0 5e-5
	assert_close "$(f "$a" 16)" 0.6032 0 5e-5
	# Group b: 0 of 5 -> [0, z^2/(n + z^2)]; forces 1..4 (the empty not counted).
	close_fields "$b" 1 2 5 5 0 0 0 0 4 2.5 2.5 3.85 4 0 0 0
	assert_close "$(f "$b" 16)" "$(awk 'BEGIN { z2 = 1.959963984540054^2; printf "%.17g\n", z2 / (5 + z2) }')" 1e-12
	# 0 of 5: the closed form's lower bound is 0 exactly, and so is the field.
	[ "$(f "$b" 15)" = 0 ]
}

@test "dcsweep summary: n of n gives an upper bound of exactly 1; --precision rounds the table" {
	printf 'rg,seed,impacts\n1,1,2\n1,2,1\n1,3,5\n' >"$T/r.csv"
	run -0 "$BIN/dcsweep" summary -c impacts "$T/r.csv"
	# 3 of 3: [3/(3 + z^2), 1] (Wilson in closed form), the 1 exact.
	assert_line --index 1 --regexp "^1,3,3,2\.6666666666666665,2,4\.7,5,3,1,0\.43850[0-9]*,1\$"
	assert_close "$(echo "${lines[1]}" | cut -d, -f10)" "$(awk 'BEGIN { z2 = 1.959963984540054^2; printf "%.17g\n", 3 / (3 + z2) }')" 1e-12
	run -0 "$BIN/dcsweep" summary --precision 3 -c impacts "$T/r.csv"
	assert_line --index 1 "1,3,3,2.67,2,4.7,5,3,1,0.439,1"
	run -2 "$BIN/dcsweep" summary --precision 0 "$T/r.csv"
	assert_line --index 0 "dcsweep: --precision: must be in [1, 17]: '0'"
}

@test "dcsweep summary: -c and -p choose the columns; bad input is named" {
	printf 'shape,seed,impacts,decoupling_time_s\nexp,1,1,30.1\nexp,2,0,30.3\n' >"$T/r.csv"
	run -0 "$BIN/dcsweep" summary -c decoupling_time_s -p decoupling_time_s "$T/r.csv"
	assert_line --index 0 "shape,runs,decoupling_time_s_n,decoupling_time_s_mean,decoupling_time_s_p50,decoupling_time_s_p95,decoupling_time_s_max,decoupling_time_s_gt0,decoupling_time_s_p,decoupling_time_s_p_lo95,decoupling_time_s_p_hi95"
	run -2 "$BIN/dcsweep" summary -c nope "$T/r.csv"
	assert_output "dcsweep: summary: -c: not a metrics column of $T/r.csv: 'nope'"
	printf 'shape,seed,impacts\nexp,1,x\n' >"$T/b.csv"
	run -1 "$BIN/dcsweep" summary "$T/b.csv"
	assert_output "dcsweep: $T/b.csv:2: impacts: not a number: 'x'"
}

@test "dcsweep: the Slurm recipe parses, its #SBATCH lines are sbatch options, and it runs" {
	s="$TOP/examples/dcsweep-slurm.sh"
	bash -n "$s"
	# Every #SBATCH line is --option=value with an option sbatch has, and
	# they all come before the first command (sbatch stops reading there).
	run -0 awk '/^#SBATCH/ { if (cmd) { print "after a command: " $0; bad = 1 }
		if ($0 !~ /^#SBATCH --(job-name|nodes|ntasks-per-node|cpus-per-task|time|output|partition|account|mem)=[^ ]+$/) { print "bad: " $0; bad = 1 } ; n++ }
		!/^#/ && !/^$/ { cmd = 1 }
		END { if (n < 4) { print "too few"; bad = 1 }; exit bad }' "$s"
	run -0 grep -E '^#SBATCH --time=[0-9]+:[0-5][0-9]:[0-5][0-9]$' "$s"
	# Run it with stand-ins for scontrol and srun (srun runs the command here).
	mkdir "$T/fake"
	printf '#!/bin/sh\nprintf "n1\\nn2\\n"\n' >"$T/fake/scontrol"
	printf '#!/bin/sh\nwhile [ "${1#--}" != "$1" ]; do shift; done\nexec "$@"\n' >"$T/fake/srun"
	chmod +x "$T/fake/scontrol" "$T/fake/srun"
	cases 2 31
	"$BIN/dcsweep" "$T/cases.csv" >"$T/want.csv"
	cd "$T"
	run -0 env PATH="$T/fake:$PATH" SLURM_JOB_NODELIST='n[1-2]' SLURM_CPUS_PER_TASK=1 \
	    bash "$s" "$T/cases.csv" sweep
	cmp "$T/want.csv" "$T/sweep.csv"
	[ "$(cat "$T/sweep/hosts")" = "$(printf '1/n1\n1/n2')" ]
}

@test "dcsweep: the man page's examples run" {
	man_examples dcsweep >"$T/ex.sh"
	[ "$(wc -l <"$T/ex.sh")" -ge 3 ]
	cd "$T"
	run -0 --separate-stderr sh -e "$T/ex.sh"
	assert_line --index 0 --partial "shape,process,rg,duration,d0_m,tm_s,hr_1ps,amax_mps2,runs,warned,impacts_n,"
	[ "${#lines[@]}" -eq 3 ]
}
