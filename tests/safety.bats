#!/usr/bin/env bats
# Braking and radio loss in the scenario (lib/dcsafety, the friction
# brakes of lib/train, trainsim's --leader-brake, --radio-loss,
# --reaction-time, --radio-timeout, --worst-case; doc/controller.md
# section 17, doc/safety.md).  Every run starts from gapref's coupling
# reference: 30 s at the 34 m starting gap, then the approach.
bats_require_minimum_version 1.5.0

setup() {
	load helper
	TS="$BIN/trainsim"
	REF="$BATS_TEST_TMPDIR/ref.csv"
	"$BIN/gapref" --shape tanh --process couple > "$REF" 2>/dev/null
}

# col NAME FILE: the column's number in FILE's header.
col() { head -1 "$2" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }

# at T NAME FILE: the value of column NAME in the row at time T.
at() {
	awk -F, -v t="$1" -v c="$(col "$2" "$3")" \
	    'NR > 1 && $1 + 0 >= t - 1e-9 { print $c; exit }' "$3"
}

@test "safety: without an event, or with the brake states on and no event, the output is bit for bit as before" {
	for m in lumped 2d; do
		run -0 --separate-stderr "$TS" --model "$m" --duration 10 "$REF"
		plain=$output
		run -0 --separate-stderr "$TS" --model "$m" --duration 10 --radio-timeout 0.2 "$REF"
		[ "$output" = "$plain" ]
	done
}

@test "safety: a leader emergency brake decelerates the leader at the emergency rate after the build-up, both models, to standstill" {
	for m in lumped 2d; do
		out="$BATS_TEST_TMPDIR/$m.csv"
		run -0 --separate-stderr "$TS" --model "$m" --duration 30 --leader-brake 5 "$REF"
		echo "$output" > "$out"
		[[ "$stderr" == *"leader brake at 5 s"* ]]
		# From 3 s after the brake (5 tau of the 0.6 s lag: 99.8 % built
		# up) over 5 s: the emergency rate 1.2 m/s^2 plus the running
		# resistance, 0.011 m/s^2 at 40-60 km/h (measured 1.211 lumped,
		# 1.210 2D); tolerance 0.015 m/s^2 about 1.215.
		v8=$(at 8 leader_v_mps "$out")
		v13=$(at 13 leader_v_mps "$out")
		dec=$(echo "($v8 - $v13) / 5" | bc -l)
		echo "$m: deceleration $dec m/s^2"
		assert_close "$dec" 1.215 0 0.015
		# At rest by 25 s (22.2 m/s / 1.2 m/s^2 = 18.5 s after 5 s, plus
		# the build-up), within the brake's 0.05 m/s band, and no divergence.
		v=$(at 28 leader_v_mps "$out")
		assert_close "$v" 0 0 0.05
	done
}

@test "safety: --worst-case: the follower at full traction until the radio delay plus its reaction time after the leader's brake, then braking, both models" {
	for m in lumped 2d; do
		out="$BATS_TEST_TMPDIR/$m.csv"
		run -0 --separate-stderr "$TS" --model "$m" --duration 30 --leader-brake 5 \
		    --worst-case "$REF"
		echo "$output" > "$out"
		line=$(echo "$stderr" | grep "follower brake at")
		tb=$(echo "$line" | sed 's/.*brake at \([0-9.]*\) s:.*/\1/')
		tk=$(echo "$line" | sed 's/.*received at \([0-9.]*\) s.*/\1/')
		echo "$m: received $tk s, braked $tb s"
		# The message sent at 5 s arrives within the delay bound
		# (0.045 + 8*0.010 s, comms.h), seen at the next 0.01 s control
		# instant; the brake follows the 0.4 s reaction time later.
		assert_close "$tk" 5.0675 0 0.0675
		assert_close "$(echo "$tb - $tk" | bc -l)" 0.4 0 1e-9
		# Accelerating until then: the applied traction near the envelope
		# (164 kN at 80 km/h: 4 x 1100 kW less the lag), the speed up.
		f=$(at "$tb" follower_tb_N "$out")
		echo "applied at the brake: $f N"
		[ "$(echo "$f > 150000" | bc -l)" -eq 1 ]
		v0=$(at 5 follower_v_mps "$out")
		v1=$(at "$tb" follower_v_mps "$out")
		[ "$(echo "$v1 - $v0 > 0.1" | bc -l)" -eq 1 ]
		# Then braking: 3 s later at the emergency rate (within 0.1 m/s^2).
		a=$(at "$(echo "$tb + 3" | bc -l)" f1_acc_mps2 "$out")
		echo "f1 acceleration 3 s later: $a"
		assert_close "$a" -1.2 0 0.1
	done
}

