/*
 * gapref_closedform: checks of lib/gapref and lib/jerk that need no CSV.
 *
 *  1. Each closed-form derivative equals the numerical derivative of the
 *     one below it (fourth-order central difference, h = 1e-3 s, error
 *     O(h^4)), at random times of random parameter sets: tolerance 1e-7 of
 *     the channel's peak.
 *  2. Gap and rate are continuous where the exp formulas switch (tau = 0,
 *     tm, 2 tm): 1e-12 of d0, of the peak rate.
 *  3. The exp solvers invert the closure: 1e-12 relative.
 *  4. The closed-form maxima bound dense samples (1e-12) and are reached
 *     by them (1e-6).
 *  4b. The references derived from limits (gapref_*_limited) have maxima
 *     within every limit (1e-12 relative) and reach the one named binding
 *     (1e-12), on random d0 and limits; and each limit alone is reached by
 *     dense samples of its reference (1e-6, as 4).
 *  5. The jerk filter: on a sinusoid the steady jerk amplitude is
 *     2 pi f A / sqrt(1 + (f/fc)^4) (1e-3 relative, uniform and jittered
 *     sampling); a constant gives 0, a ramp its slope.
 * Prints one line per check; exit 0 when all pass.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gapref.h"
#include "jerk.h"
#include "valuecheck.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif


/* Deterministic uniform numbers in [lo, hi) (xorshift64*). */
static double
uniform(unsigned long long *s, double lo, double hi)
{
	*s ^= *s >> 12;
	*s ^= *s << 25;
	*s ^= *s >> 27;
	return lo + (hi - lo) * (double)((*s * 2685821657736338717ULL) >> 11) /
	    9007199254740992.0;
}

static double
channel(const struct gapref *g, double t, int k)
{
	struct gapref_sample s;

	gapref_eval(g, t, &s);
	return k == 0 ? s.gap_m : k == 1 ? s.rate_mps : k == 2 ? s.acc_mps2 :
	    s.jerk_mps3;
}

static void
derivatives(const struct gapref *g, unsigned long long *seed, const char *name)
{
	double peak[4] = { g->d0_m, 0, 0, 0 }, h = 1e-3, worst = 0;
	int i, k;

	gapref_maxima(g, &peak[1], &peak[2], &peak[3]);
	for (i = 0; i < 400; i++) {
		double tau = uniform(seed, -5.0, 2.0 * g->tm_s + 5.0), t;

		/* Keep the stencil inside one exp segment. */
		if (g->shape == GAPREF_EXP && (fabs(tau) < 3 * h ||
		    fabs(tau - g->tm_s) < 3 * h || fabs(tau - 2 * g->tm_s) < 3 * h))
			continue;
		t = g->pre_s + tau;
		for (k = 0; k < 3; k++) {
			double d = (8.0 * (channel(g, t + h, k) - channel(g, t - h, k)) -
			    (channel(g, t + 2 * h, k) - channel(g, t - 2 * h, k))) /
			    (12.0 * h);
			double e = fabs(d - channel(g, t, k + 1)) / peak[k + 1];

			if (e > worst)
				worst = e;
			check(e < 1e-7, name, channel(g, t, k + 1), d);
		}
	}
	printf("%s: derivatives vs differences, worst %.3g of peak\n", name, worst);
}

static void
continuity(const struct gapref *g, const char *name)
{
	double at[3] = { 0.0, g->tm_s, 2.0 * g->tm_s }, peak[3];
	int i;

	gapref_maxima(g, &peak[0], &peak[1], &peak[2]);
	for (i = 0; i < 3; i++) {
		double t = g->pre_s + at[i];
		double lo = nextafter(t, -HUGE_VAL), hi = nextafter(t, HUGE_VAL);

		check(fabs(channel(g, lo, 0) - channel(g, hi, 0)) < 1e-12 * g->d0_m,
		    name, channel(g, lo, 0), channel(g, hi, 0));
		check(fabs(channel(g, lo, 1) - channel(g, hi, 1)) < 1e-12 * peak[0],
		    name, channel(g, lo, 1), channel(g, hi, 1));
	}
	printf("%s: continuous at tau = 0, tm, 2 tm\n", name);
}

static void
maxima(const struct gapref *g, const char *name)
{
	double want[3], got[3] = { 0, 0, 0 };
	long i, n = 500000;
	int k;

	gapref_maxima(g, &want[0], &want[1], &want[2]);
	for (i = 0; i <= n; i++) {
		double t = gapref_duration(g) * (double)i / (double)n;

		for (k = 0; k < 3; k++)
			got[k] = fmax(got[k], fabs(channel(g, t, k + 1)));
	}
	for (k = 0; k < 3; k++)
		check(got[k] <= want[k] * (1 + 1e-12) && got[k] >= want[k] * (1 - 1e-6),
		    name, got[k], want[k]);
	printf("%s: maxima %.10g %.10g %.10g (sampled %.10g %.10g %.10g)\n", name,
	    want[0], want[1], want[2], got[0], got[1], got[2]);
}

