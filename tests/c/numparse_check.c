/*
 * numparse_check N SEED: numparse_double (lib/numparse.c, Clinger's fast
 * path in front of strtod) against strtod alone as the oracle: the same
 * status and the same double, bit for bit, on the special strings below
 * and on N strings of each random kind:
 *
 *   printed  a random bit pattern's double printed with "%.Pg", P = 1..17
 *            (the shortest forms trainsim and gapref write, and longer),
 *            15 to 20 digits at magnitudes 1e-50 to 1e50, and 16 to 19
 *            digits with an exponent of -30 to 30 as written;
 *   digits   a sign or not, 1 to 22 random digits, a point or not at a
 *            random place, an exponent or not (e/E, a sign or not, 0 to
 *            3 digits, so also a bare "e"): both paths and their border
 *            (2^53, |exponent| 22) and malformed text;
 *   halfway  decimals of at most 19 digits that are exactly halfway
 *            between two doubles (M*2^j, M odd with 54 bits), as
 *            integers, q*10^e (e 1 to 23) and q*10^-e (e 1 to 3), the
 *            point at a random place: the cases where the extended path
 *            (two roundings) must give way to strtod.
 *
 * Prints the counts and exits 1 if any string disagrees.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numparse.h"
#include "xorshift.h"

/* The reader before the fast path: strtod's verdict, numparse.h's rules. */
static enum numparse_status
oracle(const char *s, double *out)
{
	char *end;
	double v;

	if (*s == '\0' || isspace((unsigned char)*s) || strchr(s, 'x') || strchr(s, 'X'))
		return NUMPARSE_NOT_A_NUMBER;
	errno = 0;
	v = strtod(s, &end);
	if (end == s || *end != '\0')
		return NUMPARSE_NOT_A_NUMBER;
	if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1.0))
		return NUMPARSE_NOT_FINITE;
	*out = v;
	return NUMPARSE_OK;
}

static long checked, bad;

/* Q*10^E written into BUF with the point after a random number of Q's
 * digits (U chooses) and the exponent that compensates. */
static void
put_decimal(char *buf, size_t len, uint64_t q, int e, uint64_t u)
{
	char d[24];
	int nd = snprintf(d, sizeof d, "%llu", (unsigned long long)q);
	int p = (int)(u % (uint64_t)(nd + 1));

	snprintf(buf, len, "%s%.*s.%se%d", (u >> 8) & 1 ? "-" : "", p, d, d + p, e + (nd - p));
}

static void
check(const char *s)
{
	double a = 0.0, b = 0.0;
	enum numparse_status ra = numparse_double(s, &a), rb = oracle(s, &b);

	checked++;
	if (ra != rb || (ra == NUMPARSE_OK && memcmp(&a, &b, sizeof a) != 0)) {
		if (bad++ < 10)
			fprintf(stderr, "numparse_check: '%s': status %d value %.17g, strtod: %d %.17g\n",
			    s, (int)ra, a, (int)rb, b);
	}
}