# first_row T NAME VALUE FILE: the time of the first row from T on whose
# column NAME is VALUE (empty: none).
first_row() {
	awk -F, -v t="$1" -v c="$(col "$2" "$4")" -v v="$3" \
	    'NR > 1 && $1 + 0 >= t - 1e-9 && $c == v { print $1; exit }' "$4"
}

# metric NAME STREAM: metrics' column NAME for STREAM.
metric() { "$BIN/metrics" "$2" | csv_col "$1"; }

@test "safety: a 2 s radio loss during the approach: the emergency fallback, released when messages return, no contact, then the trains couple, both models; the service fallback at its rate" {
	cd "$BATS_TEST_TMPDIR"
	# 90 s after the transition instead of 30: the resumed approach starts
	# again from the 34 m hold (the gap grew beyond it) and couples about
	# 42 s later than without the loss.
	"$BIN/gapref" --shape tanh --process couple --post 90 > long.csv 2>/dev/null
	for m in lumped 2d; do
		out="$BATS_TEST_TMPDIR/$m.csv"
		run -0 --separate-stderr "$TS" --model "$m" --rate 10 --radio-loss 40:42 long.csv
		echo "$output" > "$out"
		echo "$stderr"
		# The last message before 40 s is 0.2 s old at the 40.2 s control
		# instant; the brake follows the 0.4 s reaction time later.
		[[ "$stderr" == *"radio timeout at 40.2 s: the emergency fallback, episodes 1, released 1"* ]]
		[[ "$stderr" == *"follower brake at 40.6 s"* ]]
		[[ "$stderr" == *"200 radio messages lost"* ]]
		[[ "$stderr" != *"abandoned"* ]]
		# The emergency level (2, brakes.fallback_level) from 40.6 s;
		# released once the message sent at 42 s has arrived (within the
		# delay bound 0.125 s, seen at the next 0.1 s output row), never
		# demanded again.
		[ "$(at 40.7 follower_brake "$out")" = 2 ]
		[ "$(at 42 follower_brake "$out")" = 2 ]
		tr=$(first_row 41 follower_brake 0 "$out")
		echo "$m: released by $tr s"
		assert_close "$tr" 42.1 0 0.1
		[ -z "$(first_row "$tr" follower_brake 2 "$out")" ]
		# 0.9 s into the emergency brake's first-order build-up (1.2 m/s^2,
		# tau 0.6 s: 1.2 (1 - exp(-1.5)) = 0.93 m/s^2) at 41.5 s, within
		# 0.1 m/s^2 (the resistance; measured 0.95 lumped, 0.97 2D).
		assert_close "$(at 41.5 f1_acc_mps2 "$out")" -0.93 0 0.1
		# No contact during the loss and its recovery: more than 30 m of
		# gap up to 100 s.
		min=$(awk -F, -v c="$(col gap_m "$out")" 'NR > 1 && $1 <= 100 && (m == "" || $c < m) { m = $c } END { print m }' "$out")
		echo "$m: smallest gap to 100 s $min m"
		[ "$(echo "$min > 30" | bc -l)" -eq 1 ]
		# Coupled at the end, the contact far below the coupler's 5 km/h
		# (measured 0.003 lumped, 0.02 2D): no unplanned contact over it.
		ct=$(metric coupling_time_s "$out")
		echo "$m: coupled at $ct s"
		[ -n "$ct" ]
		[ "$(tail -1 "$out" | cut -d, -f"$(col coupled "$out")")" = 1 ]
		awk -v v="$(metric unplanned_contact_speed_kmh "$out")" 'BEGIN { exit !(v < 5) }'
		[ "$(tail -1 "$out" | cut -d, -f1)" = 240 ]
	done
	# brakes.fallback_level 1: the full service level, the dynamic brake
	# first (no lag): 0.9 m/s^2 (brakes.h) at 41.5 s within 0.1 m/s^2
	# (measured 0.88), released alike.
	run -0 --separate-stderr "$TS" --model lumped --rate 10 --radio-loss 40:42 \
	    --set brakes.fallback_level=1 long.csv
	echo "$output" > service.csv
	[[ "$stderr" == *"radio timeout at 40.2 s: the service fallback, episodes 1, released 1"* ]]
	[ "$(at 40.7 follower_brake service.csv)" = 1 ]
	assert_close "$(at 41.5 f1_acc_mps2 service.csv)" -0.9 0 0.1
	assert_close "$(first_row 41 follower_brake 0 service.csv)" 42.1 0 0.1
	run -2 "$TS" --model lumped --set brakes.fallback_level=3 long.csv
	assert_output --partial "fallback level must be 1 (full service) or 2 (emergency)"
}

