#!/bin/sh
# Builds and runs the libFuzzer targets (fuzz/*_fuzz.c) with clang under
# ASan+UBSan, each for FUZZ_SECONDS (default 300) on a copy of its seed
# corpus fuzz/corpus/<target>/ (new inputs stay in build/fuzz/, out of the
# repo).  Usage:
#     sh fuzz/run.sh [--smoke] [target ...]
# --smoke (CI): first replays every seed, then fuzzes FUZZ_SMOKE_SECONDS
# (default 60) in total, shared between the targets.  A crash leaves its
# input in build/fuzz/artifacts/ and the script exits 1.
# Environment: CLANG (default clang), FUZZ_SECONDS, FUZZ_SMOKE_SECONDS,
# FUZZ_MAX_LEN (default 16384).
set -eu
cd "$(dirname "$0")/.."
CLANG=${CLANG:-clang}
OUT=build/fuzz
smoke=0
if [ "${1:-}" = "--smoke" ]; then
	smoke=1
	shift
fi
targets=$*
if [ -z "$targets" ]; then
	for f in fuzz/*_fuzz.c; do
		t=$(basename "$f" .c)
		targets="$targets ${t%_fuzz}"
	done
fi
ntargets=$(echo $targets | wc -w)
if [ "$smoke" = 1 ]; then
	secs=$(( ${FUZZ_SMOKE_SECONDS:-60} / ntargets ))
	[ "$secs" -ge 1 ] || secs=1
else
	secs=${FUZZ_SECONDS:-300}
fi

if ! command -v "$CLANG" >/dev/null 2>&1; then
	echo "fuzz/run.sh: $CLANG not found (sh scripts/install-deps.sh installs clang)" >&2
	exit 1
fi

STD="-std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE"
SAN="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
CFLAGS_F="$STD -g -O1 -Wall -Wextra -Werror -Ilib $SAN -DDYNCOUPLE_VERSION=\"fuzz\""
LIBS="-lcsv -lgsl -lgslcblas -lm"

# The library, instrumented for coverage (rebuilt when a source is newer).
mkdir -p "$OUT/lib" "$OUT/artifacts"
objs=""
for c in lib/*.c; do
	o="$OUT/lib/$(basename "$c" .c).o"
	if [ ! -f "$o" ] || [ -n "$(find "$c" lib/*.h -newer "$o" 2>/dev/null)" ]; then
		# A module that does not build (work in progress in a shared
		# tree) is left out; the link says so if a target needs it.
		if ! $CLANG $CFLAGS_F -fsanitize=fuzzer-no-link -c -o "$o" "$c"; then
			echo "fuzz/run.sh: $c does not build; left out" >&2
			rm -f "$o"
			continue
		fi
	fi
	objs="$objs $o"
done

# A tool harness (fuzz/<tool>_fuzz.c) links the tool's own main, renamed
# to <tool>_main; it is skipped until cmd/<tool>.c exists.
status=0
for t in $targets; do
	src="fuzz/${t}_fuzz.c"
	extra=""
	if [ ! -f "$src" ]; then
		echo "fuzz/run.sh: no target $t ($src)" >&2
		exit 2
	fi
	if grep -q '^ \* tool: ' "$src"; then
		tool=$(sed -n 's/^ \* tool: \([a-z0-9]*\).*/\1/p' "$src" | head -n 1)
		if [ ! -f "cmd/$tool.c" ]; then
			echo "fuzz/run.sh: $t: skipped (no cmd/$tool.c yet)" >&2
			continue
		fi
		$CLANG $CFLAGS_F -fsanitize=fuzzer-no-link -Dmain="${tool}_main" \
		    -include fuzz/tool_shim.h \
		    -c -o "$OUT/cmd_$tool.o" "cmd/$tool.c"
		extra="$OUT/cmd_$tool.o"
	fi
	$CLANG $CFLAGS_F -fsanitize=fuzzer -o "$OUT/$t" "$src" $extra $objs $LIBS
	mkdir -p "$OUT/corpus/$t"
	[ -d "fuzz/corpus/$t" ] && cp -p "fuzz/corpus/$t"/* "$OUT/corpus/$t/" 2>/dev/null || true
	dict=""
	[ -f "fuzz/$t.dict" ] && dict="-dict=fuzz/$t.dict"
	[ -z "$dict" ] && [ -f fuzz/csv.dict ] && dict="-dict=fuzz/csv.dict"
	leaks=""
	# A command exits without freeing what its lib calls allocated
	# (errx): no leak check, per input or at the end, for tool targets.
	asan=${ASAN_OPTIONS:-}
	if [ -n "$extra" ]; then
		leaks="-detect_leaks=0"
		asan="${asan:+$asan:}detect_leaks=0"
	fi
	opts="$leaks -max_len=${FUZZ_MAX_LEN:-16384} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=$OUT/artifacts/$t-"
	if [ "$smoke" = 1 ] && [ -d "fuzz/corpus/$t" ]; then
		echo "fuzz/run.sh: $t: replaying the seeds" >&2
		# shellcheck disable=SC2086
		if ! ASAN_OPTIONS=$asan "$OUT/$t" $opts "fuzz/corpus/$t"/* >"$OUT/$t.replay.log" 2>&1; then
			tail -n 40 "$OUT/$t.replay.log" >&2
			status=1
			continue
		fi
	fi
	echo "fuzz/run.sh: $t: fuzzing for $secs s" >&2
	# shellcheck disable=SC2086
	if ! ASAN_OPTIONS=$asan "$OUT/$t" $opts $dict -max_total_time="$secs" "$OUT/corpus/$t" \
	    >"$OUT/$t.log" 2>&1; then
		tail -n 60 "$OUT/$t.log" >&2
		echo "fuzz/run.sh: $t: FAILED (log: $OUT/$t.log)" >&2
		status=1
		continue
	fi
	grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$OUT/$t.log" | tail -n 2 >&2 || true
done
exit $status
