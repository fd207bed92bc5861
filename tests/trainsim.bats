#!/usr/bin/env bats
# trainsim: the 2D multibody and lumped train models, the leader's ATO,
# the track (doc/model.md sections 4-6).  The physics checks live in
# tests/c/trainsim_*.c (they need the library's internals); this file runs
# them and checks the command's behaviour.  --train dynamic is
# tested elsewhere; every run here names --train single or coupled.
bats_require_minimum_version 1.5.0

setup() {
	load helper
	T="$BATS_TEST_TMPDIR"
	TS="$BIN/trainsim"
}


@test "trainsim: --help is the man page's SYNOPSIS; --version" {
	run -0 synopsis_of_help trainsim
	help="$output"
	run -0 synopsis_of_man trainsim
	[ "$output" = "$help" ]
	run -0 "$TS" --version
	[[ "$output" == "trainsim "* ]]
}

# --help: the synopsis, then one line per option with its unit and
# default (the GNU convention); a usage error is one line and a pointer.
@test "every tool: --help (or -h) has a line for every option of its synopsis" {
	for t in d0calc gapref metrics trainsim; do
		run -0 help_lists_options "$t"
	done
	run -0 "$TS" --help
	assert_line "  --speed-kmh v           cruising speed, km/h (default: the reference's"
	assert_line "  --dt s                  integration step, s (default: the integrator's, ark4"
	assert_line "  -h, --help              print this help and exit"
	# Every line fits 79 columns.
	for t in d0calc gapref metrics trainsim; do
		"$BIN/$t" --help | awk -v t="$t" 'length($0) > 79 { print t ": " $0; bad = 1 } END { exit bad }'
	done
}

@test "trainsim: a usage error prints its reason and 'Try ... --help', exit 2" {
	run -2 "$TS" --bogus
	assert_output "trainsim: --bogus: unknown option
Try 'trainsim --help'."
	run -2 "$TS" --dt
	assert_output "trainsim: --dt: missing value
Try 'trainsim --help'."
	run -2 "$TS" --rate 300 --train single
	assert_line --index 1 "Try 'trainsim --help'."
	[ "${#lines[@]}" -eq 2 ]
	run -2 "$TS" -x
	assert_output "trainsim: -x: unknown option
Try 'trainsim --help'."
}

@test "trainsim: --print-params is data/vehicle-emu.csv; the data files are the defaults" {
	run -0 "$TS" --print-params
	[ "$output" = "$(cat "$TOP/data/vehicle-emu.csv")" ]
	# Reading the shipped files changes nothing (same bytes as the built-in defaults).
	"$TS" --train coupled --duration 1 --rate 10 >"$T/def.csv"
	"$TS" --train coupled --duration 1 --rate 10 --vehicle "$TOP/data/vehicle-emu.csv" \
		--consist "$TOP/data/consist-6car.csv" >"$T/files.csv"
	cmp "$T/def.csv" "$T/files.csv"
	# An override is taken: a heavier car body decelerates a coasting train less.
	printf 'parameter,value\nmotor.body_mass_kg,40000\n' >"$T/heavy.csv"
	run -0 "$TS" --vehicle "$T/heavy.csv" --print-params
	assert_line "motor.body_mass_kg,40000,kg,changed (default 32000)"
	assert_line "trailer.body_mass_kg,32000,kg,assumed (doc/model.md)"
}

@test "trainsim: force elements against closed forms (draft gear, envelopes, Rockl, Davis, Hertz, Polach, track)" {
	run -0 "$TBIN/trainsim_units"
	echo "$output"
	assert_line "0 failure(s)"
}

@test "trainsim: static equilibrium: normal forces = weight (0.1 %), closed-form deflections, at rest" {
	run -0 "$TBIN/trainsim_statics"
	echo "$output"
	assert_line --partial "0 failure(s)"
}

