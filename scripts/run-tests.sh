#!/bin/sh
# Runs every tests/*.bats file and ends with the line "N passed, N failed"
# (bats' own summary is not that line).  Exit status 0 only when all pass.
set -u
cd "$(dirname "$0")/.." || exit 1
export LC_ALL=C
out=$(mktemp) || exit 1
trap 'rm -f "$out"' EXIT
bats --tap tests/*.bats | tee "$out"
passed=$(grep -c '^ok ' "$out")
failed=$(grep -c '^not ok ' "$out")
planned=$(sed -n 's/^1\.\.\([0-9]*\)$/\1/p' "$out" | head -n 1)
# A crash of bats itself shows as fewer results than planned.
if [ -n "$planned" ] && [ $((passed + failed)) -lt "$planned" ]; then
	failed=$((failed + planned - passed - failed))
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