@test "safety: a loss shorter than the timeout (0.1 s) trips no fallback: no follower brake, the coupling as without the loss" {
	cd "$BATS_TEST_TMPDIR"
	run -0 --separate-stderr "$TS" --model lumped --rate 10 "$REF"
	echo "$output" > plain.csv
	run -0 --separate-stderr "$TS" --model lumped --rate 10 --radio-loss 90:90.1 "$REF"
	echo "$output" > lost.csv
	[[ "$stderr" != *"radio timeout"* ]]
	[[ "$stderr" == *"10 radio messages lost"* ]]
	[ -z "$(first_row 0 follower_brake 1 lost.csv)" ]
	# Eq 8 bridges the 0.1 s: the coupling at the same output row
	# (0.1 s apart at most), the contact speed as without the loss within
	# 0.001 km/h (measured 0.0027 both).
	assert_close "$(metric coupling_time_s lost.csv)" "$(metric coupling_time_s plain.csv)" 0 0.1
	assert_close "$(metric contact_speed_kmh lost.csv)" "$(metric contact_speed_kmh plain.csv)" 0 0.001
}

@test "safety: a leader brake during the fallback turns it into the leader's brake to standstill, never released" {
	cd "$BATS_TEST_TMPDIR"
	run -0 --separate-stderr "$TS" --model lumped --rate 10 --radio-loss 40:42 \
	    --leader-brake 41:emergency --set brakes.fallback_level=1 "$REF"
	echo "$output" > out.csv
	echo "$stderr"
	[[ "$stderr" == *"the service fallback, episodes 1, released 0"* ]]
	[[ "$stderr" == *"abandoned by the brake event"* ]]
	# The fallback's service level first; the message sent at 42 s tells
	# the leader's emergency brake: the follower, braking already, takes
	# the stronger level as the message arrives (within the 0.125 s delay
	# bound: by the 42.2 s row), to the end of the run, the follower at
	# rest (below 0.05 m/s).
	[ "$(at 41 follower_brake out.csv)" = 1 ]
	te=$(first_row 41 follower_brake 2 out.csv)
	assert_close "$te" 42.1 0 0.1
	[ -z "$(first_row "$te" follower_brake 0 out.csv)" ]
	[ -z "$(first_row "$te" follower_brake 1 out.csv)" ]
	awk -v v="$(tail -1 out.csv | cut -d, -f"$(col follower_v_mps out.csv)")" 'BEGIN { exit !(v < 0.05) }'
	# The default emergency fallback: the leader's message keeps it on,
	# never released, to rest.
	run -0 --separate-stderr "$TS" --model lumped --rate 10 --radio-loss 40:42 \
	    --leader-brake 41:emergency "$REF"
	echo "$output" > out2.csv
	[[ "$stderr" == *"the emergency fallback, episodes 1, released 0"* ]]
	[ "$(at 40.7 follower_brake out2.csv)" = 2 ]
	[ -z "$(first_row 40.7 follower_brake 0 out2.csv)" ]
	awk -v v="$(tail -1 out2.csv | cut -d, -f"$(col follower_v_mps out2.csv)")" 'BEGIN { exit !(v < 0.05) }'
}

