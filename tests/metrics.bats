#!/usr/bin/env bats
# metrics: summaries of gapref and trainsim streams (dyncouple(7),
# doc/model.md sections 8-9).  The trainsim streams here are synthetic, made
# with awk, so that every expected value is known in closed form.
bats_require_minimum_version 1.5.0

setup() {
	load helper
}


# A coupling run, 1 kHz, 0..70 s: the gap closes linearly and touches at
# t = 50 s, when coupled becomes 1.  f1 accelerates as 0.3 cos(2 pi t)
# before t = 30 s and 0.1 cos(2 pi t) after (a step of -0.2 m/s^2 at
# t = 30 s, where both have zero slope).  The end coupler force is
# 3 kN sin(2 pi t) once coupled, with one spike of -8 kN at t = 60 s.
# The relative speed at the joint is -0.02 m/s up to the contact
# (the latch stops it in the following millisecond).
coupling_stream() {
	awk 'BEGIN { pi = atan2(0, -1)
		print "t_s,gap_m,gap_ref_m,coupled,end_coupler_force_N,f1_acc_mps2,gap_rate_mps"
		for (i = 0; i <= 70000; i++) { t = i / 1000
			gap = t < 50 ? 1 - t / 50 : -0.001; c = t >= 50 ? 1 : 0
			a = (t < 30 ? 0.3 : 0.1) * cos(2 * pi * t)
			f = c ? 3000 * sin(2 * pi * t) : 0; if (i == 60000) f = -8000
			printf "%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g\n", t, gap, gap, c, f, a, i <= 50000 ? -0.02 : 0 } }'
}

# A decoupling run, 1 kHz, 0..80 s: coupled until t = 40 s, in contact
# (gap -0.1 mm) until 40.5 s, then the gap oscillates, touching twice
# (amplitudes 2 and 3 mm, contact force 2e6 N/m * gap, so 4 and 6 kN),
# then opens.  A tension spike of 9 kN at t = 10 s while coupled.
# f1 accelerates as 0.05 cos(pi t).
decoupling_stream() {
	awk 'BEGIN { pi = atan2(0, -1)
		print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2"
		for (i = 0; i <= 80000; i++) { t = i / 1000
			c = t < 40 ? 1 : 0
			if (t < 40.5) gap = -0.0001
			else if (t < 50.5) gap = 0.002 * sin(0.2 * pi * (t - 40.5))
			else if (t < 60.5) gap = 0.003 * sin(0.2 * pi * (t - 40.5))
			else gap = 0.01 + 0.001 * (t - 60.5)
			f = gap <= 0 ? 2e6 * gap : 0; if (i == 10000) f = 9000
			printf "%.17g,%.17g,%d,%.17g,%.17g\n", t, gap, c, f, 0.05 * cos(pi * t) } }'
}

# A sinusoidal acceleration AMP cos(2 pi F t) sampled every DT s (each
# step jittered by +-JITTER of itself), coupling at t = 2 s, 0..4 s.
sine_stream() {
	awk -v amp="$1" -v f="$2" -v dt="$3" -v jit="$4" 'BEGIN { pi = atan2(0, -1); srand(7)
		print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2"
		for (t = 0; t <= 4; t += dt * (1 + jit * (2 * rand() - 1)))
			printf "%.17g,%.17g,%d,0,%.17g\n", t, (t < 2 ? 1 : 0), (t >= 2 ? 1 : 0), amp * cos(2 * pi * f * t) }'
}

@test "metrics: a gapref stream gives the absolute maxima" {
	run -0 sh -c "'$BIN/gapref' --shape tanh --process couple --d0 34 --hr 0.082 --tm 60 2>/dev/null | '$BIN/metrics'"
	assert_line --index 0 "max_gap_rate_mps,max_gap_acc_mps2,max_gap_jerk_mps3"
	# Closed forms d0 hr/2, d0 hr^2 2/(3 sqrt 3), d0 hr^3 (doc/model.md s.3),
	# sampled at 100 Hz: the rate and jerk peak on a sample (t = 90 s),
	# 1e-12; the acceleration peak is between samples, 1e-6.
	assert_close "$(echo "$output" | csv_col max_gap_rate_mps)" 1.394 1e-12
	assert_close "$(echo "$output" | csv_col max_gap_acc_mps2)" 0.087994339364181676 1e-6
	assert_close "$(echo "$output" | csv_col max_gap_jerk_mps3)" 0.018746512 1e-12
}

@test "metrics: --label columns come first, in order, quoted where needed" {
	run -0 sh -c "'$BIN/gapref' --shape exp --process couple 2>/dev/null | '$BIN/metrics' --label shape=exp --label note='a, b' --label rg_mm=-5"
	assert_line --index 0 "shape,note,rg_mm,max_gap_rate_mps,max_gap_acc_mps2,max_gap_jerk_mps3"
	assert_line --index 1 --regexp '^exp,"a, b",-5,1\.36'
	run -0 python3 -c 'import csv,sys; r=list(csv.DictReader(sys.stdin)); print(r[0]["note"], r[0]["rg_mm"])' <<<"$output"
	assert_output "a, b -5"
}

@test "metrics: a coupling run: coupling time, forces, acceleration and jerk" {
	coupling_stream >"$BATS_TEST_TMPDIR/c.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/c.csv"
	assert_line --index 0 "coupling_time_s,decoupling_time_s,max_end_coupler_force_N,max_acc_mps2,max_jerk_mps3,max_acc_10s_mps2,max_jerk_10s_mps3,impacts,max_impact_force_N,release_time_s,release_contacts,max_release_contact_force_N,contact_speed_kmh,max_end_coupler_force_10s_N,process_time_s,process_length_m,max_comfort_jerk_mps3,max_comfort_jerk_10s_mps3,min_gap_m,event_time_s,leader_brake_time_s,follower_brake_time_s,unplanned_contact_time_s,unplanned_contact_speed_kmh,max_end_coupler_force_event_N,leader_stop_time_s,leader_stop_dist_m,follower_stop_time_s,follower_stop_dist_m,max_wheel_slide,max_coupler_force_event_N"
	# The first row with coupled = 1 is t = 50 s exactly.
	[ "$(echo "$output" | csv_col coupling_time_s)" = 50 ]
	# Closing at 0.02 m/s on the last row before the touch: 0.072 km/h
	# (1e-12).
	assert_close "$(echo "$output" | csv_col contact_speed_kmh)" 0.072 1e-12
	# No decoupling: no decoupling time, no impacts (empty fields).
	[ "$(echo "$output" | csv_col decoupling_time_s)" = "" ]
	[ "$(echo "$output" | csv_col impacts)" = "" ]
	[ "$(echo "$output" | csv_col max_impact_force_N)" = "" ]
	# The -8 kN spike, as a magnitude; exact.  It is at t = 60 s, the end
	# of the 10 s window after coupling (both ends included).
	[ "$(echo "$output" | csv_col max_end_coupler_force_N)" = 8000 ]
	[ "$(echo "$output" | csv_col max_end_coupler_force_10s_N)" = 8000 ]
	# |a| peaks at 0.3 over the run (t = 0) and 0.1 in [50, 60] s; 1e-9.
	assert_close "$(echo "$output" | csv_col max_acc_mps2)" 0.3 1e-9
	assert_close "$(echo "$output" | csv_col max_acc_10s_mps2)" 0.1 1e-9
	# Within 10 s of coupling the jerk is the filtered sine's:
	# 0.1 * 2 pi * 1 / sqrt(1 + (1/10)^4) (jerk.h); 1e-3 relative.
	assert_close "$(echo "$output" | csv_col max_jerk_10s_mps3)" "$(awk 'BEGIN { print 0.1 * 2 * atan2(0, -1) / sqrt(1 + 1e-4) }')" 1e-3
	# Over the run it is the filter's answer to the -0.2 m/s^2 step,
	# D w exp(-pi/4) = 0.2 * 20 pi * exp(-pi/4) = 5.733 (jerk.h), plus at
	# most 0.1 * 2 pi * sin(2 pi * 0.018) of the sine: 2 %.
	assert_close "$(echo "$output" | csv_col max_jerk_mps3)" "$(awk 'BEGIN { pi = atan2(0, -1); print 0.2 * 20 * pi * exp(-pi / 4) }')" 0.02
}