static void
solvers(unsigned long long *seed)
{
	int i;

	for (i = 0; i < 200; i++) {
		double a = uniform(seed, 0.01, 2.0), tm = uniform(seed, 10.5, 300.0);
		double d0 = gapref_exp_d0(a, tm), tm2 = 0;

		check(fabs(gapref_exp_amax(d0, tm) - a) <= 1e-12 * a, "amax", gapref_exp_amax(d0, tm), a);
		check(gapref_exp_tm(d0, a, &tm2) == GAPREF_OK &&
		    fabs(tm2 - tm) <= 1e-12 * tm, "tm", tm2, tm);
	}
	printf("exp solvers: amax and tm recovered from 200 closures\n");
}

/* One random limit set (each limit given with probability 2/3). */
static void
random_limits(unsigned long long *seed, struct gapref_limits *lim)
{
	double *v[3] = { &lim->rate_mps, &lim->acc_mps2, &lim->jerk_mps3 };
	double lo[3] = { 0.3, 0.01, 0.001 }, hi[3] = { 5.0, 2.0, 1.0 };
	int k, any = 0;

	for (k = 0; k < 3; k++) {
		*v[k] = uniform(seed, 0, 3) < 2 ? uniform(seed, lo[k], hi[k]) :
		    HUGE_VAL;
		any |= isfinite(*v[k]);
	}
	if (!any)
		lim->acc_mps2 = uniform(seed, lo[1], hi[1]);
}

/* The maxima of G within LIM (1e-12), the one BY reaches it (1e-12). */
static void
within_limits(const struct gapref *g, const struct gapref_limits *lim,
    enum gapref_limit by, const char *name)
{
	double m[3], l[3] = { lim->rate_mps, lim->acc_mps2, lim->jerk_mps3 };
	int k;

	gapref_maxima(g, &m[0], &m[1], &m[2]);
	for (k = 0; k < 3; k++)
		check(m[k] <= l[k] * (1 + 1e-12), name, m[k], l[k]);
	check(fabs(m[by] - l[by]) <= 1e-12 * l[by], name, m[by], l[by]);
}

static void
limited(unsigned long long *seed)
{
	static const char *const what[3] = { "rate", "acc", "jerk" };
	struct gapref_limits lim;
	enum gapref_limit by;
	struct gapref g;
	double d0, hr, tm;
	char name[96];
	int i, k, n = 0;

	for (i = 0; i < 300; i++) {
		d0 = uniform(seed, 5, 200);
		random_limits(seed, &lim);
		if (gapref_tanh_hr_limited(d0, &lim, &hr, &by) != GAPREF_OK ||
		    gapref_init_tanh(&g, GAPREF_COUPLE, d0, hr,
		    gapref_tanh_tm_scaled(GAPREF_COUPLE, hr), 30, 30) != GAPREF_OK) {
			check(0, "tanh limited: set up", d0, hr);
			continue;
		}
		within_limits(&g, &lim, by, "tanh limited");
		if (gapref_exp_tm_limited(d0, &lim, &tm, &by) != GAPREF_OK) {
			/* Only a rate limit of d0/10 s or more has no answer. */
			check(isinf(lim.acc_mps2) && isinf(lim.jerk_mps3) &&
			    d0 / lim.rate_mps <= 10.0, "exp limited: no tm", d0,
			    lim.rate_mps);
			continue;
		}
		if (gapref_init_exp(&g, GAPREF_DECOUPLE, d0,
		    gapref_exp_amax(d0, tm), tm, 30, 30) != GAPREF_OK) {
			check(0, "exp limited: set up", d0, tm);
			continue;
		}
		within_limits(&g, &lim, by, "exp limited");
		n++;
	}
	printf("limited: 300 tanh and %d exp references within their limits\n", n);
	/* Each limit alone, reached by dense samples (maxima() checks). */
	for (k = 0; k < 6; k++) {
		double l = k % 3 == 0 ? 5 / 3.6 : k % 3 == 1 ? 0.05 : 0.01;
		int is_tanh = k < 3;
		enum gapref_status st;

		lim = (struct gapref_limits){ HUGE_VAL, HUGE_VAL, HUGE_VAL };
		*(k % 3 == 0 ? &lim.rate_mps : k % 3 == 1 ? &lim.acc_mps2 :
		    &lim.jerk_mps3) = l;
		st = is_tanh ? gapref_tanh_hr_limited(65, &lim, &hr, &by) :
		    gapref_exp_tm_limited(65, &lim, &tm, &by);
		if (st == GAPREF_OK)
			st = is_tanh ? gapref_init_tanh(&g, GAPREF_DECOUPLE, 65, hr,
			    gapref_tanh_tm_scaled(GAPREF_DECOUPLE, hr), 30, 30) :
			    gapref_init_exp(&g, GAPREF_COUPLE, 65,
			    gapref_exp_amax(65, tm), tm, 30, 30);
		snprintf(name, sizeof(name), "%s limited by %s",
		    is_tanh ? "tanh" : "exp", what[k % 3]);
		check(st == GAPREF_OK && by == (enum gapref_limit)(k % 3), name,
		    by, k % 3);
		if (st != GAPREF_OK)
			continue;
		within_limits(&g, &lim, by, name);
		maxima(&g, name);
	}
}

