/*
 * valuecheck: the failing-check report of the unit-check programs that
 * print every failure with the value found and the value wanted
 * (gapref_closedform, ode_check).  main prints the count and returns
 * failures != 0.
 */
#ifndef VALUECHECK_H
#define VALUECHECK_H

#include <stdio.h>

static int failures;

static inline void
check(int ok, const char *what, double got, double want)
{
	if (!ok) {
		failures++;
		printf("FAIL %s: got %.17g, want %.17g\n", what, got, want);
	}
}

#endif