@test "metrics: a decoupling run: decoupling time, impacts and their force" {
	decoupling_stream >"$BATS_TEST_TMPDIR/d.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/d.csv"
	# Stream starts coupled: no coupling time.
	[ "$(echo "$output" | csv_col coupling_time_s)" = "" ]
	# Released at 40 s, in contact until 40.5 s: the first gap > 0 is at
	# the next sample, 40.501 s (1e-12).
	assert_close "$(echo "$output" | csv_col decoupling_time_s)" 40.501 1e-12
	[ "$(echo "$output" | csv_col release_time_s)" = 40 ]
	# Two separate contacts after decoupling, the larger 6 kN (1e-9),
	# both after the faces had parted by 2 mm: impacts, no release
	# contact.  No gap_rate_mps column and no coupling: no contact speed.
	[ "$(echo "$output" | csv_col impacts)" = 2 ]
	assert_close "$(echo "$output" | csv_col max_impact_force_N)" 6000 1e-9
	[ "$(echo "$output" | csv_col release_contacts)" = 0 ]
	[ "$(echo "$output" | csv_col max_release_contact_force_N)" = 0 ]
	[ "$(echo "$output" | csv_col contact_speed_kmh)" = "" ]
	# The largest force of the run is the 9 kN tension spike, exact; within
	# 10 s of the decoupling time it is the first touch's 4 kN (gap -2 mm
	# on the sample t = 48 s; 1e-9).
	[ "$(echo "$output" | csv_col max_end_coupler_force_N)" = 9000 ]
	assert_close "$(echo "$output" | csv_col max_end_coupler_force_10s_N)" 4000 1e-9
	# a = 0.05 cos(pi t): |a| 0.05 (1e-9); jerk 0.05 pi / sqrt(1 + 0.05^4)
	# over the run and within 10 s of decoupling (1e-3).
	j=$(awk 'BEGIN { print 0.05 * atan2(0, -1) / sqrt(1 + 0.05 ^ 4) }')
	assert_close "$(echo "$output" | csv_col max_acc_mps2)" 0.05 1e-9
	assert_close "$(echo "$output" | csv_col max_acc_10s_mps2)" 0.05 1e-9
	assert_close "$(echo "$output" | csv_col max_jerk_mps3)" "$j" 1e-3
	assert_close "$(echo "$output" | csv_col max_jerk_10s_mps3)" "$j" 1e-3
}

# A decoupling with a rebound, 100 Hz, 0..20 s: released at 5 s, the
# faces part at 5.5 s (the decoupling time) by at most A1 m and touch
# from 5.7 s to 5.8 s (force 1 kN); they part again, by at most A2 m,
# and touch from T2 s for 0.1 s (force 2 kN); then they open for good.
rebound_stream() {
	awk -v a1="$1" -v a2="$2" -v t2="$3" 'BEGIN { pi = atan2(0, -1); j2 = 100 * t2
		print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2"
		for (i = 0; i <= 2000; i++) { t = i / 100; f = 0
			if (i < 550) { gap = -0.0001; f = -500 }
			else if (i < 570) gap = a1 * sin(pi * (i - 549) / 21)
			else if (i < 580) { gap = -0.00005; f = -1000 }
			else if (i < j2) gap = a2 * sin(pi * (i - 579) / (j2 - 579))
			else if (i < j2 + 10) { gap = -0.00005; f = -2000 }
			else gap = 0.01 * (i - j2 - 9)
			printf "%.17g,%.17g,%d,%.17g,0\n", t, gap, t < 5 ? 1 : 0, f } }'
}

@test "metrics: a contact within the release is a release contact, a later one an impact" {
	# man metrics, "Contacts after a decoupling": the release lasts until
	# the faces have been 1 mm apart, at most 0.5 s after the decoupling
	# time.  Rebound after 0.2 mm at 5.7 s (0.2 s: release contact, 1 kN),
	# then 3 mm of separation and a contact at 9 s (impact, 2 kN).  Exact.
	rebound_stream 0.0002 0.003 9 >"$BATS_TEST_TMPDIR/r.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/r.csv"
	[ "$(echo "$output" | csv_col decoupling_time_s)" = 5.5 ]
	[ "$(echo "$output" | csv_col release_contacts)" = 1 ]
	[ "$(echo "$output" | csv_col max_release_contact_force_N)" = 1000 ]
	[ "$(echo "$output" | csv_col impacts)" = 1 ]
	[ "$(echo "$output" | csv_col max_impact_force_N)" = 2000 ]
	# The pressed phase before the decoupling time (500 N) is neither.
	# The old definition (every contact after the decoupling time an
	# impact): --separation 0, or --release-window 0.
	for o in "--separation 0" "--release-window 0"; do
		run -0 "$BIN/metrics" $o "$BATS_TEST_TMPDIR/r.csv"
		[ "$(echo "$output" | csv_col release_contacts)" = 0 ]
		[ "$(echo "$output" | csv_col impacts)" = 2 ]
		[ "$(echo "$output" | csv_col max_impact_force_N)" = 2000 ]
	done
	# Faces 1.5 mm apart before the first touch: the release was over, an
	# impact although it came 0.2 s after the decoupling time.
	rebound_stream 0.0015 0.003 9 >"$BATS_TEST_TMPDIR/r.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/r.csv"
	[ "$(echo "$output" | csv_col release_contacts)" = 0 ]
	[ "$(echo "$output" | csv_col impacts)" = 2 ]
	# ... but a release contact with --separation 0.002.
	run -0 "$BIN/metrics" --separation 0.002 "$BATS_TEST_TMPDIR/r.csv"
	[ "$(echo "$output" | csv_col release_contacts)" = 1 ]
	[ "$(echo "$output" | csv_col impacts)" = 1 ]
	# The second contact after only 0.5 mm of separation, 0.6 s after the
	# decoupling time: the window is over, an impact (the follower not
	# pulled clear); with a 1 s window it is a second release contact.
	rebound_stream 0.0002 0.0005 6.1 >"$BATS_TEST_TMPDIR/r.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/r.csv"
	[ "$(echo "$output" | csv_col release_contacts)" = 1 ]
	[ "$(echo "$output" | csv_col impacts)" = 1 ]
	run -0 "$BIN/metrics" --release-window 1 "$BATS_TEST_TMPDIR/r.csv"
	[ "$(echo "$output" | csv_col release_contacts)" = 2 ]
	[ "$(echo "$output" | csv_col impacts)" = 0 ]
	[ "$(echo "$output" | csv_col max_impact_force_N)" = 0 ]
	[ "$(echo "$output" | csv_col max_release_contact_force_N)" = 2000 ]
}

