#!/usr/bin/env bats
# The follower controller (lib/dcctl) on the article's Eq 1 point-mass
# plant, and its disturbances: the radio link (lib/comms), the localisation
# errors (lib/sensors), the end-coupler state machine (lib/coupling).
# doc/model.md sections 6-8.  Test programs: tests/c/dcctl_pointmass.c
# and tests/c/disturb_check.c.
bats_require_minimum_version 1.5.0

setup() {
	load helper
	PM="$TBIN/dcctl_pointmass"
	DC="$TBIN/disturb_check"
	PLANT="$TBIN/dcctl_plant"
}

# pm ARGS...: one closed-loop run; its summary row is in $output.
pm() {
	run -0 "$PM" "$@"
	[ "${#lines[@]}" -eq 2 ]
}

# v NAME: the field NAME of the summary row in $output.
v() { echo "$output" | csv_col "$1"; }

# below A B: A < B (numbers), with a message naming both.
below() {
	awk -v a="$1" -v b="$2" 'BEGIN { if (a == "" || !(a + 0 < b + 0)) { printf "expected %s < %s\n", a, b; exit 1 } }'
}

# --- exact model, no disturbances: the 1 mm tracking bound ---

# wave_lag_m: the gap error's amplitude that the type-2 leader filter
# (lib/dcctl.h, w = 0.5 rad/s) leaves under the tracking law (triple pole
# 0.8) on the leader's speed wave (+-0.5 m/s, period 60 s: aL = A cos(W t),
# A = 0.5 W), in closed form.  The filter's aLf/aL = (sqrt2 w p + w^2)/D
# and jLf/aL = w^2 p/D, D = p^2 + sqrt2 w p + w^2; the law's error obeys
# (p + k)(p^2 + c1 p + c0) e = (jL - jLf) + (c1 + k)(aL - aLf)
#                            = p^2 (p + sqrt2 w + c1 + k)/D * aL,
# so |e| = A W^2 |jW + sqrt2 w + c1 + k| / (|D(jW)| |jW + 0.8|^3) = 13.58 mm.
# Without the filter's jerk (jLf = 0 in the law) it would be
# A W |D + (c1 + k) jW| / (|D| |jW + 0.8|^3) = 16.84 mm.
wave_lag_m() {
	awk 'BEGIN { W = 2 * atan2(0, -1) / 60; A = 0.5 * W; w = 0.5; k = 0.8; c1 = 1.6
		re = w * w - W * W; im = sqrt(2) * w * W
		n = A * W * W * sqrt((sqrt(2) * w + c1 + k)^2 + W * W)
		printf "%.17g", n / (sqrt(re * re + im * im) * (k * k + W * W)^1.5) }'
}

# exact_paths SHAPE PROCESS: the reference tracked with the leader
# cruising, and with the leader's speed wave, through both message paths:
# the leader's jerk sent (the complementary leader filter) and not sent
# (the path lib/dcsim uses: the type-2 filter, whose jerk estimate stands
# for jL).  Cruising, both paths are exact (the filter's jerk is 0):
# below 1 mm.  On the wave the jerk sent keeps it below 1 mm (measured
# 5.5-8.2 um); without it the error is the filter's lag, wave_lag_m,
# measured 0.16-0.18 % below the continuous-time closed form; allowed
# 1 %, twice the filter's discretisation w*dt = 0.5 %.  A jerk estimate
# of 0 gives 24 % more (16.84 mm).
exact_paths() {
	for j in "" --no-leader-jerk; do
		pm --shape "$1" --process "$2" $j
		below "$(v max_after_settle_m)" 1e-3
		[ "$(v sat_steps)" -eq 0 ]
	done
	pm --shape "$1" --process "$2" --leader wave --settle 30
	below "$(v max_after_settle_m)" 1e-3
	pm --shape "$1" --process "$2" --leader wave --settle 30 --no-leader-jerk
	echo "$1 $2, wave, no jerk: $(v max_after_settle_m) m, closed form $(wave_lag_m) m"
	assert_close "$(v max_after_settle_m)" "$(wave_lag_m)" 0.01
}

@test "dcctl: tanh coupling (d0 34 m, hr 0.082, tm 60 s), exact model: below 1 mm throughout, and dcsim's message path at its closed form" {
	# The tracking bound: below 1 mm after the initial transient; the run starts on
	# the reference, so there is none.  Measured 1.2e-6 m (dt 10 ms),
	# through both message paths (exact_paths).
	exact_paths tanh couple
	pm --shape tanh --process couple
	below "$(v max_trans_m)" 1e-5
}

@test "dcctl: exp coupling (amax 0.2175, tm 25 s, 3 sigma = 0.5 tm - 5), exact model: below 1 mm, and dcsim's message path at its closed form" {
	exact_paths exp couple
	pm --shape exp --process couple
	# Measured 2.6e-6 m; the profile closes the d0 it implies (doc/model.md s.3).
	below "$(v max_trans_m)" 2e-5
	assert_close "$(v d0_m)" 34.0745 0 1e-4
}

