# Sourced by the safety sweeps (safety-sensitivity.sh, safety-radio.sh,
# safety-after.sh): the paths, $TRAINSIM_OPTS as dcsweep grid arguments
# ($extra, sweep-common.sh), and sweep_each.
. "$(dirname "$0")/sweep-common.sh"

# sweep_each OUT FAILED COLUMN "VALUES" GRID-ARGUMENT...: one dcsweep a
# value of COLUMN (trainsim takes one --leader-brake a run, and dcsweep
# checks a column's distinct values in one call), each over the grid of
# the other arguments and $extra (the value none: the option left out),
# JOBS at a time (default 2); the rows appended to OUT (the header
# once).  A case that failed is run again outside dcsweep and its stream
# summarised up to the failure (cut_end) when the faces had touched
# before it (a gap of 0 or less: the contact is measured, the failure
# came after it, as the 2D model's contact solve of a struck train at
# rest does): that row goes to OUT with empty derived columns.  Every
# failed case goes to FAILED (the header once) as its case columns,
# rescued (1: its row is in OUT) and the message, so that no case is
# lost silently.  A usage error (exit 2) ends the script.
sweep_each() {
	local out=$1 failed=$2 col=$3 vals=$4 v rc n job m
	shift 4
	for v in $vals; do
		[ "$v" != none ] || v=""	# the option left out
		# shellcheck disable=SC2086
		dcsweep grid "$col=$v" "$@" $extra >"$tmp/cases.csv"
		rm -rf "$tmp/sweep.d"
		dcsweep -j "${JOBS:-2}" -r "$tmp/sweep.d" "$tmp/cases.csv" >"$tmp/rows.csv" \
		    2>"$tmp/sweep.err" && rc=0 || rc=$?
		[ "$rc" -le 1 ] || { cat "$tmp/sweep.err" >&2; exit "$rc"; }
		# (no rows at all when every case failed: not even the header)
		if [ ! -s "$tmp/rows.csv" ]; then :
		elif [ -s "$out" ]; then tail -n +2 "$tmp/rows.csv" >>"$out"
		else cat "$tmp/rows.csv" >"$out"; fi
		[ -s "$failed" ] || echo "$(head -n 1 "$tmp/cases.csv"),rescued,message" >"$failed"
		# "dcsweep: FILE:LINE: tool: message": the case's line, and why
		sed -n 's/^dcsweep: [^ ]*:\([0-9]*\): \(.*\)/\1 \2/p' "$tmp/sweep.err" |
		while read -r n m; do
			job=$(sed -n "$((n - 1))p" "$tmp/sweep.d/jobs")	# case n - 1's job
			# (d0calc reads a stdin that is not a terminal: not the loop's)
			job=${job#dcsweep run }
			job=${job% \'|\' metrics}
			eval "${job//\'|\'/|}" </dev/null >"$tmp/rescue.csv" 2>/dev/null || :
			rc=0
			if [ -s "$tmp/rescue.csv" ] && awk -F, 'NR > 1 && $2 <= 0 { t = 1; exit } END { exit !t }' "$tmp/rescue.csv"; then
				cut_end "$tmp/rescue.csv"
				metrics "$tmp/rescue.csv" 2>/dev/null >"$tmp/rescue.row"
				[ -s "$out" ] || echo "$(head -n 1 "$tmp/cases.csv"),d0_m,tm_s,hr_1ps,amax_mps2,warned,$(head -n 1 "$tmp/rescue.row")" >"$out"
				echo "$(sed -n "${n}p" "$tmp/cases.csv"),,,,,,$(tail -n 1 "$tmp/rescue.row")" >>"$out"
				rc=1
			fi
			echo "$(sed -n "${n}p" "$tmp/cases.csv"),$rc,${m//,/;}" >>"$failed"
		done
	done
}

# cut_end STREAM: a stream that stopped on a failed check (trainsim
# exit 1) given its last sample as its planned end (t_end_s), so that
# metrics summarises it up to there instead of refusing it.
cut_end() {
	awk -F, -v e="$(tail -n 1 "$1" | cut -d, -f1)" '
		NR == 1 { for (k = 1; k <= NF; k++) if ($k == "t_end_s") c = k }
		NR > 1 && c { $c = e } { print }' OFS=, "$1" >"$1.cut"
	mv "$1.cut" "$1"
}

# field NAME: column NAME of the first data row of the CSV on standard input
field() {
	awk -F, -v n="$1" 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
	    { print $c[n]; exit }'
}