@test "metrics: the contact speed is the closing speed before the touch, not the rebound on the coupled row" {
	# The coupling stream with the first coupled row's rate +0.005 m/s (the
	# draft gears already pushing the faces apart): the contact speed is
	# still the 0.02 m/s closing of the row before, 0.072 km/h (1e-12),
	# not -0.018 km/h.
	coupling_stream | awk -F, 'BEGIN { OFS = "," } $1 == "50" { $7 = 0.005 } { print }' \
	    >"$BATS_TEST_TMPDIR/c.csv"
	grep -q '^50,-0.001,-0.001,1,.*,0.005$' "$BATS_TEST_TMPDIR/c.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/c.csv"
	assert_close "$(echo "$output" | csv_col contact_speed_kmh)" 0.072 1e-12
	# A stream that is in contact already on the row before the latch has
	# no row before the touch: the coupled row's rate (0.005 m/s opening).
	coupling_stream | awk -F, 'BEGIN { OFS = "," } NR == 50001 { $2 = -0.0001 } NR == 50002 { $7 = 0.005 } { print }' \
	    >"$BATS_TEST_TMPDIR/c2.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/c2.csv"
	assert_close "$(echo "$output" | csv_col contact_speed_kmh)" -0.018 1e-12
}

# A decoupling under tension, 100 Hz, 0..20 s: released at 5 s with the
# draft gears stretched, so the faces are 1.2 mm apart on the decoupling
# row (5 s) already; they open to A m at 5.05 s, close linearly from
# 5.1 s, touch from 5.2 s to 5.3 s (180 N), then open for good.
tension_release_stream() {
	awk -v a="$1" 'BEGIN { pi = atan2(0, -1)
		print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2"
		for (i = 0; i <= 2000; i++) { t = i / 100; f = 0
			if (i < 500) { gap = 0.0012; f = 1500 }
			else if (i < 510) gap = 0.0012 + (a - 0.0012) * sin(pi * (i - 500) / 10)
			else if (i < 520) gap = 0.0012 * (519 - i) / 9 + 0.00001
			else if (i < 530) { gap = -0.00002; f = -180 }
			else gap = 0.001 * (i - 529)
			printf "%.17g,%.17g,%d,%.17g,0\n", t, gap, t < 5 ? 1 : 0, f } }'
}

@test "metrics: a release under tension: the separation counts from the gap at the decoupling time" {
	# man metrics, "Contacts after a decoupling": the faces start 1.2 mm
	# apart (the coupler was in tension); they open to 1.8 mm, 0.6 mm more,
	# and close 0.2 s after the decoupling time: the draft gears' rebound,
	# a release contact (180 N), not an impact.  Exact.
	tension_release_stream 0.0018 >"$BATS_TEST_TMPDIR/t.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/t.csv"
	[ "$(echo "$output" | csv_col decoupling_time_s)" = 5 ]
	[ "$(echo "$output" | csv_col release_contacts)" = 1 ]
	[ "$(echo "$output" | csv_col max_release_contact_force_N)" = 180 ]
	[ "$(echo "$output" | csv_col impacts)" = 0 ]
	# Opened to 2.5 mm, 1.3 mm beyond the gap at the release: parted, so
	# the same touch is an impact.
	tension_release_stream 0.0025 >"$BATS_TEST_TMPDIR/t.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/t.csv"
	[ "$(echo "$output" | csv_col release_contacts)" = 0 ]
	[ "$(echo "$output" | csv_col impacts)" = 1 ]
	[ "$(echo "$output" | csv_col max_impact_force_N)" = 180 ]
}

@test "metrics: the draft gears' rebound of a real decoupling is a release contact" {
	# Measured: exponential decoupling, RG@DI 8 mm, seed 11, default
	# vehicle: one contact 0.11 s after the decoupling time, 533 N (seeds
	# 1 and 11 of 1-40 touch again at 8 mm; seed 27, 755 N, did on the
	# rail it named before a seed was one rail), measured while the gap
	# estimate integrated the relative speed through the latched phase;
	# held at the coupler's deflection (doc/controller.md section 14) the
	# contact is 599 N, still one release contact.  Counted as an impact
	# before the release contacts were told apart; now a release
	# contact, no impact.
	"$BIN/gapref" --shape exp --process decouple --d0 34 --tm 25 >"$BATS_TEST_TMPDIR/ref.csv" 2>/dev/null
	"$BIN/trainsim" --track "$TOP/data/track-synthetic.csv" --seed 11 --rg 0.008 \
	    "$BATS_TEST_TMPDIR/ref.csv" >"$BATS_TEST_TMPDIR/run.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/run.csv"
	[ "$(echo "$output" | csv_col impacts)" = 0 ]
	[ "$(echo "$output" | csv_col release_contacts)" = 1 ]
	assert_close "$(echo "$output" | csv_col max_release_contact_force_N)" 599 0 1
	run -0 "$BIN/metrics" --separation 0 "$BATS_TEST_TMPDIR/run.csv"
	[ "$(echo "$output" | csv_col impacts)" = 1 ]
}

@test "metrics: a decoupling without any later contact has 0 impacts" {
	awk 'BEGIN { print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2"
		for (i = 0; i <= 100; i++) { t = i / 10; printf "%.17g,%.17g,%d,0,0\n", t, t < 5 ? 0 : t - 5, t < 3 ? 1 : 0 } }' >"$BATS_TEST_TMPDIR/n.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/n.csv"
	# The stream ends 4.9 s after the decoupling time: said on stderr.
	[[ "$stderr" == *"the run ends 4.9 s after the decoupling time"* ]]
	assert_close "$(echo "$output" | csv_col decoupling_time_s)" 5.1 1e-12
	# Released at the first row with coupled = 0 (t = 3 s): pressed
	# together for 2.1 s, which counts as no impact.
	[ "$(echo "$output" | csv_col release_time_s)" = 3 ]
	[ "$(echo "$output" | csv_col impacts)" = 0 ]
	[ "$(echo "$output" | csv_col max_impact_force_N)" = 0 ]
}

@test "metrics: a run without events leaves the event fields empty" {
	printf 't_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2\n0,1,0,0,0.1\n1,1,0,0,-0.2\n' >"$BATS_TEST_TMPDIR/e.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/e.csv"
	# |a| and the jerk peak on the last sample: warned; the force is 0
	# throughout, no maximum to warn about.
	[[ "$stderr" == *"max_acc_mps2 is reached at t = 1 s"* ]]
	[[ "$stderr" == *"max_jerk_mps3 is reached at t = 1 s"* ]]
	[[ "$stderr" != *max_end_coupler_force_N* ]]
	# Fields: no events (empty), force 0, |a| 0.2, then the jerk: the
	# filter starts at rest and after 1 s of the ramp from 0.1 to -0.2
	# has settled on its slope, 0.3 m/s^3 (decay exp(-zeta w t) = e^-44;
	# tolerance 1e-9).
	# The comfort jerk (field 17) has a value, its 10 s maximum none, and
	# the smallest gap before any coupling is 1 m; the 12 columns of the
	# safety events are empty (no leader_brake or radio_loss column).
	[ "$(echo "$output" | sed -n 2p | cut -d, -f1-4,6-16,18-)" = ",,0,0.2,,,,,,,,,,,,,1,,,,,,,,,,,," ]
	assert_close "$(echo "$output" | csv_col max_jerk_mps3)" 0.3 1e-9
}

@test "metrics: a run maximum within the last second, a 10 s window cut short: warnings" {
	# The force still grows when the run ends (a coupling at 2 s, the
	# force 1 kN * t up to 4 s): its maximum, 4 kN, is on the last sample.
	# The run ends 2 s after the coupling: the _10s columns cover 2 s.
	awk 'BEGIN { print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2"
		for (i = 0; i <= 400; i++) { t = i / 100; printf "%.17g,%.17g,%d,%.17g,0\n", t, t < 2 ? 1 : 0, (t >= 2), (t >= 2) ? 1000 * t : 0 } }' >"$BATS_TEST_TMPDIR/w.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/w.csv"
	[ "$(echo "$output" | csv_col max_end_coupler_force_N)" = 4000 ]
	[ "$(echo "$output" | csv_col max_end_coupler_force_10s_N)" = 4000 ]
	[[ "$stderr" == *"warning: max_end_coupler_force_N is reached at t = 4 s, within 1 s of the last sample (t_s '4')"* ]]
	[[ "$stderr" == *"warning: the run ends 2 s after the coupling time: the _10s columns cover less than 10 s"* ]]
	# Neither warning on the coupling stream: its maximum is at 60 s of 70.
	coupling_stream >"$BATS_TEST_TMPDIR/c.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/c.csv"
	[ "$stderr" = "" ]
}