@test "dcctl: tanh decoupling (tm 90 s) and exp decoupling, exact model: below 1 mm, and dcsim's message path at its closed form" {
	# The tracking bound: below 1 mm; measured 1.3 um and 3.1 um (exact_paths).
	exact_paths tanh decouple
	exact_paths exp decouple
}

@test "dcctl: the reference read from bin/gapref is tracked the same as the closed forms" {
	[ -x "$BIN/gapref" ] || skip "bin/gapref not built"
	# The 1 mm tracking bound; gapref's rows at 10 ms, interpolated linearly.
	"$BIN/gapref" --shape tanh --process couple >"$BATS_TEST_TMPDIR/tanh.csv"
	pm --gapref "$BATS_TEST_TMPDIR/tanh.csv"
	below "$(v max_after_settle_m)" 1e-3
	# gapref warns that the article's exp profile exceeds 5 km/h (stderr).
	"$BIN/gapref" --shape exp --process decouple >"$BATS_TEST_TMPDIR/exp.csv" 2>/dev/null
	pm --gapref "$BATS_TEST_TMPDIR/exp.csv"
	below "$(v max_after_settle_m)" 1e-3
}

@test "dcctl: the ZOH compensation keeps the discretisation error first order small (dt 20 ms still < 1 mm)" {
	pm --shape exp --dt-ctl 0.02
	# Measured 9.6e-6 m at 20 ms, 2.6e-6 at 10 ms, 1.4e-6 at 1 ms.
	below "$(v max_after_settle_m)" 1e-4
}

@test "dcctl: the handover at a release (RG@DI 0-4 mm, nominal and release gains) continues the applied force by the predicted bump" {
	# Handed over as lib/dcsim does it: latched on the designed reference
	# (gap 0) until 20 s, the follower applying the leader's copied
	# command; at the release dcctl_start gets the lagged force and the
	# held command, which stays applied one more period; the law's first
	# command follows 10 ms later.  The target is then reference + RG@DI,
	# so e = -RG@DI.
	# 1. The command equal to the follower's own resistance (fa = u, the
	# follower cruises on): e' = e'' = 0 and the bump is tau*m*k*c0*e
	# (lib/dcctl.h; m = 302 866 kg, tau 0.3 s, k*c0 = pole^3), plus the
	# tanh reference's feedforward at 20 s (jerk 1e-9 m/s^3): measured
	# 0.016 N (pole 0.8) and 0.10 N (pole 5) off (0.15 N when the warm
	# start skipped the gap filter's period); allowed 1 N.
	# 2. 10 kN carried by the coupler (--latched-force: the command 10 kN
	# above the resistance, the lagged force 7.1 kN above): from the
	# release the follower accelerates, e'' = -aF, and the bump is the law
	# on the true state of that instant (first_pred_N, lib/dcctl.h's
	# formula on the plant's gap, speeds, acceleration and resistance
	# slope): measured within 0.03 N (0.08 N when the warm start skipped
	# the gap filter's period), allowed 1 N.  A lag model started
	# from the lagged force instead of the held command (one period off:
	# 3.3 % of the 2.9 kN difference) moves the bump by 27 N (pole 0.8)
	# and 330 N (pole 5); tests/mutate-ctl.sh has the breaks.
	for p in 0.8 5; do
		for rg in 0 0.001 0.002 0.004; do
			pm --shape tanh --process decouple --latched-until 20 --rg "$rg" --pole "$p"
			bump=$(awk -v p="$p" -v rg="$rg" 'BEGIN { printf "%.17g", -0.3 * 302865.98161168199 * p^3 * rg }')
			echo "pole $p rg $rg: first_jump $(v first_jump_N), predicted $bump"
			assert_close "$(v first_jump_N)" "$bump" 0 1
			[ "$(v sat_steps)" -eq 0 ]
			pm --shape tanh --process decouple --latched-until 20 --rg "$rg" --pole "$p" --latched-force 10000
			echo "pole $p rg $rg, 10 kN: first_jump $(v first_jump_N), law on the true state $(v first_pred_N)"
			assert_close "$(v first_jump_N)" "$(v first_pred_N)" 0 1
			[ "$(v sat_steps)" -eq 0 ]
		done
	done
	# And the loop pulls the gap onto reference + RG@DI afterwards.
	pm --shape tanh --process decouple --latched-until 20 --rg 0.004 --latched-force 10000
	below "$(v max_post_m)" 1e-3
}

@test "dcctl: with noise, dcctl_track during the latched phase removes the bump of a single noisy gap sample" {
	# Bump = tau*m*k*c0*e (lib/dcctl.h) = 46.5 kN/m times the gap error.
	# Started from one inter-train sample (std 0.025 m): bound 3 sigma,
	# 3.5 kN; measured 1.7 kN for seed 2.
	pm --shape tanh --process decouple --noise --seed 2
	below "$(awk -v x="$(v first_jump_N)" 'BEGIN { print x < 0 ? -x : x }')" 3500
	# Tracked for 20 s (filter 0.2 rad/s: error std 0.8 mm): bound 3 sigma,
	# 112 N; measured 26 N (27 N when the law took over at the release
	# instant itself, before the harness handed over as lib/dcsim does).
	pm --shape tanh --process decouple --noise --seed 2 --latched-until 20
	below "$(awk -v x="$(v first_jump_N)" 'BEGIN { print x < 0 ? -x : x }')" 112
}