@test "safety: a 5 s loss where the exp approach closes fastest (55 s): the reference follows the opening gap until the follower closes again, the coupling at the designed contact speed, both models" {
	cd "$BATS_TEST_TMPDIR"
	"$BIN/gapref" --shape exp --process couple --post 150 > long.csv 2>/dev/null
	for m in lumped 2d; do
		run -0 --separate-stderr "$TS" --model "$m" --duration 160 --radio-loss 55:60 long.csv
		echo "$output" > lost.csv
		[[ "$stderr" == *"released 1"* ]]
		v=$(metric contact_speed_kmh lost.csv)
		ct=$(metric coupling_time_s lost.csv)
		echo "$m: coupled at $ct s at $v km/h"
		# The designed approach's contact, 0.03 km/h without a loss
		# (doc/safety.md), within 0.2 km/h: measured 0.018 lumped, 0.037
		# 2D; re-timed at the resume alone it met the leader at 6.5 km/h,
		# over the coupler's 5 km/h.
		awk -v v="$v" 'BEGIN { exit !(v != "" && v < 0.2) }'
		[ -n "$ct" ]
	done
}

@test "safety: a 2 s loss where the approach closes fastest (90 s): the resumed approach couples below the coupler's 5 km/h, a few tenths of a second late, both models" {
	cd "$BATS_TEST_TMPDIR"
	for m in lumped 2d; do
		run -0 --separate-stderr "$TS" --model "$m" --rate 10 "$REF"
		echo "$output" > plain.csv
		run -0 --separate-stderr "$TS" --model "$m" --rate 10 --radio-loss 90:92 "$REF"
		echo "$output" > lost.csv
		[[ "$stderr" == *"released 1"* ]]
		ct=$(metric coupling_time_s lost.csv)
		c0=$(metric coupling_time_s plain.csv)
		v=$(metric contact_speed_kmh lost.csv)
		echo "$m: coupled at $ct s (without the loss $c0 s), at $v km/h"
		# the coupler's 5 km/h (doc/controller.md section 17); later than
		# without the loss by less than 5 s (measured 0.3 s lumped)
		awk -v v="$v" 'BEGIN { exit !(v != "" && v < 5) }'
		awk -v a="$ct" -v b="$c0" 'BEGIN { exit !(a >= b && a - b < 5) }'
	done
}

@test "safety: two losses, two fallback episodes, each released; the approach resumes after each and couples below 5 km/h; a decoupling's 5 s loss resumes its opening" {
	cd "$BATS_TEST_TMPDIR"
	run -0 --separate-stderr "$TS" --model lumped --rate 10 --radio-loss 85:87 \
	    --radio-loss 95:97 "$REF"
	echo "$output" > out.csv
	[[ "$stderr" == *"radio timeout at 85.19 s: the emergency fallback, episodes 2, released 2"* ]]
	# the second episode: the emergency level again 0.6 s after the
	# second loss's start (timeout + reaction time, seen at the 0.1 s row)
	t2=$(first_row 90 follower_brake 2 out.csv)
	assert_close "$t2" 95.6 0 0.1
	[ -n "$(first_row "$t2" follower_brake 0 out.csv)" ]
	[ -n "$(metric coupling_time_s out.csv)" ]
	# the coupler's 5 km/h (doc/controller.md section 17); measured 0.0032
	awk -v v="$(metric contact_speed_kmh out.csv)" 'BEGIN { exit !(v < 5) }'
	# The opening, re-timed forward past the reference's end (the gap
	# grew beyond its 34 m), holds the end: the run to its end, separated.
	"$BIN/gapref" --shape tanh --process decouple > dec.csv 2>/dev/null
	run -0 --separate-stderr "$TS" --model lumped --rate 10 --process decouple \
	    --radio-loss 120:125 dec.csv
	[[ "$stderr" == *"released 1"* ]]
	[[ "$stderr" != *"did not separate"* ]]
	[ "$(echo "$output" | tail -1 | cut -d, -f1)" = 240 ]
}

@test "safety: a loss from t = 0 trips the fallback a timeout after the run's start, not at once" {
	run -0 --separate-stderr "$TS" --model lumped --duration 5 --rate 10 --radio-loss 0:2 "$REF"
	[[ "$stderr" == *"radio timeout at 0.21 s"* ]]
}