@test "metrics: jerk of a sinusoid at the cutoff, and with jittered sampling" {
	# At f = fc the jerk is 2 pi f A / sqrt 2 (jerk.h); 1e-3 relative.
	sine_stream 0.2 10 0.0002 0 >"$BATS_TEST_TMPDIR/s.csv"
	run -0 --separate-stderr "$BIN/metrics" --jerk-cutoff 10 "$BATS_TEST_TMPDIR/s.csv"
	assert_close "$(echo "$output" | csv_col max_jerk_10s_mps3)" "$(awk 'BEGIN { print 0.2 * 20 * atan2(0, -1) / sqrt(2) }')" 1e-3
	# The same stream with a 40 Hz cutoff: 2 pi f A / sqrt(1 + 1/256).
	run -0 --separate-stderr "$BIN/metrics" --jerk-cutoff 40 "$BATS_TEST_TMPDIR/s.csv"
	assert_close "$(echo "$output" | csv_col max_jerk_10s_mps3)" "$(awk 'BEGIN { print 0.2 * 20 * atan2(0, -1) / sqrt(1 + 1 / 256) }')" 1e-3
	# 2 Hz sampled at 2 ms +-50 % (non-uniform), default 10 Hz cutoff:
	# 2 pi 2 A / sqrt(1 + 0.2^4); 1e-3 relative.
	sine_stream 0.1 2 0.002 0.5 >"$BATS_TEST_TMPDIR/j.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/j.csv"
	assert_close "$(echo "$output" | csv_col max_jerk_10s_mps3)" "$(awk 'BEGIN { print 0.1 * 4 * atan2(0, -1) / sqrt(1 + 0.0016) }')" 1e-3
}

@test "metrics: constant memory: a 100 times longer stream needs no more memory" {
	[ -x /usr/bin/time ] || { echo "/usr/bin/time is missing: apt-get install time"; return 1; }
	small=$( { /usr/bin/time -f '%M' sh -c "'$BIN/gapref' --shape exp --process couple --dt 0.01 2>/dev/null | '$BIN/metrics' >/dev/null"; } 2>&1 | tail -n 1)
	big=$( { /usr/bin/time -f '%M' sh -c "'$BIN/gapref' --shape exp --process couple --dt 0.0001 2>/dev/null | '$BIN/metrics' >/dev/null"; } 2>&1 | tail -n 1)
	# Peak resident set (kB) of the last process, metrics; within 512 kB.
	echo "small $small kB, big $big kB"
	[ "$big" -le $((small + 512)) ]
}

@test "metrics: bad data exits 1 naming file, line and column" {
	f="$BATS_TEST_TMPDIR/bad.csv"
	printf 't_s,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3\n0,0,0,0\n0.5,0,0,0\n0.5,0,0,0\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f:4: t_s: time does not increase: '0.5'"
	printf 't_s,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3\n1,0,0,0\n0.5,0,0,0\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f:3: t_s: time does not increase: '0.5'"
	printf 't_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2\n0,1,0,0,0\n1,1,2,0,0\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f:3: coupled: must be 0 or 1: '2'"
	printf 't_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2\n0,1,0,0,nan\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f:2: f1_acc_mps2: not finite: 'nan'"
	printf 't_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2\n0,1,0,-inf,0\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f:2: end_coupler_force_N: not finite: '-inf'"
	printf 't_s,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3\n0,x,0,0\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f:2: gap_rate_mps: not a number: 'x'"
	printf 't_s,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3\n0,,0,0\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f:2: gap_rate_mps: empty field: ''"
	printf 't_s,gap_m,coupled,end_coupler_force_N\n0,1,0,0\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f:1: f1_acc_mps2: missing column (a trainsim stream needs it)"
	printf 't_s,gap_m\n0,1\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f:1: gap_rate_mps: missing column (neither a gapref nor a trainsim stream)"
	printf 't_s,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output --partial "no data rows"
	run -1 "$BIN/metrics" </dev/null
	assert_output --partial "metrics: <stdin>: empty input"
	printf 't_s,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3\n0,"1,0,0\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output --partial "unterminated quoted field"
	printf 't_s,gap_rate_mps,gap_acc_mps2,gap_jerk_mps3\n0,1,0\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output --partial "metrics: $f:2: expected 4 fields, found 3"
	printf 't_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2\n0,1,0,0,-1e308\n1e-300,1,0,0,1e308\n' >"$f"
	run -1 "$BIN/metrics" "$f"
	assert_output "metrics: $f: the jerk overflows (accelerations too large for their time steps)"
	run -1 "$BIN/metrics" "$BATS_TEST_TMPDIR/none.csv"
	assert_output --partial "none.csv: No such file or directory"
}

@test "metrics: bad options exit 2 naming the option" {
	run -2 "$BIN/metrics" --label 1x=3
	assert_output --partial "metrics: --label: key must start with a letter: '1x=3'"
	run -2 "$BIN/metrics" --label shape
	assert_output --partial "metrics: --label: not key=value: 'shape'"
	run -2 "$BIN/metrics" --label a=1 --label a=2
	assert_output --partial "metrics: --label: duplicate key: 'a=2'"
	run -2 "$BIN/metrics" --label impacts=3
	assert_output --partial "metrics: --label: key is a metric's column: 'impacts=3'"
	run -2 "$BIN/metrics" --jerk-cutoff 0
	assert_output --partial "metrics: --jerk-cutoff: must be in (0, 1000000000]: '0'"
	run -2 "$BIN/metrics" --jerk-cutoff ten
	assert_output --partial "metrics: --jerk-cutoff: not a finite number: 'ten'"
	run -2 "$BIN/metrics" --separation -0.001
	assert_output --partial "metrics: --separation: must be in [0, 1]: '-0.001'"
	run -2 "$BIN/metrics" --release-window soon
	assert_output --partial "metrics: --release-window: not a finite number: 'soon'"
	run -2 "$BIN/metrics" --precision 0
	assert_output --partial "metrics: --precision: must be in [1, 17]: '0'"
	run -2 "$BIN/metrics" a.csv b.csv
	assert_output --partial "metrics: b.csv: extra operand"
	run -2 "$BIN/metrics" --window 5
	assert_output --partial "metrics: --window: unknown option"
	# A usage error is its reason and a pointer to --help, not the synopsis.
	assert_line --index 1 "Try 'metrics --help'."
	[ "${#lines[@]}" -eq 2 ]
}

@test "metrics: writing to /dev/full exits 1" {
	run -1 sh -c "'$BIN/metrics' --help >/dev/full"
	assert_output "metrics: write error: No space left on device"
	run -1 sh -c "'$BIN/gapref' --shape exp --process couple 2>/dev/null | '$BIN/metrics' >/dev/full"
	assert_output "metrics: write error: No space left on device"
}