@test "dcctl_handover: a warm dcctl_start runs the gap filter over the period since the last dcctl_track" {
	# lib/dcctl.h: the warm start's estimate is the one dcctl_track would
	# have reached over that period (the same input; exact equality); the
	# skipped period moved it by 3.9e-9 m in this check, 1 um of gap in
	# the 2D model's release (doc/controller.md section 14).
	run -0 "$TBIN/dcctl_handover" warm
	echo "$output"
}

@test "dcctl_handover: while latched the gap estimate is the coupler's deflection, not the drifting integral" {
	# lib/dcctl.h gap_latched: exact (0 m) over 30 s against a relative
	# speed bias of -0.08 mm/s, which without it holds the estimate
	# b/w = 0.4 mm off (measured 0.398 mm; doc/controller.md section 4).
	run -0 "$TBIN/dcctl_handover" latched
	echo "$output"
	run -2 "$TBIN/dcctl_handover"
}

@test "dcctl: dt_s = 0 takes the step from the time stamps (as a caller that does not track dt)" {
	pm --shape exp --process decouple --latched-until 20 --noise --seed 4
	a=$(v max_trans_m)
	pm --shape exp --process decouple --latched-until 20 --noise --seed 4 --dt-from-time
	# Same run up to the rounding of t - t_prev (1e-9 m allowed).
	assert_close "$(v max_trans_m)" "$a" 0 1e-9
}

# --- adaptation ---

@test "dcctl: resistance prior 30 % high: the adaptation brings the error below 1 mm within the 30 s hold" {
	# The tracking bound: back below 1 mm.  Measured: settles at 14.5 s, estimate
	# within 1 % at 10.5 s, peak error 12 mm before; after the hold
	# 0.10 mm with the leader's jerk sent, 0.10 mm without (dcsim's path).
	for j in "" --no-leader-jerk; do
		pm --shape tanh --res-error 0.3 --settle 30 $j
		below "$(v settle_1mm_s)" 30
		below "$(v max_after_settle_m)" 1e-3
		below "$(v adapt_1pct_s)" 30
	done
}

@test "dcctl: the leakage holds the converged estimate at its closed-form bias towards the prior" {
	# doc/controller.md section 3: with leakage sigma the estimate settles
	# l/(l + phi.Gamma.phi/(m*sigma)) of the prior's error away from the
	# truth, towards the prior.  At the end of the run the leader cruises
	# at vn = 80 km/h, so phi = (1, 1, 1), phi.Gamma.phi/m = 3*0.25/3 =
	# 0.25 1/s^2, l = 1 1/s, sigma = 2e-4 1/s: 1/(1 + 1250) = 8.0e-4 of
	# the prior's error, 30 % of the Davis resistance at 80 km/h
	# (1656.7 + 736.3 + 2963.0 N, doc/controller.md section 6): 1.284 N.
	# Measured 1.2844 N (-1.2844 N for a prior 30 % low); without leakage
	# 5e-5 N.  Allowed 1 % (the estimator's step l*dt = 1 %).
	bias=$(awk 'BEGIN { printf "%.17g", 0.3 * (1656.7 + 736.3 + 2963.0) / (1 + 0.25 / 2e-4) }')
	pm --shape tanh --res-error 0.3 --settle 30
	assert_close "$(v fr_err_final_N)" "$bias" 0.01
	pm --shape tanh --res-error -0.3 --settle 30
	assert_close "$(v fr_err_final_N)" "-$bias" 0.01
}

@test "dcctl: resistance prior 30 % low, exp coupling and tanh decoupling: below 1 mm after the hold" {
	pm --shape exp --res-error -0.3 --settle 30
	below "$(v max_after_settle_m)" 1e-3
	pm --shape tanh --process decouple --res-error -0.3 --settle 30
	below "$(v max_after_settle_m)" 1e-3
}

@test "dcctl: resistance 30 % off with a leader speed wave (+-0.5 m/s, 60 s): below 1 mm after the hold" {
	pm --shape tanh --res-error 0.3 --leader wave --settle 30
	below "$(v max_after_settle_m)" 1e-3
}

@test "dcctl: the leader filter: lag-free with the jerk transmitted, the closed-form lag without it" {
	# Leader speed wave +-0.5 m/s, period 60 s (aL up to 0.052 m/s^2).
	# Jerk transmitted: the complementary filter has no lag (5.5 um measured).
	pm --shape tanh --leader wave --settle 30
	below "$(v max_after_settle_m)" 1e-3
	# Jerk not transmitted: the type-2 filter's lag, wave_lag_m (13.58 mm)
	# within 1 % (measured 13.56 mm); with its jerk estimate left out of
	# the law it would be 16.84 mm, with no filter jerk at all likewise.
	pm --shape tanh --leader wave --settle 30 --no-leader-jerk
	assert_close "$(v max_after_settle_m)" "$(wave_lag_m)" 0.01
}