/* Steady jerk amplitude of A sin(2 pi f t), sampled at DT (+- JITTER). */
static void
jerk_sine(double f, double fc, double dt, double jitter, unsigned long long *seed)
{
	struct jerk_filter jf;
	double t = 0, amp = 0.3, w = 2 * M_PI * f, peak = 0, want, j;

	jerk_init(&jf, fc);
	while (t < 20.0 + 2.0 / f) {
		j = jerk_step(&jf, t, amp * sin(w * t));
		if (t > 10.0)
			peak = fmax(peak, fabs(j));
		t += dt * (1.0 + uniform(seed, -jitter, jitter));
	}
	want = amp * w * jerk_gain(&jf, f);
	check(fabs(peak - want) <= 1e-3 * want, "jerk sine", peak, want);
	printf("jerk: f %g Hz fc %g Hz dt %g jitter %g: %.6g, closed form %.6g\n",
	    f, fc, dt, jitter, peak, want);
}

static void
jerk_simple(void)
{
	struct jerk_filter jf;
	double t, j = 0;
	int i;

	jerk_init(&jf, JERK_CUTOFF_HZ);
	for (i = 0; i < 1000; i++)
		j = fmax(j, fabs(jerk_step(&jf, i * 0.01, 0.7)));
	check(j == 0.0, "jerk of a constant", j, 0.0);
	jerk_init(&jf, JERK_CUTOFF_HZ);
	for (i = 0; i < 1000; i++) {
		t = i * 0.01;
		j = jerk_step(&jf, t, 0.05 * t);
	}
	check(fabs(j - 0.05) < 1e-12, "jerk of a ramp", j, 0.05);
	printf("jerk: constant 0, ramp slope recovered\n");
}

int
main(void)
{
	unsigned long long seed = 20261213;
	struct gapref g;
	char name[96];
	int i, p;

	for (i = 0; i < 6; i++) {
		for (p = 0; p < 2; p++) {
			double d0 = uniform(&seed, 5, 200), hr = uniform(&seed, 0.02, 0.4);
			double tm = uniform(&seed, 11, 150), pre = uniform(&seed, 0, 40);
			double a = uniform(&seed, 0.05, 1.0);

			if (gapref_init_tanh(&g, (enum gapref_process)p, d0, hr, tm,
			    pre, 10) != GAPREF_OK)
				return 1;
			snprintf(name, sizeof(name), "tanh %s d0 %.4g hr %.3g tm %.4g",
			    p ? "decouple" : "couple", d0, hr, tm);
			derivatives(&g, &seed, name);
			if (i == 0)
				maxima(&g, name);
			d0 = gapref_exp_d0(a, tm);
			if (gapref_init_exp(&g, (enum gapref_process)p, d0, a, tm,
			    pre, 10) != GAPREF_OK)
				return 1;
			snprintf(name, sizeof(name), "exp %s amax %.3g tm %.4g",
			    p ? "decouple" : "couple", a, tm);
			derivatives(&g, &seed, name);
			continuity(&g, name);
			if (i == 0)
				maxima(&g, name);
		}
	}
	solvers(&seed);
	limited(&seed);
	jerk_sine(1.0, 10.0, 0.001, 0.0, &seed);
	jerk_sine(1.0, 10.0, 0.001, 0.5, &seed);
	jerk_sine(5.0, 10.0, 0.001, 0.0, &seed);
	jerk_sine(10.0, 10.0, 0.0005, 0.0, &seed);
	jerk_sine(20.0, 10.0, 0.0002, 0.3, &seed);
	jerk_sine(0.5, 2.0, 0.01, 0.0, &seed);
	jerk_simple();
	printf("%s: %d failures\n", failures ? "FAIL" : "ok", failures);
	return failures ? 1 : 0;
}