@test "metrics: output reads in python csv, gnuplot and datamash" {
	coupling_stream | "$BIN/metrics" --label case=c1 >"$BATS_TEST_TMPDIR/m.csv"
	decoupling_stream | "$BIN/metrics" --label case=d1 | sed 1d >>"$BATS_TEST_TMPDIR/m.csv"
	run -0 python3 -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); print(len(r), r[0]["coupling_time_s"], r[1]["impacts"], repr(r[0]["impacts"]))' "$BATS_TEST_TMPDIR/m.csv"
	assert_output "2 50 2 ''"
	run -0 datamash -H -t, max max_end_coupler_force_N <"$BATS_TEST_TMPDIR/m.csv"
	[ "$(echo "$output" | tail -n 1)" = 9000 ]
	run -0 gnuplot -e "set datafile separator comma; stats '$BATS_TEST_TMPDIR/m.csv' using 4 nooutput; print STATS_max"
	[ "$output" = 9000.0 ]
}

@test "metrics: --help is the man page's synopsis, --version the version" {
	assert_help_and_version metrics
}

@test "metrics: the man page's examples run" {
	run_man_examples metrics 2
	assert_output --partial "tanh,1.39"
	assert_output --partial "exp,1.363"
}

@test "examples/table2.sh prints the article's Table 2" {
	run -0 --separate-stderr bash "$TOP/examples/table2.sh"
	assert_line --index 0 "shape,max_gap_rate_mps,max_gap_acc_mps2,max_gap_jerk_mps3"
	tanh=$(echo "$output" | grep '^tanh,')
	exp=$(echo "$output" | grep '^exp,')
	# Article Table 2, tanh: 1.39 m/s, 0.09 m/s^2, 0.02 m/s^3 (two digits,
	# so half a unit of the last digit); exp: 1.363 m/s (0.0005 m/s).
	assert_close "$(echo "$tanh" | cut -d, -f2)" 1.39 0 0.005
	assert_close "$(echo "$tanh" | cut -d, -f3)" 0.09 0 0.005
	assert_close "$(echo "$tanh" | cut -d, -f4)" 0.02 0 0.005
	assert_close "$(echo "$exp" | cut -d, -f2)" 1.363 0 0.0005
	# The exp acceleration is amax itself (doc/model.md s.3).
	assert_close "$(echo "$exp" | cut -d, -f3)" 0.2175 1e-12
	[[ "$stderr" == *"implied d0 34.07"* ]]
}

@test "examples/figure5.sh draws a PNG, or says gnuplot is missing" {
	run -0 bash "$TOP/examples/figure5.sh" "$BATS_TEST_TMPDIR/f5.png"
	assert_output --partial "wrote $BATS_TEST_TMPDIR/f5.png"
	# PNG signature, and more than an empty canvas.
	[ "$(head -c 8 "$BATS_TEST_TMPDIR/f5.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]
	[ "$(wc -c <"$BATS_TEST_TMPDIR/f5.png")" -gt 20000 ]
	run -0 env GNUPLOT=/nonexistent/gnuplot bash "$TOP/examples/figure5.sh" "$BATS_TEST_TMPDIR/none.png"
	assert_output --partial "not found; install gnuplot"
	[ ! -e "$BATS_TEST_TMPDIR/none.png" ]
}

# ---- The process and the length of track it occupies (process_*) ----

# A stream of 100 rows a second, 0..60 s: the reference's transition
# (column transition) from T0 to T1 s, coupled from C0 to C1 s (a
# coupling when C0 > 0, a decoupling when C0 = 0), the leader at
# 20 + 0.1 t m/s (linear: the trapezoidal rule integrates it exactly).
# The gap is 1 m apart when not coupled.
process_stream() {
	awk -v t0="$1" -v t1="$2" -v c0="$3" -v c1="$4" 'BEGIN {
		print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2,leader_v_mps,transition"
		for (i = 0; i <= 6000; i++) { t = i / 100; c = (t >= c0 && t < c1)
			printf "%.17g,%d,%d,0,0,%.17g,%d\n", t, c ? 0 : 1, c, 20 + 0.1 * t, (t >= t0 && t <= t1) } }'
}

@test "metrics: process time and length of a coupling and of a decoupling, in closed form" {
	# Coupling: transition from 10 s, coupled at 40 s: 30 s, and
	# int_10^40 (20 + 0.1 t) dt = 600 + 0.05 (40^2 - 10^2) = 675 m (1e-9).
	process_stream 10 50 40 99 >"$BATS_TEST_TMPDIR/c.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/c.csv"
	[ "$(echo "$output" | csv_col process_time_s)" = 30 ]
	assert_close "$(echo "$output" | csv_col process_length_m)" 675 1e-9
	# Decoupling: released at 20 s, the reference ends at 45 s: 25 s, and
	# 500 + 0.05 (45^2 - 20^2) = 581.25 m (1e-9).
	process_stream 20 45 0 20 >"$BATS_TEST_TMPDIR/d.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/d.csv"
	[ "$(echo "$output" | csv_col release_time_s)" = 20 ]
	[ "$(echo "$output" | csv_col process_time_s)" = 25 ]
	assert_close "$(echo "$output" | csv_col process_length_m)" 581.25 1e-9
}

@test "metrics: no process without the transition, the reference's end or the leader's speed" {
	# No transition column, or its fields empty: both empty.
	process_stream 10 50 40 99 | cut -d, -f1-6 >"$BATS_TEST_TMPDIR/a.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/a.csv"
	[ "$(echo "$output" | csv_col process_time_s),$(echo "$output" | csv_col process_length_m)" = , ]
	process_stream 10 50 40 99 | sed '2,$s/[01]$//' >"$BATS_TEST_TMPDIR/b.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/b.csv"
	[ "$(echo "$output" | csv_col process_time_s),$(echo "$output" | csv_col process_length_m)" = , ]
	# A decoupling whose run ends inside the transition: no end, empty.
	process_stream 20 99 0 20 >"$BATS_TEST_TMPDIR/e.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/e.csv"
	[ "$(echo "$output" | csv_col process_time_s)" = "" ]
	# No leader_v_mps: the time, not the length.
	process_stream 10 50 40 99 | cut -d, -f1-5,7 >"$BATS_TEST_TMPDIR/v.csv"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/v.csv"
	[ "$(echo "$output" | csv_col process_time_s),$(echo "$output" | csv_col process_length_m)" = 30, ]
	# A flag other than 0, 1 or empty is bad data.
	process_stream 10 50 40 99 | sed '5s/0$/2/' >"$BATS_TEST_TMPDIR/x.csv"
	run -1 "$BIN/metrics" "$BATS_TEST_TMPDIR/x.csv"
	assert_output "metrics: $BATS_TEST_TMPDIR/x.csv:5: transition: must be 0 or 1: '2'"
}

@test "process: gapref marks the transition, pre to pre + 2 tm, and trainsim carries it" {
	local s
	for s in tanh exp; do
		run -0 bash -c "'$BIN/gapref' --shape $s --process couple --pre 5 --tm 20 --post 5 --dt 0.5 2>/dev/null |
		    awk -F, 'NR > 1 && \$6 == 1 { if (!n++) a = \$1; b = \$1 } END { print n, a, b }'"
		[ "$output" = "81 5 45" ]
	done
	"$BIN/gapref" --shape exp --process couple --pre 5 --tm 20 --post 5 --dt 0.5 >"$BATS_TEST_TMPDIR/r.csv" 2>/dev/null
	# trainsim: 1 from the first to the last sample flagged, at its own
	# 100 Hz: 5 to 45 s, 4001 rows.
	run -0 bash -c "'$BIN/trainsim' --model lumped '$BATS_TEST_TMPDIR/r.csv' 2>/dev/null |
	    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[\$i] = i; next }
	        \$c[\"transition\"] == 1 { if (!n++) a = \$1; b = \$1 } END { print n, a, b }'"
	[ "$output" = "4001 5 45" ]
	# A reference without the column: trainsim's is empty (the last
	# column but t_end_s, 1 s).
	cut -d, -f1-5,7 "$BATS_TEST_TMPDIR/r.csv" >"$BATS_TEST_TMPDIR/r6.csv"
	run -0 bash -c "'$BIN/trainsim' --model lumped --duration 1 '$BATS_TEST_TMPDIR/r6.csv' 2>/dev/null | sed -n 2p"
	[[ "$output" == *,,1 ]]
	# Bad flags: not 0 or 1, and a second transition.
	sed '4s/,0,80$/,0.5,80/' "$BATS_TEST_TMPDIR/r.csv" >"$BATS_TEST_TMPDIR/bad.csv"
	run -1 "$BIN/trainsim" --model lumped "$BATS_TEST_TMPDIR/bad.csv"
	assert_output "trainsim: $BATS_TEST_TMPDIR/bad.csv:4: transition: must be 0 or 1: '0.5'"
	sed '100s/,0,80$/,1,80/' "$BATS_TEST_TMPDIR/r.csv" >"$BATS_TEST_TMPDIR/two.csv"
	run -1 "$BIN/trainsim" --model lumped "$BATS_TEST_TMPDIR/two.csv"
	assert_output "trainsim: $BATS_TEST_TMPDIR/two.csv:100: transition: a second transition (one reference, one transition): '1'"
}