@test "dcctl: a vibrating leader acceleration (white, 0.06 m/s^2 std) is kept out of the command" {
	# 0.06 m/s^2: the std of the leader's first-car acceleration in the
	# 12-car 2D model at 80 km/h.  Unfiltered, the command jumps by 18 kN
	# RMS from step to step; the default 0.5 rad/s filter: 67 N measured.
	pm --shape tanh --leader-acc-noise 0.06 --leader-filter 0
	below 10000 "$(v du_rms_N)"
	pm --shape tanh --leader-acc-noise 0.06
	below "$(v du_rms_N)" 200
}

@test "dcctl: with a known grade of 10 per mille the error stays below 1 mm" {
	# The gradient force (27.5 kN) is known to the controller: the tracking bound of
	# 1 mm holds; measured 1.2 um.
	pm --shape tanh --grade 10
	below "$(v max_after_settle_m)" 1e-3
}

@test "dcctl: the measured-acceleration variant also tracks below 1 mm" {
	# The 1 mm tracking bound; measured 2.8 um.
	pm --shape exp --measured-acc
	below "$(v max_after_settle_m)" 1e-3
}

# --- initial conditions off the reference ---

@test "dcctl: from 2 m and 1 m/s off the reference it converges below 1 mm within the hold" {
	pm --shape tanh --gap-offset 2 --speed-offset 1 --settle 30
	# Measured: below 1 mm from 11.4 s on; no saturation needed.
	below "$(v settle_1mm_s)" 30
	below "$(v max_after_settle_m)" 1e-3
	pm --shape exp --gap-offset -2 --speed-offset -1 --settle 30
	below "$(v settle_1mm_s)" 30
	below "$(v max_after_settle_m)" 1e-3
}

@test "dcctl: from 20 m off and 3 m/s too fast, with saturation, it still converges" {
	pm --shape tanh --pre 60 --gap-offset -20 --speed-offset 3 --settle 60
	[ "$(v sat_steps)" -gt 0 ]
	below "$(v max_after_settle_m)" 1e-3
}

# --- saturation ---

@test "dcctl: a reference asking for 1 m/s^2 is reported as saturated, the command stays in the envelope" {
	pm --shape exp --amax 1.0
	[ "$(v sat_steps)" -gt 0 ]
	below 0 "$(v max_excess_N)"
	# Envelope (doc/model.md s.4, 4 motor cars): traction <= 4*920 kW / v,
	# brake >= -4*1100 kW / v; v > 20 m/s here, so |u| below 184 / 220 kN.
	below "$(v u_max_N)" 184001
	below -220001 "$(v u_min_N)"
}

@test "dcctl: the article's references need no saturation" {
	for s in tanh exp; do
		pm --shape "$s"
		[ "$(v sat_steps)" -eq 0 ]
	done
}

# --- with the disturbances (delay, localisation errors) ---

@test "dcctl: with delays and localisation errors and a braking leader the error stays bounded (3 seeds, 4 cases)" {
	# The leader brakes at 0.3 m/s^2 (jerk 0.3 m/s^3) from 40 s to 51 s,
	# inside every transition, so the message's age matters: Eq 8 brings
	# position and speed to now, the acceleration is the sent one.
	# Bounds: the GNSS gap error has std 0.071 m (doc/model.md s.7, two
	# trains); the filtered tracking error must stay well inside it.
	# Measured, seeds 1-3: 0.037 m in the transition (0.028 without the
	# delay), 0.022 m and 0.014 m/s within 5 cm of contact (tanh
	# decoupling: its contact window holds the braking).
	for c in "tanh couple" "exp couple" "tanh decouple" "exp decouple"; do
		set -- $c
		for seed in 1 2 3; do
			pm --shape "$1" --process "$2" --noise --seed "$seed" --leader brake
			echo "$1 $2 seed $seed: ${lines[1]}"
			below "$(v max_trans_m)" 0.06
			below "$(v max_pre_m)" 0.15
			below "$(v max_contact_m)" 0.03
			below "$(v max_contact_rate_err_mps)" 0.02
			[ "$(v sat_steps)" -eq 0 ]
		done
	done
	# The delay is in play: without it the same run differs (tanh
	# coupling, seed 1: 0.034 m against 0.025 m), and without Eq 8's speed
	# term (v_now = v_sent) the relative-speed bias of a*age, integrated
	# by the gap filter, breaks the bound (0.118 m).
	pm --shape tanh --process couple --noise --seed 1 --leader brake
	a=$(v max_trans_m)
	pm --shape tanh --process couple --noise --seed 1 --leader brake --delay-mean 0
	below "$(v max_trans_m)" "$(awk -v a="$a" 'BEGIN { print 0.9 * a }')"
	pm --shape tanh --process couple --noise --seed 1 --leader brake --no-extrapolate-speed
	below 0.06 "$(v max_trans_m)"
}