@test "trainsim: free vertical vibration = independent GSL eigenproblem (2 %)" {
	run -0 "$TBIN/trainsim_modes"
	echo "$output"
	assert_line --partial "3 symmetric modes checked, 0 failure(s)"
}

# Coasting closed form (doc/model.md s.4 values): M = 2*44400 + 4*48000 kg
# per 6 cars; the spin inertia adds 4*J/r^2 per car (110 and 200 kg m^2,
# r = 0.43 m); a = -(M*(0.0059 + 1.18e-4*v) + C*v^2 +
# M*g*sin(atan(grade/1000)))/M_eff, C = 6 N/(m/s)^2 for one unit.
coast_check() {	# model grade_permille [cars C]
	local track=() cars=${3:-6} C=${4:-6}
	if [ "$2" != 0 ]; then
		printf 'x_m,grade_permille,radius_m\n0,%s,0\n20000,%s,0\n' "$2" "$2" >"$T/grade.csv"
		track=(--track "$T/grade.csv")
	fi
	"$TS" --train single --model "$1" --coast --no-noise --duration 4 --rate 1 \
	    --cars "$cars" --start-m 400 "${track[@]}" >"$T/coast.csv"
	awk -F, -v grade="$2" -v units="$((cars / 6))" -v C="$C" 'NR == 3 { v1 = $7 } NR == 5 { v3 = $7 } END {
		M = units * (2 * 44400 + 4 * 48000); Me = M + units * (2 * 4 * 110 / 0.43^2 + 4 * 4 * 200 / 0.43^2)
		v = (v1 + v3) / 2; th = atan2(grade / 1000, 1)
		want = -(M * (0.0059 + 1.18e-4 * v) + C * v * v + M * 9.81 * sin(th)) / Me
		got = (v3 - v1) / 2
		printf "got %.6g want %.6g\n", got, want
		d = got - want; if (d < 0) d = -d; if (want < 0) want = -want
		exit !(d <= 0.01 * want) }' "$T/coast.csv"
}

@test "trainsim: coasting on level straight track: deceleration = resistance / mass (1 %), 2d and lumped" {
	run -0 coast_check 2d 0
	run -0 coast_check lumped 0
}

@test "trainsim: coasting on a 5 per mille climb: the gradient term as the closed form (1 %)" {
	run -0 coast_check 2d 5
	run -0 coast_check lumped 5
	run -0 coast_check 2d -3
}

@test "trainsim: --cars 12 is one long train: one leading car's aero share (coasting, 1 %)" {
	# Two units of doc/model.md s.4, one train: C = 3 + 11*0.6 = 9.6 N/(m/s)^2
	# (a second leading car would make it 12: 12 % more resistance).
	run -0 coast_check lumped 0 12 9.6
	run -0 coast_check 2d 0 12 9.6
}

@test "trainsim: cruising coupler forces: the lead trailer is pushed by its resistance (closed form, 0.1 %), deflections on the draft-gear curve" {
	run -0 "$TS" --train single --no-noise --duration 0 --full
	# Car 1 (trailer, C share 3): coupler 1 = -(44400*(0.0059 + 1.18e-4*v) + 3*v^2),
	# compression negative; car 6 (trailer, 0.6) is pulled: +(... + 0.6*v^2).
	v=$(awk 'BEGIN { printf "%.17g", 80 / 3.6 }')
	c1=$(echo "$output" | csv_col coupler1_force_N)
	c5=$(echo "$output" | csv_col coupler5_force_N)
	assert_close "$c1" "$(awk -v v="$v" 'BEGIN { printf "%.17g", -(44400 * (0.0059 + 1.18e-4 * v) + 3 * v * v) }')" 1e-3
	assert_close "$c5" "$(awk -v v="$v" 'BEGIN { printf "%.17g", 44400 * (0.0059 + 1.18e-4 * v) + 0.6 * v * v }')" 1e-3
	# The deflection that carries it (draftgear.h): two gears in series,
	# each at half the deflection, at rest midway between the loading and
	# unloading curves ((1 + 0.6)/2 of 30 kN per 10 mm on the first step):
	# e = 2 * 0.010 * F / (0.8 * 30000), to 1e-9.
	for c in 1 2 3 4 5; do
		f=$(echo "$output" | csv_col "coupler${c}_force_N")
		e=$(echo "$output" | csv_col "coupler${c}_deflection_m")
		assert_close "$e" "$(awk -v f="$f" 'BEGIN { printf "%.17g", 2 * 0.010 * f / (0.8 * 30000) }')" 1e-9
	done
}