@test "safety: bad events are refused before the run, exit 2, nothing written" {
	for o in "--leader-brake 500" "--radio-loss 5:3" "--leader-brake 5:hard" \
	    "--radio-loss 1:200" "--reaction-time -1" "--radio-timeout 0"; do
		run -2 --separate-stderr "$TS" --model lumped --duration 100 $o "$REF"
		[ -z "$output" ]
		[[ "$stderr" == "trainsim: --"* ]]
	done
	run -2 --separate-stderr "$TS" --train single --leader-brake 5
	[[ "$stderr" == *"need --train dynamic"* ]]
}

@test "safety: a leader full service brake decelerates at the service rate, the dynamic brake first (the whole 272.6 kN within the envelope at 80 km/h)" {
	for m in lumped 2d; do
		out="$BATS_TEST_TMPDIR/$m.csv"
		run -0 --separate-stderr "$TS" --model "$m" --duration 30 --leader-brake 5:service "$REF"
		echo "$output" > "$out"
		# 0.9 m/s^2 plus the running resistance (measured 0.910 lumped,
		# 0.911 2D over 15-20 s); tolerance 0.015 m/s^2 about 0.91.
		v15=$(at 15 leader_v_mps "$out")
		v20=$(at 20 leader_v_mps "$out")
		assert_close "$(echo "($v15 - $v20) / 5" | bc -l)" 0.91 0 0.015
		# The leader's T/B command: the demand 0.9 m/s^2 * sum(m_eff),
		# -272.6 kN (doc/controller.md section 17.1), all dynamic.
		assert_close "$(at 15 leader_tb_N "$out")" -272579 0 100
	done
}

# m NAME: column NAME of the metrics row in $row.
m() { echo "$row" | csv_col "$1"; }

# sim_metrics OUT TRAINSIM-ARGUMENTS...: the run (exit 0) into OUT, its
# metrics row into $row.
sim_metrics() {
	run -0 --separate-stderr "$TS" "${@:2}"
	echo "$output" > "$1"
	run -0 --separate-stderr "$BIN/metrics" "$1"
	row=$output
}

@test "safety: metrics of a leader emergency brake: each train's stop against the closed form with the build-up lag, both models" {
	for mo in lumped 2d; do
		out="$BATS_TEST_TMPDIR/$mo.csv"
		sim_metrics "$out" --model "$mo" --duration 40 --leader-brake 5 "$REF"
		echo "$mo: $row"
		[ "$(m event_time_s)" = 5 ]
		[ "$(m leader_brake_time_s)" = 5 ]
		[ "$(m follower_brake_time_s)" = 5.44 ]
		[ "$(m unplanned_contact_time_s)" = "" ]
		[ "$(m max_end_coupler_force_event_N)" = 0 ]
		# The stop from v0 = 22.22 m/s with the deceleration a built up by
		# the first-order lag tau = 0.6 s, a*(1 - exp(-t/tau)):
		#   distance v0^2/(2a) + v0*tau - a*tau^2/2,
		#   time v0/a + tau + (v_band/a)*ln(1/(2 sinh(v_s/v_band)))
		# (the smooth sign's tail down to metrics' v_s = 0.01 m/s), with
		# a = 1.211 m/s^2, the emergency rate plus the running resistance
		# (the leader's deceleration test above): 217.01 m and 18.99 s
		# (measured 216.75 m, 19.00 s lumped; 216.77 m, 18.97 s 2D).
		# Tolerances 0.5 m (the resistance grows with speed: Davis's
		# b*v and aero terms) and 0.05 s (five 10 ms rows).
		assert_close "$(m leader_stop_dist_m)" 217.01 0 0.5
		assert_close "$(m leader_stop_time_s)" 18.99 0 0.05
		# The follower brakes 0.44 s later from about the same speed: it
		# stops about that much later, v0 * 0.44 = 9.78 m farther
		# (measured 9.48, 9.53 m: the controller is not at full traction
		# meanwhile; tolerance 0.5 m), and the gap it loses is the gap at
		# the brake less the smallest gap (within 1 cm: the first cars'
		# distances against the joint's gap, the couplers' deflections).
		assert_close "$(echo "$(m follower_stop_time_s) - $(m leader_stop_time_s)" | bc -l)" 0.44 0 0.02
		lost=$(echo "$(m follower_stop_dist_m) - $(m leader_stop_dist_m)" | bc -l)
		assert_close "$lost" 9.78 0 0.5
		assert_close "$lost" "$(echo "$(at 5 gap_m "$out") - $(m min_gap_m)" | bc -l)" 0 0.01
	done
}

