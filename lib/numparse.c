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
 * digits] whose significand W (its digits, the point dropped) is below
 * 2^53 and whose exponent E (after the point's shift) is within [-22, 22]
 * is W*10^E or W/10^-E with both operands exact doubles: one IEEE
 * operation, correctly rounded, so the nearest double, the one strtod
 * returns.  Needs double arithmetic in double (FLT_EVAL_METHOD 0: SSE2,
 * every 64-bit target); elsewhere the path is off.
 *
 * The same in x86-64's long double (x87 extended: a 64-bit significand,
 * every operation rounded to it, Linux's default precision) for W below
 * 2^63 (19 digits) and E within [-27, 27] (5^27 < 2^63, so 10^27 is
 * exact): one correctly rounded extended operation R, then R rounded to
 * double.  The two roundings give the nearest double unless R lies
 * exactly halfway between two doubles (the 11 significand bits the
 * second rounding drops are 10000000000): then strtod; strtod also where
 * long double is not what it says (under valgrind: ext_exact).  The 17-digit
 * shortest forms that trainsim and gapref write (about 30 % of their
 * fields) take this path.  Anything else (more digits, a larger
 * exponent, another syntax, an error) is left to strtod.
 */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
#define NUMPARSE_FAST 1
#else
#define NUMPARSE_FAST 0
#endif
#if NUMPARSE_FAST && defined(__x86_64__) && LDBL_MANT_DIG == 64 && LDBL_MAX_EXP == 16384
#define NUMPARSE_EXT 1
#else
#define NUMPARSE_EXT 0
#endif

static const double exact_pow10[23] = {
	1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

#if NUMPARSE_EXT
static const long double exact_pow10l[28] = {
	1e0L, 1e1L, 1e2L, 1e3L, 1e4L, 1e5L, 1e6L, 1e7L, 1e8L, 1e9L, 1e10L, 1e11L,
	1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L, 1e20L, 1e21L, 1e22L,
	1e23L, 1e24L, 1e25L, 1e26L, 1e27L
};

/*
 * 1 when long double arithmetic really has its 64 bits here: valgrind,
 * for one, runs x87 code in double precision, where 2^53 + 1 is 2^53.
 * Read through a volatile, so that no compiler folds it.
 */
static int
ext_exact(void)
{
	static volatile uint64_t probe = ((uint64_t)1 << 53) + 1;

	return (long double)probe - 9007199254740992.0L == 1.0L;
}

/* 1 with *OUT = W*10^E (|E| <= 27, W < 2^63) rounded once, else 0. */
static int
ext_decimal(uint64_t w, int e, double *out)
{
	long double r = (long double)w;
	uint64_t sig;

	if (!ext_exact())
		return 0;
	r = e < 0 ? r / exact_pow10l[-e] : r * exact_pow10l[e];
	memcpy(&sig, &r, sizeof sig);       /* the explicit 64-bit significand */
	if ((sig & 0x7ff) == 0x400)
		return 0;
	*out = (double)r;
	return 1;
}
#endif

/* 1 with *OUT the value when S is such a decimal, else 0 (then strtod). */
static int
fast_decimal(const char *s, double *out)
{
	const uint64_t wmax = NUMPARSE_EXT ? (uint64_t)1 << 63 : (uint64_t)1 << 53;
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
	if (*p != '\0')
		return 0;
	if (w < ((uint64_t)1 << 53) && e >= -22 && e <= 22) {
		v = (double)w;      /* exact: w < 2^53 */
		v = e < 0 ? v / exact_pow10[-e] : v * exact_pow10[e];
	}
#if NUMPARSE_EXT
	else if (e < -27 || e > 27 || !ext_decimal(w, e, &v))
		return 0;
#else
	else
		return 0;
#endif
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