@test "trainsim: the ATO holds 80 km/h within 0.5 km/h over the example track, demand within 1.5 m/s^2, 0.9 m/s^3" {
	run -0 "$TBIN/trainsim_ato" "$TOP/data/track-synthetic.csv" single 2d 240
	echo "$output"
	assert_line --partial "ato limits"
	assert_line --regexp "^single 2d 240 s .*: ok$"
	run -0 "$TBIN/trainsim_ato" "$TOP/data/track-synthetic.csv" coupled lumped 240
	echo "$output"
	assert_line --regexp "^coupled lumped 240 s .*: ok$"
}

@test "trainsim: halving dt (2e-3 -> 1e-3 s) moves max body acceleration and coupler force < 1 %, with an impact" {
	run -0 "$TBIN/trainsim_dt" 0.002 0.001
	echo "$output"
	assert_line --regexp "^0.001 .* ok$"
}

@test "trainsim: same seed, same bytes; another seed, another irregularity" {
	"$TS" --train coupled --duration 2 --seed 7 >"$T/a"
	"$TS" --train coupled --duration 2 --seed 7 >"$T/b"
	"$TS" --train coupled --duration 2 --seed 8 >"$T/c"
	cmp "$T/a" "$T/b"
	run -1 cmp -s "$T/a" "$T/c"
	# The seed moves the follower's first-car acceleration, not only digits.
	d=$(paste -d, <(csv_col f1_acc_mps2 <"$T/a") <(csv_col f1_acc_mps2 <"$T/c") |
		awk -F, '{ d = $1 - $2; if (d < 0) d = -d; if (d > m) m = d } END { print m }')
	awk -v d="$d" 'BEGIN { exit !(d > 1e-3) }'
}

@test "trainsim: a single train leaves the gap and follower columns empty; --full adds every car" {
	run -0 "$TS" --train single --duration 0.02 --full
	assert_line --index 0 --partial "t_s,gap_m,gap_ref_m,gap_meas_m,coupled,end_coupler_force_N,leader_v_mps,follower_v_mps,leader_tb_N,follower_tb_N,f1_acc_mps2"
	assert_line --index 0 --partial "car6_acc_mps2,coupler1_force_N"
	assert_line --index 0 --partial "coupler5_force_N,coupler5_deflection_m,car2_tb_N,car3_tb_N,car4_tb_N,car5_tb_N"
	[ "$(echo "$output" | csv_col gap_m | head -n 1)" = "" ]
	[ "$(echo "$output" | csv_col follower_v_mps | head -n 1)" = "" ]
	run -0 "$TS" --train coupled --model lumped --duration 0.02 --full
	assert_line --index 0 --partial "car12_x_m,car12_v_mps,car12_acc_mps2,coupler1_force_N,coupler1_deflection_m"
	assert_line --index 0 --partial "coupler11_force_N"
	[ "$(echo "$output" | csv_col coupled | head -n 1)" = 1 ]
}