@test "safety: the event columns only in a run with an event: the brake levels, the loss window, the wheel slide (2D; empty lumped)" {
	run -0 --separate-stderr "$TS" --model lumped --duration 10 "$REF"
	[[ "$(echo "$output" | head -1)" != *brake* ]]
	for mo in lumped 2d; do
		out="$BATS_TEST_TMPDIR/$mo.csv"
		run -0 --separate-stderr "$TS" --model "$mo" --duration 12 --leader-brake 5 \
		    --radio-loss 2:2.1 "$REF"
		echo "$output" > "$out"
		[ "$(head -1 "$out" | cut -d, -f17-)" = "t_end_s,leader_brake,follower_brake,radio_loss,wheel_slide" ]
		[ "$(at 4.99 leader_brake "$out")" = 0 ]
		[ "$(at 5 leader_brake "$out")" = 2 ]
		# The follower's brake is due 0.44 s after the leader's (the
		# message at 5.04 s, the 0.4 s reaction time).
		[ "$(at 5.43 follower_brake "$out")" = 0 ]
		[ "$(at 5.44 follower_brake "$out")" = 2 ]
		[ "$(at 1.99 radio_loss "$out")" = 0 ]
		[ "$(at 2 radio_loss "$out")" = 1 ]
		[ "$(at 2.09 radio_loss "$out")" = 1 ]
		[ "$(at 2.1 radio_loss "$out")" = 0 ]
		run -0 --separate-stderr "$BIN/metrics" "$out"
		row=$output
		# A 0.1 s loss, shorter than the timeout: an event (from 2 s on a
		# contact would be unplanned), no fallback.
		[ "$(m event_time_s)" = 2 ]
		[ "$(m follower_brake_time_s)" = 5.44 ]
		slide=$(m max_wheel_slide)
		echo "$mo: largest wheel slide '$slide'"
		if [ "$mo" = lumped ]; then
			[ "$slide" = "" ]
		else
			# The emergency rate asks for adhesion 1.2/9.81 = 0.12 of
			# the Polach contact's 0.55 (mu0): a slide of 0.0012
			# (measured), within the rolling contact's creep.
			assert_close "$slide" 0.0012 0 0.001
		fi
	done
}

@test "safety: a leader struck at rest after its emergency brake rolls back and the run goes on (the exponential coupling braked at 50 s, 2D); metrics warns of the 6.76 km/h contact" {
	"$BIN/gapref" --shape exp --process couple > "$BATS_TEST_TMPDIR/exp.csv" 2>/dev/null
	out="$BATS_TEST_TMPDIR/s.csv"
	# Exit 0: the latched pair's follower drags the stopped leader back
	# (its car 1 to -0.065 m/s at 69.72 s, measured), beyond the brake's
	# 0.05 m/s band; the velocity check stopped the run at 69.67 s when it
	# took that band for a bound.
	run -0 --separate-stderr "$TS" --duration 110 --leader-brake 50 "$BATS_TEST_TMPDIR/exp.csv"
	echo "$output" > "$out"
	[ "$(tail -1 "$out" | cut -d, -f1)" = 110 ]
	min=$(awk -F, -v c="$(col leader_v_mps "$out")" 'NR > 1 && $c < m { m = $c } END { print m }' "$out")
	echo "leader's smallest speed $min m/s"
	[ "$(echo "$min < -0.05 && $min > -0.1" | bc -l)" -eq 1 ]
	[[ "$stderr" != *"did not couple"* ]]
	run -0 --separate-stderr "$BIN/metrics" "$out"
	row=$output
	# The follower meets the leader at the approach's closing speed plus
	# the brake lag's share (doc/safety.md): 6.76 km/h, measured; over
	# the coupler's 5 km/h, a warning naming the time and the speed.
	[ "$(m unplanned_contact_time_s)" = 62.88 ]
	assert_close "$(m unplanned_contact_speed_kmh)" 6.76 0 0.01
	[[ "$stderr" == *"warning: an unplanned contact at t = 62.88 s, 12.88 s after the event, at 6.76 km/h: above the coupler's 5 km/h"* ]]
}

