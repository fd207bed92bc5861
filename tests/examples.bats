#!/usr/bin/env bats
# The examples no other test runs (demo.sh, rg-sweep.sh, seeds.sh,
# safety.sh, d0-bisect.sh, safety-sensitivity.sh, safety-radio.sh,
# safety-after.sh, and through them sweep-common.sh and plot-run.sh), with small
# arguments so that each test takes seconds; and the exit status of an
# example whose tool fails inside a pipeline (bash's pipefail: the
# examples re-run themselves under bash when started with sh).
bats_require_minimum_version 1.5.0

setup() {
	load helper
	export DYNCOUPLE_BIN="$BIN" JOBS=2
	cd "$BATS_TEST_TMPDIR"
}

@test "examples/demo.sh: the main case's metrics row and its line beside the article (5 s run)" {
	TRAINSIM_OPTS="--duration 5" run -0 --separate-stderr bash "$TOP/examples/demo.sh" "$BATS_TEST_TMPDIR/d.png"
	assert_line --index 0 --partial "case,rg_mm,"
	assert_line --index 1 --partial "tanh_coupling,-5,"
	assert_line --index 2 "the trains did not couple within the run"
	# metrics' messages name the case, never the temporary file (gone once
	# the demo ends): a metrics that warns naming its file, as the real one
	# does when a maximum falls at the run's end.
	mkdir fake
	for t in d0calc gapref trainsim; do ln -s "$BIN/$t" fake/$t; done
	printf '#!/bin/sh\nfor f; do :; done\necho "metrics: $f: warning: test" >&2\nexec "%s/metrics" "$@"\n' "$BIN" >fake/metrics
	chmod +x fake/metrics
	DYNCOUPLE_BIN=$PWD/fake TRAINSIM_OPTS="--duration 5" run -0 --separate-stderr bash "$TOP/examples/demo.sh" "$BATS_TEST_TMPDIR/d.png"
	[[ "$stderr" == *"metrics: the demo run (tanh coupling, RG@CI -5 mm): warning: test"* ]]
	[[ "$stderr" != *"run.csv"* ]]
	command -v gnuplot >/dev/null || skip "gnuplot not installed: the PNG is not checked"
	[ "$(head -c 4 d.png | od -An -tx1 | tr -d ' \n')" = 89504e47 ]
}

@test "examples/demo.sh: a failing tool fails the demo, started with sh too" {
	TRAINSIM_OPTS="--no-such-option" run -2 sh "$TOP/examples/demo.sh" "$BATS_TEST_TMPDIR/d.png"
	assert_output --partial "trainsim: --no-such-option: unknown option"
}

@test "examples/rg-sweep.sh couple: one row a shape and RG@CI, in mm (lumped, 3 s runs)" {
	TRAINSIM_OPTS="--model lumped --duration 3" run -0 bash "$TOP/examples/rg-sweep.sh" couple
	assert_line --index 0 --partial "shape,process,rg_mm,d0_m,tm_s,hr_1ps,amax_mps2,warned,coupling_time_s,"
	[ "${#lines[@]}" -eq 11 ]
	[ "$(printf '%s\n' "${lines[@]:1}" | cut -d, -f1-3 | tr '\n' ' ')" = "tanh,couple,0 tanh,couple,-2.5 tanh,couple,-5 tanh,couple,-7.5 tanh,couple,-10 exp,couple,0 exp,couple,-2.5 exp,couple,-5 exp,couple,-7.5 exp,couple,-10 " ]
	run -2 bash "$TOP/examples/rg-sweep.sh" sideways
	assert_output "usage: rg-sweep.sh [couple|decouple|both]"
}

@test "examples/rg-sweep.sh: an option trainsim does not know fails the sweep" {
	TRAINSIM_OPTS="--no-such-option 1" run ! bash "$TOP/examples/rg-sweep.sh" couple
	assert_output --partial "no-such-option"
	TRAINSIM_OPTS="stray" run -2 bash "$TOP/examples/rg-sweep.sh" couple
	assert_output "TRAINSIM_OPTS: not an option: 'stray'"
}