@test "trainsim: an unstable step is caught: time, car and quantity named, exit 1, no NaN written" {
	# primary longitudinal springs 100 times stiffer: beyond the limit measured
	# for the default parameters, so the run starts and diverges
	run -1 --separate-stderr "$TS" --train coupled --duration 1 --integrator ark4 \
	    --set trailer.primary_long_k_Npm=3e9 --set motor.primary_long_k_Npm=3e9
	[[ "$stderr" =~ "t = "[0-9.]+" s: car "[0-9]+": ".*"(diverged)" ]]
	refute_output --regexp '[Nn][Aa][Nn]'
	run -2 "$TS" --train single --duration 1 --dt 0.0015
	assert_output --partial "--dt: the control period 0.01 s is not a whole multiple of the time step"
	run -2 "$TS" --train single --duration 1 --rate 300
	assert_output --partial "--rate: the output period 1/300 s is not a whole multiple"
}

@test "trainsim: --integrator: an unknown name, a --dt beyond the method's stability limit: refused, exit 2" {
	run -2 "$TS" --train coupled --integrator rk5
	assert_line --index 0 "trainsim: --integrator: unknown value (one of rk4, ark3, ark4): 'rk5'"
	run -2 "$TS" --train coupled --integrator rk4 --dt 0.005
	assert_line --index 0 "trainsim: --dt: beyond the stability limit of --integrator rk4 with the 2d model, 0.00265 s: '0.005'"
	run -2 "$TS" --train coupled --integrator ark4 --dt 0.05
	assert_line --index 0 "trainsim: --dt: beyond the stability limit of --integrator ark4 with the 2d model, 0.019 s: '0.05'"
}

@test "trainsim: ark3 and ark4 at 1e-2 s agree with rk4 at 1e-3 s (cruise, 5 s: speeds 1e-6, coupler forces 1 %)" {
	for i in rk4 ark3 ark4; do
		dt=0.01; [ $i = rk4 ] && dt=0.001
		"$TS" --train coupled --duration 5 --integrator $i --dt $dt >"$T/$i.csv"
	done
	# the last row: car speeds (relative 1e-6) and the end coupler force (1 %),
	# the reference RK4 at 1e-3 s (doc/convergence.md)
	for i in ark3 ark4; do
		run -0 awk -F, 'NR == FNR { last = $0; next } { cur = $0 }
		    END { split(last, a, ","); split(cur, b, ",")
		        for (k = 7; k <= 8; k++) if ((a[k] - b[k]) / b[k] > 1e-6 || (b[k] - a[k]) / b[k] > 1e-6) { print "speed", k, a[k], b[k]; exit 1 }
		        d = a[6] - b[6]; if (d < 0) d = -d; s = b[6] < 0 ? -b[6] : b[6]
		        if (d > 0.01 * s) { print "force", a[6], b[6]; exit 1 } }' "$T/$i.csv" "$T/rk4.csv"
	done
}

@test "trainsim: the examples run (examples/trainsim-*.sh)" {
	run -0 --separate-stderr bash "$TOP/examples/trainsim-cruise.sh" 20
	assert_line --index 0 "t_s,speed_kmh,tb_kN"
	[[ "$stderr" == "speed band: "* ]]
	run -0 bash "$TOP/examples/trainsim-params.sh"
	assert_line --partial "lumped soft"
	run -0 bash "$TOP/examples/trainsim-integrators.sh" 5
	assert_line --index 0 --regexp "^trainsim: --integrator ark4 --dt 0.01: 500 steps, [0-9]+ right-hand-side evaluations"
	assert_line --index 2 --regexp "^end coupler force: largest difference"
}

@test "trainsim: the stability limits of lib/ode.c's table within -10 % / +20 % of the linearised ones (tests/c/trainsim_stability)" {
	run -0 "$TBIN/trainsim_stability"
	# measured (the table) against linearised: rk4 2.65e-3 vs 2.22e-3 (the runs
	# stay stable where the creep slope is lower), ark3 1.4e-2 vs 1.47e-2,
	# ark4 1.9e-2 vs 1.96e-2 (doc/convergence.md)
	# The table's 2D limits as lib/ode.c holds them (ode_check table:
	# name, default steps, 2D limit, lumped limit), not copies of them.
	lin_out=$output
	run -0 "$TBIN/ode_check" table
	[ "${#lines[@]}" -eq 3 ]
	for row in "${lines[@]}"; do
		set -- $row
		m=$(echo "$1" | tr a-z A-Z)
		lin=$(echo "$lin_out" | awk -v m="$m" '$1 == m && $2 == "stability" { print $4 }')
		awk -v t="$4" -v l="$lin" 'BEGIN { exit !(l > 0 && t >= 0.9 * l && t <= 1.2 * l) }' ||
			{ echo "$m: table $4 s, linearised $lin s"; return 1; }
	done
}