@test "safety: a coupling given up by a brake says so, no 'did not couple' warning; without an event the warning stays" {
	run -0 --separate-stderr "$TS" --model lumped --duration 20 --leader-brake 5 "$REF"
	[[ "$stderr" == *"trainsim: the coupling was abandoned by the brake event: the trains did not couple"* ]]
	[[ "$stderr" != *"warning: the trains did not couple"* ]]
	# A loss to the run's end keeps the fallback on: given up too.
	run -0 --separate-stderr "$TS" --model lumped --duration 20 --radio-loss 5:20 "$REF"
	[[ "$stderr" == *"the coupling was abandoned by the brake event"* ]]
	# A loss that ends releases the fallback: the approach resumes, and a
	# run too short to couple is warned about.
	run -0 --separate-stderr "$TS" --model lumped --duration 20 --radio-loss 5:8 "$REF"
	[[ "$stderr" == *"released 1"* ]]
	[[ "$stderr" == *"warning: the trains did not couple within the run"* ]]
	# A loss shorter than the timeout brakes nothing: the approach goes
	# on, and a run too short to couple is warned about as before.
	run -0 --separate-stderr "$TS" --model lumped --duration 20 --radio-loss 5:5.1 "$REF"
	[[ "$stderr" == *"warning: the trains did not couple within the run"* ]]
	run -0 --separate-stderr "$TS" --model lumped --duration 20 "$REF"
	[[ "$stderr" == *"warning: the trains did not couple within the run"* ]]
}

@test "safety: a pair stopped latched keeps the coupler force locked in at the stop; it bleeds off through the brake's smooth sign, twice as fast at twice the band" {
	"$BIN/gapref" --shape exp --process couple > "$BATS_TEST_TMPDIR/exp.csv" 2>/dev/null
	for vb in 0.05 0.1; do
		"$TS" --model lumped --duration 110 --leader-brake 50 --set brakes.v_band_mps=$vb \
		    --quiet "$BATS_TEST_TMPDIR/exp.csv" > "$BATS_TEST_TMPDIR/$vb.csv" 2>/dev/null
	done
	f() { at "$1" end_coupler_force_N "$BATS_TEST_TMPDIR/$2.csv"; }
	# At rest from about 70 s with 91 kN in the end coupler (measured);
	# 12.4 kN at 95 s.
	assert_close "$(f 70 0.05)" 91000 0.05
	assert_close "$(f 95 0.05)" 12400 0.05
	# Below the band the brake acts as a damper f*v/v_band to the rail,
	# so the cars creep at a speed proportional to v_band and the force
	# decays with a time constant proportional to 1/v_band: from 17 kN
	# (the draft gear's stiffness depends on the force), 10 s at v_band
	# 0.05 m/s (90-100 s) against 80-90 s at 0.1: 15.1 s and 7.5 s
	# (measured), their ratio 2 within 5 %.
	tau05=$(echo "10 / l($(f 90 0.05) / $(f 100 0.05))" | bc -l)
	tau10=$(echo "10 / l($(f 80 0.1) / $(f 90 0.1))" | bc -l)
	echo "tau $tau05 s at 0.05 m/s, $tau10 s at 0.1 m/s"
	assert_close "$(echo "$tau05 / $tau10" | bc -l)" 2 0.05
}

