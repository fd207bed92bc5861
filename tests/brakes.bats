#!/usr/bin/env bats
# The friction brake and its blending with the dynamic brake (lib/brakes,
# doc/controller.md section 17).  Test program: tests/c/brakes_check.c, which
# states each check's tolerance and its source (closed forms, the sum of
# the parts, the limits) and exits 1 naming the first that fails.
bats_require_minimum_version 1.5.0

setup() {
	load helper
	BC="$TBIN/brakes_check"
}

@test "brakes: the build-up follows the closed form of the first-order lag (RK4 within 1e-12)" {
	run -0 "$BC" step
	# 90% at tau*ln 10 = 1.3816 s for tau = 0.6 s (closed form).
	assert_close "$(kv t90_s)" 1.381551 1e-6
	assert_close "$(kv f_tau_frac)" 0.632120558829 1e-12
}

@test "brakes: service blending sums to the demand and keeps every part within its limit" {
	run -0 "$BC" blend
	[ "$(kv blend_cases)" -eq 8505 ]
}

@test "brakes: full service at 80 km/h takes the motor cars' dynamic envelope first" {
	run -0 "$BC" blend80
	# 4 motor cars * P_B/v = 4 * 1100 kW / (80/3.6 m/s) = 198 kN
	# (doc/model.md's dynamic brake, traction.h's envelope).
	assert_close "$(kv dynamic_N)" 198000 1e-12
	# 0.9 m/s^2 * (2*46779.1 + 4*52327.2) kg (closed form, brakes_check.c).
	assert_close "$(kv demand_N)" 272579.4 1e-6
	[ "$(kv shortfall_N)" = 0 ]
}

@test "brakes: emergency is friction alone at a_e*m_eff on every car, whatever the dynamic brake" {
	run -0 "$BC" emergency
	[ "$(kv emergency_dynamic_N)" = 0 ]
	# 1.2 m/s^2 * 46779.1 kg and 1.2 * 52327.2 kg.
	assert_close "$(kv emergency_trailer_N)" 56135.0 1e-4
	assert_close "$(kv emergency_motor_N)" 62792.6 1e-4
}

@test "brakes: a low adhesion limit caps each car at mu*m*g and reports the shortfall" {
	run -0 "$BC" adhesion
	# mu = 0.1: every car at 0.1*g*m, the train at 0.981 m/s^2 of static
	# mass, 0.909 of effective mass (the rotary mass brakes too).
	assert_close "$(kv adhesion01_decel_mps2)" 0.909216 1e-5
}

@test "brakes: a stopped car stays stopped; a stop ends without chatter, 1.7 mm past v0^2/2a" {
	run -0 "$BC" standstill
	assert_close "$(kv extra_m)" 0.001713 1e-3
	assert_close "$(kv creep_1pct_mps)" 0.004095237 1e-6
}

@test "brakes: the parameter and demand checks refuse each bad value and accept the defaults" {
	run -0 "$BC" params
}

@test "brakes_check: an unknown check is a usage error" {
	run -2 "$BC" nosuch
	assert_output --partial usage
}