int
main(int argc, char **argv)
{
	static const char *special[] = {
		"0", "-0", "+0", "0e5", "-0.0e-300", ".5", "5.", "+5", "-5.e2", "80",
		"9007199254740992", "9007199254740993", "-9007199254740991", "900719925474099.3",
		"1e22", "1e23", "1e-22", "1e-23", "4.5e22", "123456789012345e-22",
		"00000000000000000000001", "0.0000000000000000000001", "1.0000000000000000",
		"1e", "1e+", "1e-", ".", "-", "+", "", " 1", "1 ", "e5", "1.5.5", "1e5e5",
		"0x10", "inf", "nan", "1e400", "-1e400", "1e-400", "1e0000000000000000001",
		"33.99998677815093", "-2.1683824040745385e-06", "22.222171364723053", NULL
	};
	long n = argc > 1 ? atol(argv[1]) : 100000, i;
	uint64_t state = argc > 2 ? strtoull(argv[2], NULL, 10) : 1;
	char buf[96];
	int k;

	if (state == 0)
		state = 1;
	for (k = 0; special[k]; k++)
		check(special[k]);
	for (i = 0; i < n; i++) {
		uint64_t u = xorshift_next(&state);
		double v;

		memcpy(&v, &u, sizeof v);
		if (isfinite(v)) {
			snprintf(buf, sizeof buf, "%.*g", (int)(i % 17) + 1, v);
			check(buf);
		}
		/* same magnitudes as the simulations write: 1e-9 .. 1e6 */
		v = ldexp((double)(u >> 11), -53) * pow(10.0, (double)(int)(u % 16) - 9.0);
		snprintf(buf, sizeof buf, "%.*g", (int)(u >> 60) + 1, (u & 1) ? -v : v);
		check(buf);
		/* 15 to 20 digits at 1e-50 .. 1e50: the extended path's border
		 * (19 digits, |exponent| 27) from both sides */
		v = ldexp((double)(u >> 11), -53) * pow(10.0, (double)(int)((u >> 3) % 101) - 50.0);
		snprintf(buf, sizeof buf, "%.*e", 14 + (int)((u >> 20) % 6), v);
		check(buf);
		/* and a 16- to 19-digit significand with a decimal exponent of
		 * -30 .. 30 as written */
		u = xorshift_next(&state);
		snprintf(buf, sizeof buf, "%llue%d",
		    (unsigned long long)((u >> 1) / ((uint64_t)1 << (u % 10))), (int)((u >> 50) % 61) - 30);
		check(buf);
	}
	for (i = 0; i < n; i++) {
		uint64_t u = xorshift_next(&state);
		int nd = 1 + (int)(u % 22), point = (int)((u >> 8) % (uint64_t)(nd + 2)), j;
		size_t at = 0;

		u = xorshift_next(&state);
		if (u & 1)
			buf[at++] = (u & 2) ? '-' : '+';
		for (j = 0; j < nd; j++) {
			if (j == point)
				buf[at++] = '.';
			buf[at++] = (char)('0' + (xorshift_next(&state) % 10));
		}
		if (point == nd)
			buf[at++] = '.';
		if (u & 4) {
			int ne = (int)((u >> 4) % 4);

			buf[at++] = (u & 8) ? 'E' : 'e';
			if (u & 16)
				buf[at++] = (u & 32) ? '-' : '+';
			for (j = 0; j < ne; j++)
				buf[at++] = (char)('0' + (j == 0 ? (u >> 6) % 4 : (u >> (7 + j)) % 10));
		}
		buf[at] = '\0';
		check(buf);
	}
	for (i = 0; i < n; i++) {
		uint64_t u = xorshift_next(&state), m, r, p5 = 1;
		int e, j, kind = (int)(i % 3);

		/* M odd in [2^53, 2^54): halfway between two doubles at any scale */
		m = ((uint64_t)1 << 53) | (xorshift_next(&state) >> 11) | 1;
		if (kind == 0) {         /* M*2^j, j in [0, 9] */
			put_decimal(buf, sizeof buf, m << (u % 10), 0, u >> 4);
		} else if (kind == 1) {  /* q*10^e with q*10^e = M*2^(e+t), M = r*5^e */
			e = 1 + (int)(u % 23);
			for (j = 0; j < e; j++)
				p5 *= 5;
			r = (m / p5) | 1;
			if (r * p5 < ((uint64_t)1 << 53))
				r += 2;
			put_decimal(buf, sizeof buf, r << ((u >> 5) % 10), e, u >> 9);
		} else {                 /* q*10^-e = M*2^j, j in [-e, -1] */
			e = 1 + (int)(u % 3);
			for (j = 0; j < e; j++)
				p5 *= 5;
			j = -1 - (int)((u >> 3) % (uint64_t)e);
			put_decimal(buf, sizeof buf, (m * p5) << (j + e), -e, u >> 7);
		}
		check(buf);
	}
	printf("%ld strings: %ld not as strtod\n", checked, bad);
	return bad != 0;
}