@test "trainsim: the man page's examples run" {
	cd "$TOP"
	PATH="$BIN:$PATH"
	run -0 trainsim --print-params
	run -0 trainsim --train single --track data/track-synthetic.csv --duration 60 --rate 1
	[ "$(echo "$output" | wc -l)" -eq 62 ]
	run -0 trainsim --train coupled --model lumped --duration 30 --full
	run -0 sh -c 'd0calc | gapref --d0 - --shape tanh --process couple | trainsim --duration 40 --model lumped >/dev/null'
}

# The radio queue holds every message in flight: its delay is bounded
# (mean + 8 standard deviations, comms.h) and the queue sized from that
# bound and the 10 ms send period, so a long delay the options allow runs
# to the end instead of stopping as "write failed" after 2.56 s of queue.
@test "trainsim: --delay-mean 3 (and the options' largest delay) runs every row, exit 0" {
	"$BIN/gapref" --shape tanh --process couple >"$T/ref.csv" 2>/dev/null
	# 60 s, twenty times the delay: 3 s is 3.4 times the controller's
	# delay margin (doc/controller.md), so the loop is unstable and a
	# full 180 s run may end in a crash of the trains; the queue is what
	# is tested here.  One row a sample at 100 Hz over 0..60 s.
	run -0 --separate-stderr "$TS" --model lumped --delay-mean 3 --duration 60 "$T/ref.csv"
	[ "$(echo "$output" | wc -l)" -eq 6002 ]
	[ "$(echo "$output" | tail -n 1 | cut -d, -f1)" = 60 ]
	[[ "$stderr" != *"write failed"* ]]
	run -0 --separate-stderr "$TS" --model lumped --delay-mean 10 --delay-std 10 \
	    --duration 30 "$T/ref.csv"
	[ "$(echo "$output" | wc -l)" -eq 3002 ]
}

# The queue's bound is tight when every message takes the longest delay
# (standard deviation 0): delay / period + 1 in flight (one more when
# k*period + delay rounds above the later send time), the capacity
# delay / period + 3 (comms.c).
@test "trainsim: the radio queue is sized from the delay bound: never refuses at 100 Hz, refuses at 200 Hz" {
	for args in "3 0 latest" "3 1 latest" "3 1 inorder" "10 10 latest" "10 0 inorder" "0.045 0.01 latest"; do
		run -0 "$TBIN/disturb_check" comms-capacity $args
		echo "$args: $output"
		assert_line "send_failures=0"
		assert_line "overfull_refused=1"
		awk -F= '{ v[$1] = $2 } END { exit !(v["max_in_flight"] <= v["capacity"] && v["max_delay_s"] <= v["delay_bound_s"]) }' <<<"$output"
	done
	run -0 "$TBIN/disturb_check" comms-capacity 10 0 inorder
	assert_line "capacity=1003"
	awk -F= '$1 == "max_in_flight" { exit !($2 >= 1001) }' <<<"$output"
}

# The cruising speed follows the reference (its speed_kmh column, which
# gapref writes from the d0calc row): the gap was computed for it.
# with_speed IN OUT SPEED [SPEED_ROW3]: IN with its speed_kmh column (the
# last, which gapref writes) replaced.
with_speed() {
	awk -F, -v OFS=, -v s="$3" -v s3="${4:-$3}" \
	    'NR == 1 && $NF == "speed_kmh" { drop = 1 } drop { NF = NF - 1 }
	    NR == 1 { print $0, "speed_kmh"; next } { print $0, (NR == 3 ? s3 : s) }' "$1" >"$2"
}