@test "examples/seeds.sh: the runs over 2 seeds and the count of those that touched again (lumped, 4 s, release at 1 s)" {
	TRAINSIM_OPTS="--model lumped --duration 4 --command-time 1" run -0 bash "$TOP/examples/seeds.sh" exp 2 0 2
	assert_line --index 0 --partial "shape,process,"
	[ "${#lines[@]}" -eq 6 ]
	assert_line --index 5 --regexp '^impacts after release: RG@DI 0 mm: [0-2] of 2 seeds; RG@DI 2 mm: [0-2] of 2 seeds$'
}

@test "examples/safety.sh: one row a shape and brake instant, and a failing trainsim fails the study (lumped, brakes at 40 and 60 s)" {
	TRAINSIM_OPTS="--model lumped" BRAKES="40 60" run -0 --separate-stderr bash "$TOP/examples/safety.sh"
	assert_line --index 0 "shape,brake_t_s,gap_at_brake_m,closing_speed_at_brake_mps,min_gap_m,contact,contact_speed_kmh,max_end_coupler_force_N,trainsim_status"
	[ "${#lines[@]}" -eq 5 ]
	[ "$(printf '%s\n' "${lines[@]:1}" | cut -d, -f1,2 | tr '\n' ' ')" = "tanh,40 tanh,60 exp,40 exp,60 " ]
	TRAINSIM_OPTS="--no-such-option" BRAKES=40 run -2 sh "$TOP/examples/safety.sh"
	assert_output --partial "trainsim: --no-such-option: unknown option"
}

@test "examples/d0-bisect.sh: the bisection's bracket holds the gap lost from d0, and a bad option fails it (lumped, 80 km/h, to 4 m)" {
	TRAINSIM_OPTS="--model lumped" run -0 --separate-stderr bash "$TOP/examples/d0-bisect.sh" 80 4
	assert_line --index 0 "speed_kmh,d0_m,d0_rounded_m,d0_ws1_m,de1_de2_m,min_gap_at_d0_m,gap_lost_m,contact_from_m,safe_from_m,min_gap_at_safe_m,runs,failed_after_contact"
	[ "${#lines[@]}" -eq 2 ]
	IFS=, read -r v d0 d0r d0n de g0 lost lo hi ghi n f <<<"${lines[1]}"
	# d0calc's own numbers at 80 km/h (man d0calc: 33.13 m, 34 rounded;
	# with --ws 1 measured 25.4866 m), to the script's 4 decimals
	[ "$v" = 80 ]
	[ "$d0r" = 34 ]
	assert_close "$d0" 33.1325 0 1e-4
	assert_close "$d0n" 25.4866 0 1e-4
	# From [0, 34] halved to at most 4 m: 4 runs after the one from d0.
	[ "$n" -eq 5 ]
	awk -v l="$lo" -v h="$hi" 'BEGIN { exit !(h - l <= 4 && h > l) }'
	# The gap lost does not depend on the starting gap (doc/safety.md;
	# measured 17.99 m lumped): the bracket holds it.
	awk -v l="$lo" -v h="$hi" -v g="$lost" 'BEGIN { exit !(l <= g && g <= h) }'
	awk -v g="$ghi" 'BEGIN { exit !(g > 0) }'
	TRAINSIM_OPTS="--no-such-option" run -2 sh "$TOP/examples/d0-bisect.sh" 80 4
	assert_output --partial "trainsim: --no-such-option: unknown option"
}