@test "dcctl: the disturbed run is reproducible: same seed, same bytes; another seed, another run" {
	run -0 "$PM" --shape exp --noise --seed 7
	a="$output"
	run -0 "$PM" --shape exp --noise --seed 7
	[ "$output" = "$a" ]
	run -0 "$PM" --shape exp --noise --seed 8
	[ "$output" != "$a" ]
}

@test "dcctl_pointmass: bad usage exits 2" {
	run -2 "$PM" --shape square
	run -2 "$PM" --res-error abc
	run -2 "$PM" extra
	run -1 "$PM" --gapref /nonexistent/file.csv
}

# --- comms ---

@test "comms: delay statistics, normal(45 ms, 10 ms), never negative" {
	run -0 "$DC" comms-stats 100000 1
	# doc/model.md s.7.  Sampling tolerance for 1e5 draws: the standard error
	# of the mean is 0.032 ms and of the std 0.022 ms; we allow 0.15 ms
	# (about 5 standard errors).  Truncation at 0 moves the mean < 1e-6 s.
	assert_close "$(kv mean_s)" 0.045 0 1.5e-4
	assert_close "$(kv std_s)" 0.010 0 1.5e-4
	below -1e-300 "$(kv min_s)"
}

@test "comms: Eq 8 is exact for a constant-speed leader; Eq 9 is its error under acceleration" {
	run -0 "$DC" comms-eq8 3
	# Exact up to rounding of x = 5000 m + v*t (1e-9 m allowed).
	below "$(kv max_pos_err_m)" 1e-9
	below "$(kv max_speed_err_mps)" 1e-12
	# Article Eq 9: 0.5*a*age^2 = 0.5*0.5*0.06^2 = 9e-4 m.
	assert_close "$(kv eq9_err_m)" 9e-4 1e-9
}

@test "comms: latest-wins never goes back in time and drops the overtaken; in-order loses nothing" {
	run -0 "$DC" comms-order latest
	[ "$(kv reordered)" -eq 0 ]
	[ "$(kv dropped)" -gt 0 ]
	[ $(( $(kv delivered) + $(kv dropped) + $(kv in_flight) )) -eq "$(kv sent)" ]
	run -0 "$DC" comms-order inorder
	[ "$(kv reordered)" -eq 0 ]
	[ "$(kv dropped)" -eq 0 ]
	[ $(( $(kv delivered) + $(kv in_flight) )) -eq "$(kv sent)" ]
}

# --- sensors ---

@test "sensors: GNSS/IMU error std 0.05 m, correlation time 2 s; gap error sqrt(2) larger; inter-train 0.025 m white" {
	run -0 "$DC" sensors-stats 1
	echo "$output"
	# Defaults (doc/model.md s.7 and lib/sensors.h): 20000 s of samples.  The
	# AR(1) with rho = exp(-0.05) has an effective 1e4 independent samples:
	# standard error of the std 0.7 %, allowed 3 %; of the lag-1
	# correlation time 1.5 %, allowed 10 % (15 % for the 1/e crossing).
	assert_close "$(kv gnss_std_m)" 0.05 0.03
	assert_close "$(kv gnss_corr_lag1_s)" 2.0 0.10
	assert_close "$(kv gnss_corr_1e_s)" 2.0 0.15
	assert_close "$(kv gap_far_std_m)" 0.0707107 0.03
	assert_close "$(kv gap_far_corr_lag1_s)" 2.0 0.10
	# 95 % within 0.1 m (article: "below 0.1 m at 95 %"), +-1 %.
	assert_close "$(kv gnss_frac_below_0.1m)" 0.9545 0 0.01
	# Inter-train: 2e5 white samples, std error 0.16 %, allowed 2 %;
	# lag-1 autocorrelation 0 +- 0.01 (4.5 standard errors).
	assert_close "$(kv its_std_m)" 0.025 0.02
	assert_close "$(kv its_rho1)" 0 0 0.01
	assert_close "$(kv its_frac_below_0.05m)" 0.9545 0 0.005
}

@test "sensors: same seed, same sequence; another seed, another" {
	run -0 "$DC" sensors-seq 42 200
	a="$output"
	[ "${#lines[@]}" -eq 200 ]
	run -0 "$DC" sensors-seq 42 200
	[ "$output" = "$a" ]
	run -0 "$DC" sensors-seq 43 200
	[ "$output" != "$a" ]
}

# --- coupling ---

@test "coupling: coupling latches at the first gap <= 0 and hands the follower to the leader's command" {
	run -0 "$DC" coupling
	assert_line "couple_start=open mode=0 cmd=0"
	# Gaps 0.5, 0.1, 0.001, -0.0005 at t = 0, 1, 2, 3: latch at t = 3,
	# and stays latched when the gap opens again (it takes tension).
	assert_line "couple_event t=3 ev=1"
	assert_line "couple_end=latched mode=1 cmd=1 coupling_time_s=3"
}