@test "trainsim: the reference's speed_kmh is the cruising speed; a --speed-kmh that agrees changes nothing" {
	"$BIN/gapref" --shape tanh --process couple >"$T/ref.csv" 2>/dev/null
	with_speed "$T/ref.csv" "$T/ref120.csv" 120
	run -0 --separate-stderr "$TS" --model lumped --duration 5 --rate 10 "$T/ref120.csv"
	echo "$output" >"$T/a.csv"
	# 120 km/h = 33.333... m/s at t = 0 (the initial state, exact) and the
	# leader's ATO holds it within 0.5 km/h (the ATO's band, doc/model.md s.6).
	assert_close "$(csv_col leader_v_mps <"$T/a.csv" | head -n 1)" "$(awk 'BEGIN { printf "%.17g", 120 / 3.6 }')" 0   # the same double
	csv_col leader_v_mps <"$T/a.csv" | awk '{ d = $1 * 3.6 - 120; if (d < 0) d = -d; if (d > 0.5) bad = 1 } END { exit bad }'
	"$TS" --model lumped --duration 5 --rate 10 --speed-kmh 120.0 "$T/ref120.csv" >"$T/b.csv" 2>/dev/null
	cmp "$T/a.csv" "$T/b.csv"
	# Without the column: --speed-kmh, else 80 km/h, as before.
	cut -d, -f1-5 "$T/ref.csv" >"$T/ref-nospeed.csv"
	"$TS" --model lumped --duration 1 --rate 1 --speed-kmh 100 "$T/ref-nospeed.csv" >"$T/c.csv" 2>/dev/null
	assert_close "$(csv_col leader_v_mps <"$T/c.csv" | head -n 1)" "$(awk 'BEGIN { printf "%.17g", 100 / 3.6 }')" 0   # the same double
	"$TS" --model lumped --duration 1 --rate 1 "$T/ref-nospeed.csv" >"$T/d.csv" 2>/dev/null
	assert_close "$(csv_col leader_v_mps <"$T/d.csv" | head -n 1)" "$(awk 'BEGIN { printf "%.17g", 80 / 3.6 }')" 0   # the same double
}

@test "trainsim: a --speed-kmh that contradicts the reference is bad usage naming both; a bad speed_kmh is bad data" {
	"$BIN/gapref" --shape tanh --process couple >"$T/ref.csv" 2>/dev/null
	with_speed "$T/ref.csv" "$T/ref120.csv" 120
	run -2 "$TS" --model lumped --duration 1 --speed-kmh 80 "$T/ref120.csv"
	assert_line --index 0 "trainsim: --speed-kmh 80: contradicts the reference's speed_kmh '120' ($T/ref120.csv:2), the speed its gap was designed for"
	run -2 --separate-stderr "$TS" --model lumped --duration 1 --speed-kmh 80 - <"$T/ref120.csv"
	[[ "$stderr" == *"--speed-kmh 80: contradicts the reference's speed_kmh '120' (<stdin>:2)"* ]]
	[ -z "$output" ]
	# One reference, one speed; within the limits of --speed-kmh.
	with_speed "$T/ref.csv" "$T/two.csv" 120 80
	run -1 "$TS" --model lumped --duration 1 "$T/two.csv"
	assert_output "trainsim: $T/two.csv:3: speed_kmh: differs from line 2's '120' (one reference, one speed): '80'"
	with_speed "$T/ref.csv" "$T/slow.csv" 3
	run -1 "$TS" --model lumped --duration 1 "$T/slow.csv"
	assert_output "trainsim: $T/slow.csv:2: speed_kmh: must be greater than 5 and at most 400 (km/h): '3'"
	with_speed "$T/ref.csv" "$T/empty.csv" ""
	run -1 "$TS" --model lumped --duration 1 "$T/empty.csv"
	assert_output --regexp "^trainsim: $T/empty.csv:2: speed_kmh: empty"
	with_speed "$T/ref.csv" "$T/zero.csv" -80
	run -1 "$TS" --model lumped --duration 1 "$T/zero.csv"
	assert_output "trainsim: $T/zero.csv:2: speed_kmh: must be greater than 0: '-80'"
}