@test "examples/safety-sensitivity.sh (through examples/safety-common.sh): one row a shape and setting, a longer delay a faster contact (lumped, seed 1, brakes at 90 and 55 s)" {
	SEEDS=1 TANH_BRAKES=90 EXP_BRAKES=55 REACTIONS=0.4 DELAYS="0.045 0.2" TRAINSIM_OPTS="--model lumped" \
	    run -0 --separate-stderr bash "$TOP/examples/safety-sensitivity.sh"
	assert_line --index 0 "shape,reaction_time_s,delay_mean_s,cases,contacts,over_5kmh,max_contact_speed_kmh,at_brake_s,at_seed,mean_seed_max_kmh,min_gap_no_contact_m,rescued,failed"
	[ "${#lines[@]}" -eq 5 ]
	[ "$(printf '%s\n' "${lines[@]:1}" | cut -d, -f1-5 | tr '\n' ' ')" = "tanh,0.4,0.045,1,1 tanh,0.4,0.2,1,1 exp,0.4,0.045,1,1 exp,0.4,0.2,1,1 " ]
	# The 0.155 s more delay adds (1.2 m/s^2 * 0.155 s)*3.6 = 0.67 km/h
	# to the contact (measured 6.76 -> 7.41 km/h tanh, 6.73 -> 7.39 exp).
	a=$(echo "${lines[1]}" | cut -d, -f7) b=$(echo "${lines[2]}" | cut -d, -f7)
	assert_close "$(echo "$b - $a" | bc -l)" 0.67 0 0.1
	TRAINSIM_OPTS="--no-such-option" SEEDS=1 TANH_BRAKES=90 REACTIONS=0.4 DELAYS=0.045 \
	    run -2 sh "$TOP/examples/safety-sensitivity.sh"
}

@test "examples/safety-common.sh: a case that fails after its contact is run again and summarised up to there, counted as rescued (lumped, a trainsim that fails after the run)" {
	mkdir fake
	for t in d0calc gapref metrics dcsweep; do ln -s "$BIN/$t" fake/$t; done
	# the real trainsim, then exit 1 after a run with a brake, as the 2D
	# model does after an impact; --help and --version (dcsweep's checks)
	# pass through
	printf '#!/bin/sh\n"%s/trainsim" "$@" || exit\ncase " $* " in *" --help "* | *" --version "*) exit 0 ;; *" --leader-brake "*) echo "trainsim: t = 99 s: a failed check" >&2; exit 1 ;; esac\n' "$BIN" >fake/trainsim
	chmod +x fake/trainsim
	DYNCOUPLE_BIN=$PWD/fake SEEDS=1 TANH_BRAKES=90 EXP_BRAKES=55 REACTIONS=0.4 DELAYS=0.045 \
	    TRAINSIM_OPTS="--model lumped" run -0 --separate-stderr bash "$TOP/examples/safety-sensitivity.sh"
	# every case failed in dcsweep and was rescued with its contact (the
	# same speeds as the real runs: 6.756 and 6.733 km/h, measured)
	[ "${lines[1]}" = "tanh,0.4,0.045,1,1,1,6.756,90,1,6.756,,1,0" ]
	[ "${lines[2]}" = "exp,0.4,0.045,1,1,1,6.733,55,1,6.733,,1,0" ]
	# braked before the approach closes (no contact): failed, left out
	DYNCOUPLE_BIN=$PWD/fake SEEDS=1 TANH_BRAKES=40 EXP_BRAKES=30 REACTIONS=0.4 DELAYS=0.045 \
	    TRAINSIM_OPTS="--model lumped" run -0 --separate-stderr bash "$TOP/examples/safety-sensitivity.sh"
	[ "${lines[1]}" = "tanh,0.4,0.045,0,0,0,,,,,,0,1" ]
	[ "${lines[2]}" = "exp,0.4,0.045,0,0,0,,,,,,0,1" ]
}