# The leader of a lumped run without disturbances on a level straight
# track stays at the speed it starts at (every run starts in equilibrium
# at the cruising speed, man trainsim), so the length is 80/3.6 m/s times
# the time; 1e-9 relative covers the rounding of 4500-18000 trapezoids.
@test "process: lumped, no disturbances: the length is the cruising speed times the time" {
	run -0 bash -c "'$BIN/gapref' --shape exp --process couple 2>/dev/null |
	    '$BIN/trainsim' --model lumped --no-noise 2>/dev/null | '$BIN/metrics' 2>/dev/null"
	t=$(echo "$output" | csv_col process_time_s)
	# From the transition's start, --pre 30 s, to the coupling time.
	[ "$t" = "$(awk -v c="$(echo "$output" | csv_col coupling_time_s)" 'BEGIN { print c - 30 }')" ]
	assert_close "$(echo "$output" | csv_col process_length_m)" "$(awk -v t="$t" 'BEGIN { printf "%.17g", t * 80 / 3.6 }')" 1e-9
	# Decoupling, tanh (tm 90 s): from the command at 30 s to the
	# reference's end at 30 + 2 x 90 s: 180 s, 4000 m.
	run -0 bash -c "'$BIN/gapref' --shape tanh --process decouple 2>/dev/null |
	    '$BIN/trainsim' --model lumped --no-noise 2>/dev/null | '$BIN/metrics' 2>/dev/null"
	[ "$(echo "$output" | csv_col process_time_s)" = 180 ]
	assert_close "$(echo "$output" | csv_col process_length_m)" 4000 1e-9
}

@test "process: 2D with disturbances: the length is the first car's displacement" {
	run -0 bash -c "'$BIN/gapref' --shape exp --process couple 2>/dev/null |
	    '$BIN/trainsim' --full --track '$TOP/data/track-synthetic.csv' 2>/dev/null >'$BATS_TEST_TMPDIR/f.csv'"
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/f.csv"
	len=$(echo "$output" | csv_col process_length_m)
	# car1_x_m at the coupling row minus at the transition's first row:
	# the trapezoid of its vibrating speed within 1e-4 m.
	dx=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	    $c["transition"] == 1 && !s { s = 1; x0 = $c["car1_x_m"] }
	    $c["coupled"] == 1 { printf "%.17g\n", $c["car1_x_m"] - x0; exit }' "$BATS_TEST_TMPDIR/f.csv")
	assert_close "$len" "$dx" 0 1e-4
	# and the ATO holds the speed: within 1e-3 of 80/3.6 m/s times the time.
	assert_close "$len" "$(awk -v t="$(echo "$output" | csv_col process_time_s)" 'BEGIN { print t * 80 / 3.6 }')" 1e-3
}

# The article's infrastructure argument (doc/model.md section 10: "the
# exponential reference gives shorter processes, hence less track to
# equip"), on its four base cases (doc/validation.md).
@test "process: the exponential reference occupies less track than the tanh, coupling and decoupling" {
	run -0 --separate-stderr bash "$TOP/examples/cases.sh"
	len() { echo "$output" | grep "^$1,$2," | cut -d, -f"$(echo "$output" | head -n 1 | tr , '\n' | grep -nx process_length_m | cut -d: -f1)"; }
	local p
	for p in couple decouple; do
		[ -n "$(len exp $p)" ]
		[ -n "$(len tanh $p)" ]
		awk -v e="$(len exp $p)" -v t="$(len tanh $p)" 'BEGIN { exit !(e < t) }'
	done
	# Lengths (m) at 80 km/h: exp couple below 1 km, tanh above 2 km.
	awk -v e="$(len exp couple)" -v t="$(len tanh couple)" 'BEGIN { exit !(e < 1000 && t > 2000) }'
}

# An acceleration AMP cos(2 pi F t) (or, with F = 0, the ramp AMP t)
# sampled every DT s (each step jittered by +-JITTER of itself), 0..60 s,
# coupling at t = 40 s: the comfort filter (0.5 Hz, its slowest pole
# decaying as exp(-cos(3 pi/8) 2 pi 0.5 t), e^-48 by 40 s) has settled
# in the 10 s window.
comfort_stream() {
	awk -v amp="$1" -v f="$2" -v dt="$3" -v jit="$4" 'BEGIN { pi = atan2(0, -1); srand(11)
		print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2"
		for (t = 0; t <= 60; t += dt * (1 + jit * (2 * rand() - 1)))
			printf "%.17g,%.17g,%d,0,%.17g\n", t, (t < 40 ? 1 : 0), (t >= 40 ? 1 : 0),
			    (f > 0 ? amp * cos(2 * pi * f * t) : amp * t) }'
}

@test "metrics: the comfort jerk's filter against its closed form (gain, ramp, jittered sampling)" {
	local pi=3.141592653589793
	# Fourth-order Butterworth (jerk.h): a sinusoid keeps the jerk
	# amplitude 2 pi f A / sqrt(1 + (f/fc)^8): at fc 1/sqrt 2, at 2 fc
	# 1/sqrt 257 (a second-order filter would give 1/sqrt 17); 1e-3
	# relative.  The error is of second order in the step (the peak falls
	# up to half a sample off, the second section takes its input as
	# linear): at fc measured -1.6e-4 at 10 ms, -1.6e-6 at 1 ms; at 2 fc
	# -8.9e-4 at 10 ms, so sampled at 2 ms there.
	comfort_stream 0.2 0.5 0.01 0 >"$BATS_TEST_TMPDIR/s.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/s.csv"
	assert_close "$(echo "$output" | csv_col max_comfort_jerk_10s_mps3)" "$(awk -v pi=$pi 'BEGIN { print 0.2 * pi / sqrt(2) }')" 1e-3
	comfort_stream 0.2 1 0.002 0 >"$BATS_TEST_TMPDIR/s2.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/s2.csv"
	assert_close "$(echo "$output" | csv_col max_comfort_jerk_10s_mps3)" "$(awk -v pi=$pi 'BEGIN { print 0.2 * 2 * pi / sqrt(257) }')" 1e-3
	# --comfort-hz moves the cutoff: the 1 Hz stream at fc = 1 Hz.
	run -0 --separate-stderr "$BIN/metrics" --comfort-hz 1 "$BATS_TEST_TMPDIR/s2.csv"
	assert_close "$(echo "$output" | csv_col max_comfort_jerk_10s_mps3)" "$(awk -v pi=$pi 'BEGIN { print 0.2 * 2 * pi / sqrt(2) }')" 1e-3
	# Sampled at 10 ms +-50 % (non-uniform): the same gain at fc, 1e-3.
	comfort_stream 0.2 0.5 0.01 0.5 >"$BATS_TEST_TMPDIR/j.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/j.csv"
	assert_close "$(echo "$output" | csv_col max_comfort_jerk_10s_mps3)" "$(awk -v pi=$pi 'BEGIN { print 0.2 * pi / sqrt(2) }')" 1e-3
	# A ramp of the acceleration, 0.3 m/s^3: once settled the comfort jerk
	# is its slope (the filter's gain at 0 is 1); 1e-9.
	comfort_stream 0.3 0 0.01 0 >"$BATS_TEST_TMPDIR/r.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/r.csv"
	assert_close "$(echo "$output" | csv_col max_comfort_jerk_10s_mps3)" 0.3 1e-9
}