@test "safety: wheel slide under an emergency brake (2D): larger on a slippery rail; a slide past 0.5 stops the run naming the brake, not a divergence" {
	# The Polach contact's friction at rest mu0 (default 0.55) lowered
	# to 0.15 and 0.12, the emergency rate needing 1.2/9.81 = 0.122: a
	# slide of 0.0119 (measured), ten times the default's 0.0012
	# (tolerance 0.002); at 0.12 a wheel of car 6 slides past 0.5 at
	# 7.28 s (measured).  The model's brake torque follows the wheelset's
	# speed, not its spin, so it does not let go of a locked wheel: the
	# check stops the run there (doc/controller.md section 17.7).
	out="$BATS_TEST_TMPDIR/s.csv"
	run -0 --separate-stderr "$TS" --duration 20 --leader-brake 5 --set wheelrail.mu0=0.15 "$REF"
	echo "$output" > "$out"
	run -0 --separate-stderr "$BIN/metrics" "$out"
	row=$output
	assert_close "$(m max_wheel_slide)" 0.0119 0 0.002
	run -1 --separate-stderr "$TS" --duration 20 --leader-brake 5 --set wheelrail.mu0=0.12 "$REF"
	[[ "$stderr" == *"t = 7.28 s: car 6: wheelset 4 creepage = -0.50464: the wheel slides under the brake beyond 0.5"* ]]
}

@test "safety: a latched pair brakes as one train: both brake columns at the leader's instant, no unplanned contact, one stop, little force in the end coupler" {
	"$BIN/gapref" --shape exp --process couple > "$BATS_TEST_TMPDIR/exp.csv" 2>/dev/null
	out="$BATS_TEST_TMPDIR/s.csv"
	sim_metrics "$out" --model lumped --duration 100 --leader-brake 80 "$BATS_TEST_TMPDIR/exp.csv"
	[ "$(at 80 coupled "$out")$(at 79.99 follower_brake "$out")$(at 80 follower_brake "$out")" = 102 ]
	[ "$(m coupling_time_s)" = 74.64 ]
	[ "$(m follower_brake_time_s)" = 80 ]
	[ "$(m unplanned_contact_time_s)" = "" ]
	# Every car braked at the same rate (the blend's split by effective
	# mass, doc/controller.md section 17.1): the end coupler carries
	# 238 N at most (measured; bound 1 kN), and the two trains stop
	# together, within a 10 ms row, as the leader alone (217.01 m, the
	# closed form of the test above, within 0.5 m).
	[ "$(echo "$(m max_end_coupler_force_event_N) < 1000" | bc -l)" -eq 1 ]
	assert_close "$(m follower_stop_time_s)" "$(m leader_stop_time_s)" 0 0.011
	assert_close "$(m leader_stop_dist_m)" 217.01 0 0.5
	assert_close "$(m follower_stop_dist_m)" "$(m leader_stop_dist_m)" 0 0.01
}

@test "safety: every coupler's force after the event (--full): a latched pair's service brake loads the end trailers' couplers with their share of the dynamic brake" {
	"$BIN/gapref" --shape exp --process couple > "$BATS_TEST_TMPDIR/exp.csv" 2>/dev/null
	out="$BATS_TEST_TMPDIR/s.csv"
	# Full service: the dynamic brake on the motor cars alone (all of
	# the 0.9 m/s^2 once the speed has dropped into the envelope), so
	# an end trailer is braked through its coupler: its effective mass
	# (46.75 t: 56.1 kN / 1.2 m/s^2, doc/controller.md section 17.1)
	# times 0.9 m/s^2, 42.1 kN (measured 42.2 kN; tolerance 2 kN, the
	# trailer's own resistance and the brake's build-up); the end coupler,
	# between two trailers alike, about 1 kN (measured 0.98 kN).
	sim_metrics "$out" --model lumped --full --rate 20 --duration 110 \
	    --leader-brake 80:service "$BATS_TEST_TMPDIR/exp.csv"
	assert_close "$(m max_coupler_force_event_N)" 42100 0 2000
	[ "$(echo "$(m max_end_coupler_force_event_N) < 2000" | bc -l)" -eq 1 ]
	# Emergency: friction on every car by its effective mass, the couplers
	# nearly unloaded (measured 2.06 kN at most; bound 5 kN).
	sim_metrics "$out" --model lumped --full --rate 20 --duration 110 \
	    --leader-brake 80 "$BATS_TEST_TMPDIR/exp.csv"
	[ "$(echo "$(m max_coupler_force_event_N) < 5000" | bc -l)" -eq 1 ]
	# Without --full: empty.
	sim_metrics "$out" --model lumped --rate 20 --duration 110 --leader-brake 80 "$BATS_TEST_TMPDIR/exp.csv"
	[ "$(m max_coupler_force_event_N)" = "" ]
}
