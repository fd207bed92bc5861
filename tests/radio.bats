#!/usr/bin/env bats
# Radio loss on the leader-to-follower link (lib/comms, doc/controller.md
# section 17): messages sent in a loss window are lost, counted, and the
# age of the freshest message tells a stale link.  Test program:
# tests/c/comms_loss.c (exact counts: the messages are sent at k/100 s,
# each exactly in or out of a window).
bats_require_minimum_version 1.5.0

setup() {
	load helper
	CL="$TBIN/comms_loss"
}

@test "radio loss: exactly the 152 messages sent in [2, 3.5) and [6, 6.02) are lost, under both policies, disturbances on and off" {
	for d in on off; do
		for pol in latest inorder; do
			run -0 "$CL" lose "$d" "$pol"
			[ "$(kv n_lost)" -eq 152 ]
			[ "$(kv delivered_from_window)" -eq 0 ]
			# Delays drawn for lost messages too: the rest keep theirs.
			[ "$(kv same_delays)" -eq 1000 ]
		done
	done
	# Disturbances off: every message outside the windows delivered.
	run -0 "$CL" lose off latest
	[ "$(kv n_delivered)" -eq 848 ]
}

@test "radio loss: the message age grows through a window and is back within the delay bound after it" {
	run -0 "$CL" age on
	# Bound: delay max 0.045 + 8*0.010 s plus one 0.01 s period (comms.h).
	assert_close "$(kv age_bound_s)" 0.135 1e-12
	# The last message before the window was sent at 1.99 s; at 3.49 s
	# it is 1.5 s old (exact up to the k/100 rounding).
	assert_close "$(kv max_age_inside_s)" 1.5 1e-12
	[ "$(kv none_before_first)" -eq 1 ]
	run -0 "$CL" age off
	[ "$(kv max_age_outside_s)" = 0.000000 ]
	[ "$(kv age_after_s)" = 0.000000 ]
}

@test "radio: the leader's brake state arrives as it was sent" {
	run -0 "$CL" brake
	[ "$(kv brake_level)" -eq 1 ]
	[ "$(kv brake_fraction)" = 0.5 ]
	[ "$(kv brake_t_s)" = 0.97 ]
}

@test "radio loss: an empty, NaN-ended or 17th window is refused by the link's check" {
	run -0 "$CL" params
}

@test "comms_loss: an unknown check is a usage error" {
	run -2 "$CL" lose sometimes latest
	assert_output --partial usage
}