@test "metrics: --comfort-hz out of range or malformed exits 2" {
	run -2 "$BIN/metrics" --comfort-hz 0
	assert_line --index 0 "metrics: --comfort-hz: must be in (0, 1000000000]: '0'"
	run -2 "$BIN/metrics" --comfort-hz 1x
	assert_line --index 0 "metrics: --comfort-hz: not a finite number: '1x'"
}

# The exponential decoupling without disturbances, RG@DI 0, 4 and 8 mm
# (measured 0.048, 0.050 and 0.061 m/s^3): the comfort jerk of the
# release rises with RG@DI.
@test "metrics: the comfort jerk of a no-noise exponential decoupling rises with RG@DI" {
	local rg v prev=0
	"$BIN/gapref" --shape exp --process decouple >"$BATS_TEST_TMPDIR/ref.csv" 2>/dev/null
	for rg in 0 0.004 0.008; do
		run -0 bash -c "'$BIN/trainsim' --no-noise --rg $rg --quiet '$BATS_TEST_TMPDIR/ref.csv' | '$BIN/metrics' 2>/dev/null"
		v=$(echo "$output" | csv_col max_comfort_jerk_10s_mps3)
		echo "RG@DI $rg m: max_comfort_jerk_10s_mps3 $v"
		awk -v v="$v" -v p="$prev" 'BEGIN { exit !(v > p && v < 0.9) }'
		prev=$v
	done
}

# Cruising with the default disturbances the 10 Hz jerk of the car body
# exceeds 0.9 m/s^3 (measured 2.0) from the track's excitation alone,
# the comfort jerk stays far below it (measured 0.048).
@test "metrics: cruising with the default disturbances: the 10 Hz jerk above 0.9 m/s^3, the comfort jerk below" {
	run -0 bash -c "'$BIN/trainsim' --train coupled --track '$TOP/data/track-synthetic.csv' --duration 30 --quiet | '$BIN/metrics' 2>/dev/null"
	echo "$output"
	awk -v v="$(echo "$output" | csv_col max_jerk_mps3)" 'BEGIN { exit !(v > 0.9) }'
	awk -v v="$(echo "$output" | csv_col max_comfort_jerk_mps3)" 'BEGIN { exit !(v < 0.9) }'
}

@test "metrics: min_gap_m before a coupling, after a decoupling, empty when not defined" {
	# Coupling: the gap 1 - t/50 m on the rows before t = 50 s (1 kHz):
	# its last, 2e-5 m at 49.999 s (1e-9 relative).
	coupling_stream >"$BATS_TEST_TMPDIR/c.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/c.csv"
	assert_close "$(echo "$output" | csv_col min_gap_m)" 2e-5 1e-9
	# Decoupling: from the decoupling time on, the deepest contact,
	# 0.003 sin(0.2 pi (t - 40.5)) at t = 48 s: -3 mm (1e-9).
	decoupling_stream >"$BATS_TEST_TMPDIR/d.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/d.csv"
	assert_close "$(echo "$output" | csv_col min_gap_m)" -0.003 1e-9
	# Coupled throughout, and released but never apart: empty.
	printf 't_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2\n0,-0.001,1,0,0\n1,-0.001,1,0,0\n2,-0.001,0,0,0\n' >"$BATS_TEST_TMPDIR/e.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/e.csv"
	[ "$(echo "$output" | csv_col min_gap_m)" = "" ]
	head -n 3 "$BATS_TEST_TMPDIR/e.csv" >"$BATS_TEST_TMPDIR/e2.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/e2.csv"
	[ "$(echo "$output" | csv_col min_gap_m)" = "" ]
}

@test "metrics: a trainsim stream that ends before its planned end (t_end_s) exits 1 naming both times" {
	# A run that diverges: the exponential coupling with 2 s of radio
	# delay stops with exit 1 (at 87.85 s when measured), its rows so far
	# written; metrics refuses them.
	"$BIN/gapref" --shape exp --process couple >"$BATS_TEST_TMPDIR/ref.csv" 2>/dev/null
	run -1 bash -c "'$BIN/trainsim' --track '$TOP/data/track-synthetic.csv' --delay-mean 2 --quiet '$BATS_TEST_TMPDIR/ref.csv' 2>/dev/null >'$BATS_TEST_TMPDIR/cut.csv'"
	run -1 "$BIN/metrics" "$BATS_TEST_TMPDIR/cut.csv"
	assert_output --regexp "^metrics: $BATS_TEST_TMPDIR/cut.csv: stream ends at t = [0-9.]+ s before its planned end 110 s \(t_end_s\): not a complete run$"
	# A complete run, cut by head: the same, from standard input.
	"$BIN/trainsim" --model lumped --no-noise --quiet "$BATS_TEST_TMPDIR/ref.csv" >"$BATS_TEST_TMPDIR/full.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/full.csv"
	run -1 bash -c "head -n 5001 '$BATS_TEST_TMPDIR/full.csv' | '$BIN/metrics'"
	assert_output "metrics: <stdin>: stream ends at t = 49.99 s before its planned end 110 s (t_end_s): not a complete run"
	# Within half an output period is complete: the last row dropped of
	# a stream whose planned end is 5 ms after it (10 ms rows) passes;
	# 6 ms does not.
	printf 't_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2,t_end_s\n0,1,0,0,0,0.025\n0.01,1,0,0,0,0.025\n0.02,1,0,0,0,0.025\n' >"$BATS_TEST_TMPDIR/h.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/h.csv"
	sed 's/0\.025$/0.026/' "$BATS_TEST_TMPDIR/h.csv" >"$BATS_TEST_TMPDIR/h2.csv"
	run -1 "$BIN/metrics" "$BATS_TEST_TMPDIR/h2.csv"
	assert_output "metrics: $BATS_TEST_TMPDIR/h2.csv: stream ends at t = 0.02 s before its planned end 0.026 s (t_end_s): not a complete run"
	# Without the column (an older or hand-made stream) a cut stream is
	# summarised as before.
	head -n 5001 "$BATS_TEST_TMPDIR/full.csv" | cut -d, -f1-16 >"$BATS_TEST_TMPDIR/old.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/old.csv"
	# A planned end that changes between rows is bad data.
	sed '3s/0\.025$/0.03/' "$BATS_TEST_TMPDIR/h.csv" >"$BATS_TEST_TMPDIR/h3.csv"
	run -1 "$BIN/metrics" "$BATS_TEST_TMPDIR/h3.csv"
	assert_output "metrics: $BATS_TEST_TMPDIR/h3.csv:3: t_end_s: differs from the rows above: '0.03'"
}

