/*
 * numparse: strict decimal numbers.  See numparse.h.
 */
#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "numparse.h"

/*
 * Clinger's fast path (W. D. Clinger, How to read floating point numbers
 * accurately, PLDI 1990): a decimal [sign] digits [. digits] [e [sign]
 * digits] whose significand W (its digits, the point dropped) is at most
 * 2^53 and whose exponent E (after the point's shift) is within [-22, 22]
 * is W*10^E or W/10^-E with both operands exact doubles: one IEEE
 * operation, correctly rounded, so the nearest double, the one strtod
 * returns.  About 70 % of the fields of trainsim's output and of a gapref
 * reference qualify (16 digits or fewer); anything else (more digits, a
 * larger exponent, another syntax, an error) is left to strtod.  Needs
 * double arithmetic in double (FLT_EVAL_METHOD 0: SSE2, every 64-bit
 * target); elsewhere the path is off.
 */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
#define NUMPARSE_FAST 1
#else
#define NUMPARSE_FAST 0
#endif

static const double exact_pow10[23] = {
	1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

/* 1 with *OUT the value when S is such a decimal, else 0 (then strtod). */
static int
fast_decimal(const char *s, double *out)
{
	const uint64_t wmax = (uint64_t)1 << 53;
	const char *p = s;
	uint64_t w = 0;
	int neg = 0, ndig = 0, e = 0;
	double v;

	if (*p == '+' || *p == '-')
		neg = *p++ == '-';
	for (; *p >= '0' && *p <= '9'; p++, ndig++) {
		if (w >= wmax / 10)
			return 0;
		w = 10 * w + (uint64_t)(*p - '0');
	}
	if (*p == '.')
		for (p++; *p >= '0' && *p <= '9'; p++, ndig++, e--) {
			if (w >= wmax / 10)
				return 0;
			w = 10 * w + (uint64_t)(*p - '0');
		}
	if (ndig == 0)
		return 0;
	if (*p == 'e' || *p == 'E') {
		int eneg = 0, x = 0, nexp = 0;

		p++;
		if (*p == '+' || *p == '-')
			eneg = *p++ == '-';
		for (; *p >= '0' && *p <= '9'; p++, nexp++)
			if (x < 1000)
				x = 10 * x + (*p - '0');
		if (nexp == 0)
			return 0;
		e += eneg ? -x : x;
	}
	if (*p != '\0' || e < -22 || e > 22)
		return 0;
	v = (double)w;      /* exact: w < 2^53 */
	v = e < 0 ? v / exact_pow10[-e] : v * exact_pow10[e];
	*out = neg ? -v : v;
	return 1;
}

enum numparse_status
numparse_double(const char *s, double *out)
{
	char *end;
	double v;

	if (NUMPARSE_FAST && s != NULL && fast_decimal(s, out))
		return NUMPARSE_OK;
	if (s == NULL || *s == '\0' || isspace((unsigned char)*s))
		return NUMPARSE_NOT_A_NUMBER;
	if (strchr(s, 'x') != NULL || strchr(s, 'X') != NULL)
		return NUMPARSE_NOT_A_NUMBER;
	errno = 0;
	v = strtod(s, &end);
	if (end == s || *end != '\0')
		return NUMPARSE_NOT_A_NUMBER;
	if (!isfinite(v))
		return NUMPARSE_NOT_FINITE;
	if (errno == ERANGE && fabs(v) > 1.0)
		return NUMPARSE_NOT_FINITE;
	*out = v;
	return NUMPARSE_OK;
}