@test "coupling: decoupling releases at the command, separates at the first gap > 0, counts impacts" {
	run -0 "$DC" coupling
	assert_line "decouple_start=latched mode=1 cmd=1"
	assert_line "decouple_event t=1 ev=2"
	assert_line "decouple_event t=3 ev=4"
	assert_line "decouple_event t=4 ev=8"
	assert_line "decouple_event t=4.2 ev=16"
	# Two separate contact episodes; the largest force 8.5 kN (magnitude).
	assert_line "decouple_end=released mode=0 cmd=0 decoupling_time_s=3 impacts=2 max_impact_force_N=8500 first_impact_s=4"
	assert_line "bad_process=-1"
	assert_line "bad_command=-1"
}

@test "coupling: a release while the gap is already open is also the decoupling time" {
	run -0 "$DC" coupling
	# Latched with gap 1 mm (tension) before the command: still latched.
	assert_line "apart_before=latched"
	# COUPLING_EV_RELEASE | COUPLING_EV_SEPARATE = 2 | 4.
	assert_line "apart_event ev=6"
}

# --- stability margins (doc/controller.md section 13) ---

# kvf NAME: the first number after NAME= in $output.
kvf() { echo "$output" | tr ' ' '\n' | sed -n "s/^$1=//p" | head -n 1; }

@test "dcctl margins: the linearised loop (nominal and release gains) keeps its phase, delay, gain and tau margins" {
	# tests/c/dcctl_margins.c: the code's own discrete-time loop on the
	# Eq 1 plant, linearised at cruise, broken at the plant's input.
	# Measured (nominal, pole 0.8): phase margin 43.5 deg at 0.874 rad/s,
	# delay margin 0.868 s, gain margins 0.196 (lower, 0.27 rad/s) and
	# 185 (upper), stable for a plant tau up to 1.84 s.  Release (pole
	# 5): 52.2 deg at 5.0 rad/s, 0.182 s, 0.051 and 35.7, tau up to
	# 1.62 s.  Held with a few per cent of slack.
	run -0 "$TBIN/dcctl_margins" 0.8
	echo "$output"
	below "$(kv spectral_radius)" 1
	below 42 "$(kvf phase_margin_deg)"
	below 0.84 "$(kvf delay_margin_s)"
	below "$(echo "$output" | awk '/lower/ { sub(/.*gain_margin=/, ""); print $1 }')" 0.21
	below 150 "$(echo "$output" | awk '/upper/ { sub(/.*gain_margin=/, ""); print $1 }')"
	below 1.75 "$(kv tau_max_s)"
	run -0 "$TBIN/dcctl_margins" 5
	echo "$output"
	below 50 "$(kvf phase_margin_deg)"
	below 0.175 "$(kvf delay_margin_s)"
	below 1.55 "$(kv tau_max_s)"
}

@test "dcctl margins: extra input delay: stable at 0.9 of the delay margin, unstable at 1.1 times it (nominal and release gains)" {
	# A reference that holds (exp, amax 1e-4) and a 0.1 m initial error;
	# the plant's input is the command N control periods late.  The
	# linearised margins (tests/c/dcctl_margins.c): 0.868 s nominal,
	# 0.182 s with the release gains (pole 5).  Measured closed loop:
	# nominal, at 0.78 s (0.90x) back below 1 mm at 72 s, 4.9e-5 m after
	# the hold; at 0.95 s (1.09x) the oscillation grows into the envelope
	# (1.1 m, 5073 steps saturated).  Release: at 0.165 s (0.91x) below
	# 1 mm at 20 s; at 0.20 s (1.10x) a limit cycle in the envelope
	# (0.05 m, saturated throughout).  Stable: below 1 mm within the
	# 150 s hold and below 0.1 mm after it; unstable: more than 1000
	# steps saturated and above 10 mm after the hold (the stable runs:
	# below 0.1 mm).
	for c in "0.8 0.78 0.95" "5 0.165 0.20"; do
		set -- $c
		pm --shape exp --amax 1e-4 --pre 150 --gap-offset 0.1 --pole "$1" --input-delay "$2"
		echo "pole $1, delay $2 s: ${lines[1]}"
		below "$(v settle_1mm_s)" 150
		below "$(v max_post_m)" 1e-4
		pm --shape exp --amax 1e-4 --pre 150 --gap-offset 0.1 --pole "$1" --input-delay "$3"
		echo "pole $1, delay $3 s: ${lines[1]}"
		[ "$(v sat_steps)" -gt 1000 ]
		below 0.01 "$(v max_post_m)"
	done
}

