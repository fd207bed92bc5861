# Sourced by the benches (bench/*.sh).
#
# timeit FILE CMD...: runs CMD and writes its CPU time (user, system: CMD
# and its children) and its wall clock, in seconds to the millisecond, to
# FILE as "user sys wall".  bash's time, because GNU time's %U and %S keep
# whole hundredths only, cut rather than rounded (a 0.168 s run reads
# 0.16 s, a pipeline's four processes up to 0.02 s short).
timeit() {
	_timeit_file=$1
	shift
	bash -c 'f=$1; shift; TIMEFORMAT="%3U %3S %3R"; { time "$@" 2>&4; } 4>&2 2>"$f"' \
	    timeit "$_timeit_file" "$@"
}