# A brake event, 50 rows a second, 0..16 s (every kink on a row, so the
# trapezoids are exact): the leader at 10 m/s brakes in emergency at 2 s
# at 1 m/s^2 (v = 10 - (t - 2), at rest from 12 s: 50 m in 10 s); the
# follower at 11 m/s brakes at 2.5 s (11 - (t - 2.5), at rest from
# 13.5 s: 5.5 + 60.5 = 66 m in 11.5 s from the leader's brake).  The gap,
# 5 m, closes at 2 m/s from 2 s and touches at 4.5 s (coupled from
# then): a contact at 7.2 km/h after the event.  The end coupler force:
# a 500 kN spike at 1 s, before the event; 200 kN at 5 s.  The wheel
# slide: 0.001, 0.004 at 3 s.
brake_stream() {
	awk 'BEGIN { print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2,gap_rate_mps,leader_v_mps,follower_v_mps,leader_brake,follower_brake,radio_loss,wheel_slide"
		for (i = 0; i <= 800; i++) { t = i / 50
			vl = t < 2 ? 10 : (t < 12 ? 10 - (t - 2) : 0)
			vf = t < 2.5 ? 11 : (t < 13.5 ? 11 - (t - 2.5) : 0)
			c = i >= 225; gap = t < 2 ? 5 : (c ? -0.001 : 5 - 2 * (t - 2))
			rate = t < 2 ? 0 : (c ? 0 : -2)
			f = i == 50 ? 5e5 : (i == 250 ? -2e5 : (c ? 1e4 : 0))
			printf "%.17g,%.17g,%d,%.17g,0,%.17g,%.17g,%.17g,%d,%d,0,%.17g\n", t, gap, c, f, rate, vl, vf,
			    (t >= 2 ? 2 : 0), (t >= 2.5 ? 2 : 0), (i == 150 ? 0.004 : 0.001) } }'
}

@test "metrics: a brake event: its instants, the unplanned contact and its warning, the force after it, each train's stop (closed form)" {
	brake_stream >"$BATS_TEST_TMPDIR/b.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/b.csv"
	row=$output
	c() { echo "$row" | csv_col "$1"; }
	[ "$(c event_time_s)" = 2 ]
	[ "$(c leader_brake_time_s)" = 2 ]
	[ "$(c follower_brake_time_s)" = 2.5 ]
	# The touch at 4.5 s, its speed on the last row apart: 3.6 * 2 m/s.
	[ "$(c unplanned_contact_time_s)" = 4.5 ]
	assert_close "$(c unplanned_contact_speed_kmh)" 7.2 1e-12
	assert_close "$(c contact_speed_kmh)" 7.2 1e-12
	[[ "$stderr" == *"warning: an unplanned contact at t = 4.5 s, 2.5 s after the event, at 7.2 km/h: above the coupler's 5 km/h"* ]]
	# The force: the run's 500 kN spike came before the event.
	[ "$(c max_end_coupler_force_N)" = 500000 ]
	[ "$(c max_end_coupler_force_event_N)" = 200000 ]
	# The stops: trapezoids of piecewise-linear speeds (1e-9 relative).
	[ "$(c leader_stop_time_s)" = 10 ]
	assert_close "$(c leader_stop_dist_m)" 50 1e-9
	[ "$(c follower_stop_time_s)" = 11.5 ]
	assert_close "$(c follower_stop_dist_m)" 66 1e-9
	[ "$(c max_wheel_slide)" = 0.004 ]
	# Slower than the coupler's 5 km/h: no warning.
	sed 's/,-2,\([^,]*,[^,]*,2,\)/,-1,\1/' "$BATS_TEST_TMPDIR/b.csv" >"$BATS_TEST_TMPDIR/s.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/s.csv"
	assert_close "$(echo "$output" | csv_col unplanned_contact_speed_kmh)" 3.6 1e-12
	[[ "$stderr" != *unplanned* ]]
}

@test "metrics: a radio loss: the event at its start, the follower's stop from it; a pair latched before the event has no unplanned contact" {
	# Latched from 1 s (a planned coupling), messages lost in [3, 4), the
	# follower's fallback brake at 3.6 s from 5 m/s at 1 m/s^2: at rest
	# from 8.6 s, 5 * 0.6 + 12.5 = 15.5 m in 5.6 s from the loss's start;
	# the leader never brakes (no stop); the lumped model's empty
	# wheel_slide.
	awk 'BEGIN { print "t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2,gap_rate_mps,leader_v_mps,follower_v_mps,leader_brake,follower_brake,radio_loss,wheel_slide"
		for (i = 0; i <= 500; i++) { t = i / 50; c = t >= 1
			vf = t < 3.6 ? 5 : (t < 8.6 ? 5 - (t - 3.6) : 0)
			printf "%.17g,%.17g,%d,%d,0,0,5,%.17g,0,%d,%d,\n", t, (c ? -0.001 : 1 - t), c, (c ? 3000 : 0), vf,
			    (t >= 3.6 ? 2 : 0), (t >= 3 && t < 4) } }' >"$BATS_TEST_TMPDIR/l.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/l.csv"
	row=$output
	c() { echo "$row" | csv_col "$1"; }
	[ "$(c event_time_s)" = 3 ]
	[ "$(c leader_brake_time_s)" = "" ]
	[ "$(c follower_brake_time_s)" = 3.6 ]
	[ "$(c coupling_time_s)" = 1 ]
	[ "$(c unplanned_contact_time_s)" = "" ]
	[ "$(c unplanned_contact_speed_kmh)" = "" ]
	[ "$(c max_end_coupler_force_event_N)" = 3000 ]
	[ "$(c leader_stop_time_s)" = "" ]
	[ "$(c follower_stop_time_s)" = 5.6 ]
	assert_close "$(c follower_stop_dist_m)" 15.5 1e-9
	[ "$(c max_wheel_slide)" = "" ]
	[[ "$stderr" != *unplanned* ]]
}

@test "metrics: a bad brake level or loss flag exits 1 naming file, line and column" {
	brake_stream | sed '3s/,0,0,0,0\.001$/,0,7,0,0.001/' >"$BATS_TEST_TMPDIR/b.csv"
	run -1 "$BIN/metrics" "$BATS_TEST_TMPDIR/b.csv"
	assert_output "metrics: $BATS_TEST_TMPDIR/b.csv:3: follower_brake: must be 0, 1 or 2: '7'"
	brake_stream | sed '3s/,0,0\.001$/,0.5,0.001/' >"$BATS_TEST_TMPDIR/r.csv"
	run -1 "$BIN/metrics" "$BATS_TEST_TMPDIR/r.csv"
	assert_output "metrics: $BATS_TEST_TMPDIR/r.csv:3: radio_loss: must be 0 or 1: '0.5'"
}

@test "metrics: every coupler's largest force after the event, from the couplerN_force_N columns" {
	# coupler1 -3 kN before the brake at 1 s, then 2 kN; coupler2 -5 kN
	# at 2 s; coupler12 (an unrelated name, coupler12_deflection_m, read
	# as no force) 9 m: the largest after the event, 5 kN.
	printf '%s\n' t_s,gap_m,coupled,end_coupler_force_N,f1_acc_mps2,leader_brake,coupler1_force_N,coupler2_force_N,coupler12_deflection_m \
	    0,1,0,0,0,0,-3000,0,9 1,1,0,0,0,2,2000,0,9 2,1,0,0,0,2,0,-5000,9 3,1,0,0,0,2,0,0,9 >"$BATS_TEST_TMPDIR/c.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/c.csv"
	[ "$(echo "$output" | csv_col max_coupler_force_event_N)" = 5000 ]
	[ "$(echo "$output" | csv_col max_end_coupler_force_event_N)" = 0 ]
	cut -d, -f1-6 "$BATS_TEST_TMPDIR/c.csv" >"$BATS_TEST_TMPDIR/n.csv"
	run -0 --separate-stderr "$BIN/metrics" "$BATS_TEST_TMPDIR/n.csv"
	[ "$(echo "$output" | csv_col max_coupler_force_event_N)" = "" ]
}