@test "dcctl margins: the plant's tau and mass 10 % and 30 % off the controller's: stable, bounded, back below 1 mm" {
	# tanh coupling, exact resistance.  Measured max error in the
	# transition: tau x0.7/0.9/1.1/1.3: 3.6/1.2/1.2/3.7 mm; mass: 74/25/
	# 26/79 mm (the feedforward m*gr'' scales with the error until the
	# adaptation takes it for resistance); after it below 0.2 mm.
	# factor, tau bound, mass bound (m)
	for c in "0.9 0.002 0.03" "1.1 0.002 0.03" "0.7 0.005 0.09" "1.3 0.005 0.09"; do
		set -- $c
		pm --shape tanh --plant-tau "$1"
		below "$(v max_trans_m)" "$2"
		below "$(v max_post_m)" 1e-3
		pm --shape tanh --plant-mass "$1"
		below "$(v max_trans_m)" "$3"
		below "$(v max_post_m)" 1e-3
		[ "$(v sat_steps)" -eq 0 ]
	done
}

# --- the controller's plant is the model's ---

@test "dcctl: the controller's mass, lag, g, envelope and Davis prior are the model's follower (default EMU and --cars 12)" {
	# dcctl_params_plant against the arrays lib/train integrates
	# (tests/c/dcctl_plant.c): equal to rounding (relative 1e-12).
	for cars in 0 12; do
		run -0 "$PLANT" compare "$cars"
		echo "$output"
		for q in mass_kg grav_mass_kg tau_s g_mps2 n_motor; do
			assert_close "$(kv ctl_$q)" "$(kv model_$q)" 1e-12
		done
		below "$(kv envelope_rel_err)" 1e-12
		below "$(kv resistance_rel_err)" 1e-12
	done
	# The inertial mass includes the wheelsets' spin (doc/model.md s.4):
	# 280.8 t + 2*4*110/0.43^2 + 4*4*200/0.43^2 = 302.866 t.
	run -0 "$PLANT" compare 0
	assert_close "$(kv ctl_mass_kg)" "$(awk 'BEGIN { printf "%.17g", 280800 + 8 * 110 / 0.43^2 + 16 * 200 / 0.43^2 }')" 1e-12
}

@test "dcsim: in the 2D model the resistance estimate stays within 10 % of Davis while the follower brakes and drives" {
	[ -x "$BIN/gapref" ] && [ -x "$BIN/d0calc" ] || skip "bin/gapref, bin/d0calc not built"
	# Exponential decoupling and coupling (tm 25 s), seed 1, level track,
	# noise and irregularity on (tests/c/dcsim_adapt.c).  Bound: issue
	# 13's 10 %.  Measured 0.35 % / 0.47 % (decoupling, braking / driving)
	# and 0.46 % / 0.43 % (coupling); with the static mass the estimate
	# was off by 65 %.  The prior is Davis itself, so an estimate that
	# never moved would pass too: the coupling runs again from a prior
	# 30 % high and 30 % low, which only the adaptation (running through
	# the 30 s hold before the transition) can bring back: measured
	# 0.54 % / 0.59 % and 0.52 % / 0.46 %.  (Not the decoupling: the
	# estimate does not adapt while latched, and the follower brakes from
	# the release on, 30 % off then.)
	for c in "decouple 1" "couple 1" "couple 1.3" "couple 0.7"; do
		set -- $c
		"$BIN/d0calc" | "$BIN/gapref" --shape exp --process "$1" --d0 - \
		    --tm 25 >"$BATS_TEST_TMPDIR/$1.csv" 2>/dev/null
		run -0 "$TBIN/dcsim_adapt" "$BATS_TEST_TMPDIR/$1.csv" "$1" --prior "$2"
		echo "$1, prior x$2: $output"
		# Both phases are there: at least 5 s of each at 100 Hz.
		[ "$(kv brake_samples)" -gt 500 ]
		[ "$(kv drive_samples)" -gt 500 ]
		below "$(kv brake_max_rel_err)" 0.10
		below "$(kv drive_max_rel_err)" 0.10
	done
}

@test "dcctl: the envelope is min(F, P/v) for traction and brake, the brake fading below 8 km/h" {
	# doc/model.md s.4, 4 motor cars: 352 kN, 3.68 MW; brake 384 kN,
	# 4.4 MW.  Closed forms, relative 1e-12.
	run -0 "$PLANT" envelope 80
	assert_close "$(kv u_max_N)" "$(awk 'BEGIN { print 3.68e6 / (80 / 3.6) }')" 1e-12
	assert_close "$(kv u_min_N)" "$(awk 'BEGIN { print -4.4e6 / (80 / 3.6) }')" 1e-12
	run -0 "$PLANT" envelope 20
	assert_close "$(kv u_max_N)" 352000 1e-12
	assert_close "$(kv u_min_N)" -384000 1e-12
	# 5 km/h: the brake at 5/8 of 384 kN.
	run -0 "$PLANT" envelope 5
	assert_close "$(kv u_min_N)" -240000 1e-12
	run -0 "$PLANT" envelope 0
	assert_close "$(kv u_min_N)" 0 0 1e-9
}

# --- the decoupling handover in the full (2D) model ---

