#!/usr/bin/env bats
# The scenario's safety events (lib/events, doc/controller.md "Braking and
# radio loss"): every refusal with its message quoting the text as typed,
# and a few acceptances.  Test program: tests/c/events_check.c, which
# parses options as a command would and checks them against a duration.
bats_require_minimum_version 1.5.0

setup() {
	load helper
	EV="$TBIN/events_check"
}

# refuse MESSAGE ARGS...: events_check ARGS exits 2 with exactly MESSAGE.
refuse() {
	local msg="$1"
	shift
	run -2 --separate-stderr "$EV" "$@"
	[ -z "$output" ]
	[ "$stderr" = "events_check: $msg" ] || {
		echo "expected: events_check: $msg"
		echo "got:      $stderr"
		return 1
	}
}

@test "events: the defaults are no event, reaction 0.4 s (d0calc's tr), timeout 0.2 s above the 0.135 s age floor" {
	run -0 "$EV" 60
	[ "$(kv leader_brake)" -eq 0 ]
	[ "$(kv n_loss)" -eq 0 ]
	[ "$(kv reaction_time_s)" = 0.4 ]
	[ "$(kv radio_timeout_s)" = 0.2 ]
	# 0.045 + 8*0.010 + 0.010 s (comms.h's delay bound and send period).
	assert_close "$(kv age_floor_s)" 0.135 1e-12
	[ "$(kv worst_case)" -eq 0 ]
}

@test "events: --leader-brake T is an emergency brake; service takes an optional fraction" {
	run -0 "$EV" 60 --leader-brake 5
	[ "$(kv t_s)" = 5 ]
	[ "$(kv level)" -eq 2 ]
	run -0 "$EV" 60 --leader-brake 5.5:emergency
	[ "$(kv t_s)" = 5.5 ]
	[ "$(kv level)" -eq 2 ]
	run -0 "$EV" 60 --leader-brake 0:service
	[ "$(kv level)" -eq 1 ]
	[ "$(kv fraction)" = 1 ]
	run -0 "$EV" 60 --leader-brake 12:service:0.5
	[ "$(kv level)" -eq 1 ]
	[ "$(kv fraction)" = 0.5 ]
}

@test "events: --radio-loss is repeatable; a window may last to the run's end; the rest of the options" {
	run -0 "$EV" 60 --radio-loss 1:2 --radio-loss 1.5:3 --radio-loss 50:60 \
	    --reaction-time 0 --radio-timeout 1e-1 --worst-case
	[ "$(kv n_loss)" -eq 3 ]
	[ "${lines[1]}" = loss=1:2 ]
	[ "${lines[3]}" = loss=50:60 ]
	[ "$(kv reaction_time_s)" = 0 ]
	[ "$(kv radio_timeout_s)" = 0.1 ]
	[ "$(kv worst_case)" -eq 1 ]
}

@test "events: --leader-brake refusals quote the text as typed" {
	refuse "--leader-brake: the time T is not a finite number: 'soon'" 60 --leader-brake soon
	refuse "--leader-brake: the time T is not a finite number: ''" 60 --leader-brake ''
	refuse "--leader-brake: the time T is not a finite number: ' 5'" 60 --leader-brake ' 5'
	refuse "--leader-brake: the time T is not a finite number: 'nan:service'" 60 --leader-brake nan:service
	refuse "--leader-brake: the time T is not a finite number: '0x10'" 60 --leader-brake 0x10
	refuse "--leader-brake: the time T must be at least 0: '-1'" 60 --leader-brake -1
	refuse "--leader-brake: unknown brake level (emergency, service or service:F): '5:soft'" 60 --leader-brake 5:soft
	refuse "--leader-brake: unknown brake level (emergency, service or service:F): '5:'" 60 --leader-brake 5:
	refuse "--leader-brake: unknown brake level (emergency, service or service:F): '5:emergency:1'" 60 --leader-brake 5:emergency:1
	refuse "--leader-brake: unknown brake level (emergency, service or service:F): '5:services'" 60 --leader-brake 5:services
	refuse "--leader-brake: the service fraction F is not a finite number: '5:service:'" 60 --leader-brake 5:service:
	refuse "--leader-brake: the service fraction F is not a finite number: '5:service:half'" 60 --leader-brake 5:service:half
	refuse "--leader-brake: the service fraction F must be in (0, 1]: '5:service:0'" 60 --leader-brake 5:service:0
	refuse "--leader-brake: the service fraction F must be in (0, 1]: '5:service:1.5'" 60 --leader-brake 5:service:1.5
	refuse "--leader-brake: one brake event a run, given twice: '6'" 60 --leader-brake 5 --leader-brake 6
	refuse "--leader-brake: the time T must be before the run's end (duration 60 s): '60:service'" 60 --leader-brake 60:service
}

@test "events: --radio-loss refusals quote the text as typed" {
	refuse "--radio-loss: T2 must be greater than T1: '5:3'" 60 --radio-loss 5:3
	refuse "--radio-loss: T2 must be greater than T1: '5:5'" 60 --radio-loss 5:5
	refuse "--radio-loss: expected T1:T2: '5'" 60 --radio-loss 5
	refuse "--radio-loss: T1 is not a finite number: ':3'" 60 --radio-loss :3
	refuse "--radio-loss: T2 is not a finite number: '1:'" 60 --radio-loss 1:
	refuse "--radio-loss: T2 is not a finite number: '1:2:3'" 60 --radio-loss 1:2:3
	refuse "--radio-loss: T2 is not a finite number: '1:inf'" 60 --radio-loss 1:inf
	refuse "--radio-loss: T1 must be at least 0: '-1:3'" 60 --radio-loss -1:3
	refuse "--radio-loss: T1 must be before the run's end (duration 60 s): '60:61'" 60 --radio-loss 60:61
	refuse "--radio-loss: T2 must be at most the run's duration (60 s): '50:70'" 60 --radio-loss 1:2 --radio-loss 50:70
}

@test "events: at most 16 radio loss windows" {
	local args=() i
	for i in $(seq 0 15); do args+=(--radio-loss "$i:$i.5"); done
	run -0 "$EV" 60 "${args[@]}"
	[ "$(kv n_loss)" -eq 16 ]
	refuse "--radio-loss: at most 16 windows: '20:21'" 60 "${args[@]}" --radio-loss 20:21
}

@test "events: --reaction-time and --radio-timeout refusals" {
	refuse "--reaction-time: not a finite number: 'fast'" 60 --reaction-time fast
	refuse "--reaction-time: must be in [0, 10]: '-0.1'" 60 --reaction-time -0.1
	refuse "--reaction-time: must be in [0, 10]: '11'" 60 --reaction-time 11
	refuse "--radio-timeout: must be in (0, 60]: '0'" 60 --radio-timeout 0
	refuse "--radio-timeout: not a finite number: '0.25s'" 60 --radio-timeout 0.25s
	refuse "--radio-timeout: must be in (0, 60]: '61'" 60 --radio-timeout 61
}