@test "examples/safety-radio.sh: a 2 s loss where the approach closes fastest trips the fallback: released, no failed case, coupled a little later (lumped, seed 1)" {
	SEEDS=1 LOSSES=2 CASES=tanh:couple:90 TRAINSIM_OPTS="--model lumped" \
	    run -0 --separate-stderr bash "$TOP/examples/safety-radio.sh"
	assert_line --index 0 "shape,process,loss_from_s,loss_s,cases,min_gap_m,contacts,max_contact_speed_kmh,impacts_runs,couplings,mean_coupling_or_decoupling_s,mean_comfort_jerk_mps3,mean_comfort_jerk_10s_mps3,rescued,failed"
	# without the loss: coupled, touching at a few hundredths of a km/h
	[[ "${lines[1]}" == tanh,couple,,0,1,*,1,*,0,1,* ]]
	# the loss: one contact (the resumed coupling), coupled, no failed
	# case (dcsweep names a run that fails)
	[[ "${lines[2]}" == tanh,couple,90,2,1,*,1,*,0,1,*,*,*,0,0 ]]
	# its contact below the coupler's 5 km/h (measured 0.0027 km/h)
	awk -v v="$(echo "${lines[2]}" | cut -d, -f8)" 'BEGIN { exit !(v < 5) }'
	# seed 1's stream: the follower's brake the timeout plus the reaction
	# after the loss's start (90 + 0.2 + 0.4 s, seen at the 0.01 s
	# control instant), one episode released, the brake demanded for
	# about the rest of the loss (measured 1.46 s), the coupling later
	# than without the loss by less than 5 s (measured 0.3 s)
	assert_line --index 3 "shape,process,loss_from_s,loss_s,fallback_t_s,episodes,released,brake_s,extra_s,contact_speed_kmh,max_comfort_jerk_mps3,max_comfort_jerk_10s_mps3"
	[[ "${lines[4]}" == tanh,couple,90,2,90.59*,1,1,*,*,*,*,* ]]
	awk -v b="$(echo "${lines[4]}" | cut -d, -f8)" -v x="$(echo "${lines[4]}" | cut -d, -f9)" \
	    'BEGIN { exit !(b > 1.2 && b < 1.6 && x >= 0 && x < 5) }'
}

@test "examples/safety-after.sh: a brake after the coupling keeps the train latched, a brake during the opening is summarised (lumped, seed 1)" {
	SEEDS=1 KINDS=emergency AFTER=1 TANH_OPEN=31 EXP_OPEN=31 TRAINSIM_OPTS="--model lumped" \
	    run -0 --separate-stderr bash "$TOP/examples/safety-after.sh"
	assert_line --index 0 "shape,kind,after_s,seed,coupling_time_s,brake_t_s,max_end_coupler_force_coupling_N,max_end_coupler_force_after_N,max_coupler_force_after_N,coupler,latched,stop_s,trainsim_status"
	[[ "${lines[1]}" == tanh,emergency,1,1,*,*,*,*,*,*,1,*,0 ]]
	[[ "${lines[2]}" == exp,emergency,1,1,*,*,*,*,*,*,1,*,0 ]]
	assert_line --index 3 --partial "shape,kind,brake_t_s,seed,gap_at_brake_m,"
	[[ "${lines[4]}" == tanh,emergency,31,1,*,0 ]]
	[[ "${lines[5]}" == exp,emergency,31,1,*,0 ]]
}

@test "examples/trainsim-cruise.sh: a missing track file fails the script, and no speed band is printed" {
	mkdir -p inst/examples inst/data
	cp "$TOP/examples/trainsim-cruise.sh" inst/examples/
	run -1 bash inst/examples/trainsim-cruise.sh 5
	assert_output --partial "No such file"
	refute_output --partial "speed band"
}

@test "examples/table1.sh: an option d0calc does not know is exit 2" {
	run -2 bash "$TOP/examples/table1.sh" --no-such-option
	assert_output --partial "d0calc: --no-such-option: unknown option"
	run -2 sh "$TOP/examples/table1.sh" --no-such-option
}

@test "examples: every script in examples/ is run by some test" {
	local f missing=""
	for f in "$TOP"/examples/*.sh; do
		f=${f##*/}
		case $f in
		sweep-common.sh | plot-common.sh | paths-common.sh) continue ;;  # sourced by the others
		esac
		grep -q "examples/$f\|examples/\$f\|share/dyncouple/examples/$f" "$TOP"/tests/*.bats ||
			missing="$missing $f"
	done
	[ -z "$missing" ] || { echo "no test runs:$missing"; false; }
}