@test "dcsim: at the decoupling release the follower falls back, it does not pull towards the leader" {
	[ -x "$BIN/trainsim" ] && [ -x "$BIN/gapref" ] || skip "bin/trainsim, bin/gapref not built"
	# Secondary longitudinal elements at 0.6 m, track irregularity on,
	# RG@DI = 4 mm.  dcctl_start keeps the leader filter's state from the
	# latched phase: restarted at the raw, vibrating car-body acceleration
	# of that instant (0.053 m/s^2 against a filtered 0.000) it pushes the
	# follower's T/B up by about 7 kN within 0.5 s and the trains into
	# each other (doc/controller.md section 11).  Bounds: no rise above
	# 5 kN within 0.5 s, no contact above 3 kN.  The rise depends on the
	# rail: over seeds 1-6 it is 0.6 to 3.7 kN (seed 1: 3.6 kN) with the
	# latched phase's filters kept, 7.6 to 33 kN with them discarded (the
	# break H5 of tests/mutate-ctl.sh; seed 1: 13.9 kN).
	"$BIN/gapref" --shape exp --process decouple --d0 34 --tm 25 \
	    >"$BATS_TEST_TMPDIR/ref.csv" 2>/dev/null
	"$BIN/trainsim" --set trailer.secondary_long_height_m=0.6 \
	    --set motor.secondary_long_height_m=0.6 --rg 0.004 \
	    "$BATS_TEST_TMPDIR/ref.csv" >"$BATS_TEST_TMPDIR/run.csv" 2>/dev/null
	# The largest follower T/B within 0.5 s of the release, less the one
	# at the release.
	run -0 awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	    $c["coupled"] == 0 && t0 == "" { t0 = $c["t_s"]; f0 = $c["follower_tb_N"]; m = f0 }
	    t0 != "" && $c["t_s"] <= t0 + 0.5 && $c["follower_tb_N"] > m { m = $c["follower_tb_N"] }
	    END { printf "%.0f\n", m - f0 }' "$BATS_TEST_TMPDIR/run.csv"
	below "$output" 5000
	run -0 "$BIN/metrics" "$BATS_TEST_TMPDIR/run.csv"
	below "$(echo "$output" | csv_col max_impact_force_N)" 3000
}

@test "dcsim: at the release of a no-noise decoupling the gap estimate is within 0.05 mm of the true gap" {
	[ -x "$BIN/trainsim" ] && [ -x "$BIN/gapref" ] || skip "bin/trainsim, bin/gapref not built"
	# doc/controller.md section 14: while latched the estimate is the end
	# coupler's deflection; from the release (30 s) on it integrates the
	# trains' mass-averaged relative speed again, which differs from the
	# faces' by about 0.1 mm/s on the synthetic track's grades.  Measured
	# at the first command (30.01 s): -0.376 mm against -0.359 mm true
	# (0.017 mm); allowed 0.05 mm.  Integrating the relative speed while
	# latched gave -1.732 mm (1.37 mm off).
	"$BIN/gapref" --shape exp --process decouple --d0 34 --tm 25 \
	    >"$BATS_TEST_TMPDIR/ref.csv" 2>/dev/null
	"$BIN/trainsim" --no-noise --track "$TOP/data/track-synthetic.csv" \
	    --rg 0.004 --duration 30.05 "$BATS_TEST_TMPDIR/ref.csv" \
	    >"$BATS_TEST_TMPDIR/run.csv" 2>/dev/null
	run -0 awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	    $c["t_s"] > 30.005 && $c["t_s"] < 30.015 {
		d = $c["gap_est_m"] - $c["gap_m"]; print (d < 0 ? -d : d) }' \
	    "$BATS_TEST_TMPDIR/run.csv"
	[ "${#lines[@]}" -eq 1 ]
	below "$output" 5e-5
}

@test "examples/release-handover.sh: the first command it recovers from the applied force steps by tau*m*k*c0 per metre of RG@DI" {
	[ -x "$BIN/trainsim" ] && [ -x "$BIN/metrics" ] || skip "bin/trainsim, bin/metrics not built"
	# Up to the release the runs at RG@DI 2 and 4 mm are the same (same
	# seed; RG@DI enters the target only from the release on), so their
	# first commands differ by tau*m*k*c0*(4 - 2 mm) = 0.3 * 302 866 kg *
	# 125 1/s^3 * 0.002 m = 22 714.95 N (release gains, pole 5; lib/dcctl.h).
	# The example recovers each command from follower_tb_N by inverting
	# the lag; measured 22 714.9486 N.  Allowed 1 N: the inversion
	# multiplies the integrator's error in the lagged force by
	# 1/(1 - exp(-dt/tau)) = 30.5.
	DYNCOUPLE_BIN=$BIN OUT="$BATS_TEST_TMPDIR/runs.csv" RG="2 4" run -0 bash "$TOP/examples/release-handover.sh" 1 0
	[ "${#lines[@]}" -eq 3 ]
	d=$(awk -F, 'NR > 1 { s[$2] = $4 } END { printf "%.17g", s[2] - s[4] }' "$BATS_TEST_TMPDIR/runs.csv")
	assert_close "$d" "$(awk 'BEGIN { printf "%.17g", 0.3 * 302865.98161168199 * 125 * 0.002 }')" 0 1
}
