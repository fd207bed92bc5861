/*
 * fmtcheck N SEED: compares csvio_format_number with snprintf("%.17g") on
 * N doubles (random bit patterns, random decimals of few digits, integers,
 * powers of ten and their neighbours).  Prints the count of differences
 * and of failed round trips; exit 1 if either is non-zero.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvio.h"

static uint64_t state;

static uint64_t
next(void)
{
	state ^= state << 13;
	state ^= state >> 7;
	state ^= state << 17;
	return state;
}

int
main(int argc, char *argv[])
{
	long n = argc > 1 ? strtol(argv[1], NULL, 10) : 1000000, i, diff = 0, rt = 0;
	char a[64], b[64];

	state = argc > 2 ? strtoull(argv[2], NULL, 10) | 1 : 88172645463325252ULL;
	for (i = 0; i < n; i++) {
		double v;
		uint64_t u = next();

		switch (i % 5) {
		case 0: memcpy(&v, &u, sizeof(v)); break;
		case 1: v = (double)(int64_t)(u % 2000001) / 1000.0 - 1000.0; break;
		case 2: v = (double)(int64_t)(u >> 11); break;
		case 3: v = nextafter(pow(10, (double)(int)(u % 600) - 300),
		    (u & 1) ? 0 : INFINITY); break;
		default: v = ldexp((double)(u >> 12), (int)(u % 200) - 150); break;
		}
		if (!isfinite(v))
			continue;
		csvio_format_number(a, sizeof(a), v, 17);
		snprintf(b, sizeof(b), "%.17g", v);
		if (strcmp(b, "-0") == 0)
			strcpy(b, "0");
		if (strcmp(a, b) != 0 && diff++ < 5)
			fprintf(stderr, "differs: %s vs %s\n", a, b);
		if (strtod(a, NULL) != v && v != 0)
			rt++;
	}
	printf("%ld values, %ld differ from %%.17g, %ld fail to round-trip\n", n, diff, rt);
	return diff || rt;
}