# Progress on a terminal (script(1) gives the run a pseudo-terminal): a
# run interrupted after 3.5 s of wall time has passed the 2 s threshold
# at any machine's speed (--dt 2e-4 makes 600 s long enough).
long_run() {	# extra options...
	timeout -s INT 3.5 "$TS" --train coupled --duration 600 --integrator rk4 --dt 0.0002 --rate 10 "$@"
}

@test "trainsim: on a terminal a long run shows its progress on stderr, erased at the end; a pipe or --quiet gets none" {
	export -f long_run
	export TS
	# script(1) runs the command with $SHELL: bash, for the exported function.
	export SHELL=/bin/bash
	run -124 script -qec "long_run >'$T/tty.csv'" /dev/null
	# t, real-time factor, time left; overwritten in place (CR, erase to
	# the end of the line), erased before the message.
	[[ "$output" =~ $'\r'"trainsim: t = "[0-9]+\.[0-9]" of 600 s, "[0-9.e+-]+"x real time, "[0-9]+" "(s|min)" left"$'\e[K' ]]
	[[ "$output" == *$'\r\e[K'"trainsim: interrupted at t = "* ]]
	run -124 script -qec "long_run --quiet >'$T/quiet.csv'" /dev/null
	[[ "$output" != *"real time"* ]]
	[[ "$output" == "trainsim: interrupted at t = "* ]]
	run -124 bash -c 'long_run 2>"$1" >"$2"' _ "$T/err" "$T/pipe.csv"
	[ "$(wc -l <"$T/err")" -eq 1 ]
	grep -q "^trainsim: interrupted at t = " "$T/err"
	# The rows are the same with and without the line on stderr.
	n=$(( $(wc -l <"$T/tty.csv") < $(wc -l <"$T/pipe.csv") ? $(wc -l <"$T/tty.csv") : $(wc -l <"$T/pipe.csv") ))
	[ "$n" -gt 10 ]
	cmp <(head -n "$n" "$T/tty.csv") <(head -n "$n" "$T/pipe.csv")
	# A short run shows nothing, terminal or not.
	run -0 script -qec "'$TS' --train single --duration 1 >/dev/null" /dev/null
	[ -z "$output" ]
}

# End to end: the speed d0calc computed the gap for reaches trainsim
# through gapref's speed_kmh column.
@test "trainsim: d0calc --speed-kmh 120 | gapref --d0 - | trainsim cruises at 120 km/h (0.5 km/h); --speed-kmh 80 exits 2 naming both" {
	"$BIN/d0calc" --speed-kmh 120 | "$BIN/gapref" --shape tanh --process couple --d0 - \
	    2>/dev/null >"$T/ref120.csv"
	"$TS" "$T/ref120.csv" >"$T/run.csv" 2>/dev/null
	csv_col leader_v_mps <"$T/run.csv" | awk '{ d = $1 * 3.6 - 120; if (d < 0) d = -d; if (d > m) m = d; n++ }
	    END { printf "max |leader - 120| = %g km/h over %d rows\n", m, n; exit !(n > 1000 && m <= 0.5) }'
	run -2 sh -c "'$BIN/d0calc' --speed-kmh 120 | '$BIN/gapref' --shape tanh --process couple --d0 - 2>/dev/null | '$TS' --speed-kmh 80"
	assert_line --index 0 "trainsim: --speed-kmh 80: contradicts the reference's speed_kmh '120' (<stdin>:2), the speed its gap was designed for"
}
