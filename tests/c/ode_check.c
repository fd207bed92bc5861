/*
 * ode_check: lib/ode's steppers tested as GSL tests its own (ode-initval2's
 * test.c): each method of the table on problems with a closed-form
 * solution, the observed order of convergence against the method's, and
 * the additive methods' tableaux against their order conditions.
 *
 *  1. The table: one row per enum ode_method, in its order, a name each
 *     (ode_method_named finds it back); an unknown method has no row, no
 *     tableau, and ode_ark_init refuses it and RK4.
 *  2. Order conditions of ARK3 and ARK4 (Kennedy and Carpenter 2003,
 *     section 3; Hairer, Norsett, Wanner I, section II.15 for the additive
 *     (P-) trees): the row sums of both parts equal c, and up to the
 *     method's order every condition of the explicit part, of the
 *     implicit part and of their couplings (the trees whose inner
 *     vertices mix the two parts), to ORDER_TOL; the implicit part is
 *     stiffly accurate (its last row is b, exactly).
 *  3. The observed order, log2(e(h)/e(h/2)) of the error at the end over
 *     halving steps, within ORDER_SLACK of the method's order, on
 *       - the oscillator x'' = -w^2 x (x = cos wt), ARK: x' = v explicit,
 *         v' = -w^2 x implicit (the coupled conditions matter);
 *       - the logistic y' = y(1 - y) (y = 1/(1 + 9 e^-t)), ARK: y
 *         explicit, -y^2 implicit (a quadratic stage equation).
 *  4. The stiff test equation (Prothero and Robinson 1974)
 *     y' = lambda (y - cos t) - sin t, y = cos t, lambda = -1e6, ARK: the
 *     lambda term implicit, -sin t explicit: stable and accurate
 *     (error below STIFF_TOL) at h |lambda| from 1e3 to 1e5, where RK4
 *     diverges at h |lambda| = 10.
 * With "table": prints each row's name, default steps and stability
 * limits (2D, lumped), one row a line (tests/ode.bats compares them with
 * the man page).  Else prints one line per measure; exit 0 when all pass.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ode.h"
#include "valuecheck.h"

/* Order conditions: the tableaux are the paper's exact rationals rounded
 * to double, summed in double: within one unit in the last place of 1. */
#define ORDER_TOL DBL_EPSILON
/* Observed order within this of the nominal one. */
#define ORDER_SLACK 0.2
/* Stiff equation: the largest error at t = 1 over the steps tried, h up
 * to 0.1 s (the solution's amplitude is 1; the stiff limit's error is of
 * the stage order 2, about 0.15 h^2 for ARK3, measured). */
#define STIFF_TOL 2e-3


/* ---- 1. the table ---- */

static void
check_table(void)
{
	struct ode_ark ark;
	int m;

	for (m = 0; m < ODE_NMETHODS; m++) {
		const struct ode_integrator *in = ode_integrator(m);

		check(in != NULL && (int)in->method == m, "row's method", in ? (int)in->method : -1, m);
		if (in == NULL)
			continue;
		check(ode_method_named(in->name) == m, in->name, ode_method_named(in->name), m);
		check(ode_ark_tableau(m) == in->tab, "ode_ark_tableau", 0, 0);
		check(in->order >= 1 && in->order <= 4, "order", in->order, 4);
	}
	check(ode_integrator(-1) == NULL && ode_integrator(ODE_NMETHODS) == NULL,
	    "no row for an unknown method", 0, 0);
	check(ode_ark_tableau(ODE_NMETHODS) == NULL && ode_ark_tableau(ODE_RK4) == NULL,
	    "no tableau for RK4 or an unknown method", 0, 0);
	check(ode_method_named("rk5") == -1 && ode_method_named(NULL) == -1,
	    "no method named rk5", 0, -1);
	check(ode_ark_init(&ark, 4, ODE_NMETHODS) == -1, "ode_ark_init(unknown)", 0, -1);
	check(ode_ark_init(&ark, 4, ODE_RK4) == -1, "ode_ark_init(RK4)", 0, -1);
	printf("table: %d methods\n", ODE_NMETHODS);
}

/* ---- 2. order conditions ---- */

/* The full s x s matrix of part P (0 explicit, 1 implicit: GAMMA on the
 * diagonal from the second stage, the first is explicit in both). */
static void
full_matrix(const struct ark_tableau *tb, int p, double a[][ODE_ARK_MAXSTAGES])
{
	int i, j;

	for (i = 0; i < tb->s; i++)
		for (j = 0; j < tb->s; j++)
			a[i][j] = j < i ? (p ? tb->ai[i][j] : tb->ae[i][j]) :
			    j == i && p && i > 0 ? tb->gamma : 0.0;
}

/* v = A w */
static void
mul(int s, double a[][ODE_ARK_MAXSTAGES], const double *w, double *v)
{
	int i, j;

	for (i = 0; i < s; i++) {
		v[i] = 0.0;
		for (j = 0; j < s; j++)
			v[i] += a[i][j] * w[j];
	}
}

static double
dot(int s, const double *u, const double *v)
{
	double d = 0.0;
	int i;

	for (i = 0; i < s; i++)
		d += u[i] * v[i];
	return d;
}

/* The largest residual so far, and a check of one condition. */
static double worst_residual;

static void
condition(const char *method, const char *tree, double got, double want)
{
	char what[96];

	if (fabs(got - want) > worst_residual)
		worst_residual = fabs(got - want);
	snprintf(what, sizeof(what), "%s: order condition %s", method, tree);
	check(fabs(got - want) <= ORDER_TOL, what, got, want);
}

/*
 * With the same b and c in both parts and row sums c, a leaf's colour
 * and the root's do not matter: the conditions up to order 4 are
 *     b.1 = 1, b.c = 1/2, b.c^2 = 1/3, b.c^3 = 1/4,
 *     b.(A c) = 1/6, b.(c * A c) = 1/8, b.(A c^2) = 1/12,
 *     b.(A (B c)) = 1/24
 * for A, B each of the two parts (the last one: 4 trees, 2 of them the
 * couplings).
 */
static void
check_conditions(const char *name, const struct ark_tableau *tb, int order)
{
	double a[2][ODE_ARK_MAXSTAGES][ODE_ARK_MAXSTAGES], one[ODE_ARK_MAXSTAGES];
	double c2[ODE_ARK_MAXSTAGES], c3[ODE_ARK_MAXSTAGES], v[ODE_ARK_MAXSTAGES];
	double w[ODE_ARK_MAXSTAGES], u[ODE_ARK_MAXSTAGES];
	int s = tb->s, i, p, q;
	char tree[64];

	worst_residual = 0.0;
	full_matrix(tb, 0, a[0]);
	full_matrix(tb, 1, a[1]);
	for (i = 0; i < s; i++) {
		one[i] = 1.0;
		c2[i] = tb->c[i] * tb->c[i];
		c3[i] = c2[i] * tb->c[i];
	}
	for (p = 0; p < 2; p++) {
		mul(s, a[p], one, v);
		for (i = 0; i < s; i++) {
			snprintf(tree, sizeof(tree), "row %d of %s sums to c", i + 1, p ? "AI" : "AE");
			condition(name, tree, v[i], tb->c[i]);
		}
	}
	condition(name, "b.1 = 1", dot(s, tb->b, one), 1.0);
	condition(name, "b.c = 1/2", dot(s, tb->b, tb->c), 0.5);
	if (order >= 3) {
		condition(name, "b.c^2 = 1/3", dot(s, tb->b, c2), 1.0 / 3.0);
		for (p = 0; p < 2; p++) {
			mul(s, a[p], tb->c, v);
			snprintf(tree, sizeof(tree), "b.(A%c c) = 1/6", "EI"[p]);
			condition(name, tree, dot(s, tb->b, v), 1.0 / 6.0);
		}
	}
	if (order >= 4) {
		condition(name, "b.c^3 = 1/4", dot(s, tb->b, c3), 0.25);
		for (p = 0; p < 2; p++) {
			mul(s, a[p], tb->c, v);
			for (i = 0; i < s; i++)
				w[i] = tb->c[i] * v[i];
			snprintf(tree, sizeof(tree), "b.(c*A%c c) = 1/8", "EI"[p]);
			condition(name, tree, dot(s, tb->b, w), 0.125);
			mul(s, a[p], c2, w);
			snprintf(tree, sizeof(tree), "b.(A%c c^2) = 1/12", "EI"[p]);
			condition(name, tree, dot(s, tb->b, w), 1.0 / 12.0);
			for (q = 0; q < 2; q++) {
				mul(s, a[q], tb->c, w);
				mul(s, a[p], w, u);
				snprintf(tree, sizeof(tree), "b.(A%c A%c c) = 1/24", "EI"[p], "EI"[q]);
				condition(name, tree, dot(s, tb->b, u), 1.0 / 24.0);
			}
		}
	}
	/* stiffly accurate: the last stage is the new y */
	for (i = 0; i < s; i++)
		check(a[1][s - 1][i] == tb->b[i], "stiffly accurate", a[1][s - 1][i], tb->b[i]);
	printf("%s: order conditions to order %d: largest residual %.3g (tolerance %g)\n",
	    name, order, worst_residual, ORDER_TOL);
}

/* ---- the problems ---- */

struct problem {
	const char *name;
	size_t dim;
	double t_end, y0[2];
	void (*exact)(double t, double *y, const void *par);
	void (*fe)(double t, const double *y, double *f, const void *par);
	void (*fi)(double t, const double *y, double *f, const void *par);
	/* y = z + a*fI(t, y) for y (the implicit part's unknowns only) */
	void (*solve)(double t, double a, double *y, const void *par);
	int imex_lo, imex_len;      /* the implicit entries */
	double par;
};

/* Oscillator: x' = v (explicit), v' = -w^2 x (implicit; x is final in Z,
 * so the stage equation is v = Z_v - a w^2 x). */
static void
osc_exact(double t, double *y, const void *par)
{
	double w = *(const double *)par;

	y[0] = cos(w * t);
	y[1] = -w * sin(w * t);
}

static void
osc_fe(double t, const double *y, double *f, const void *par)
{
	(void)t;
	(void)par;
	f[0] = y[1];
	f[1] = 0.0;
}

static void
osc_fi(double t, const double *y, double *f, const void *par)
{
	double w = *(const double *)par;

	(void)t;
	f[0] = 0.0;
	f[1] = -w * w * y[0];
}

static void
osc_solve(double t, double a, double *y, const void *par)
{
	double w = *(const double *)par;

	(void)t;
	y[1] -= a * w * w * y[0];
}

/* Logistic: y' = y (explicit) - y^2 (implicit): a y^2 + y - z = 0. */
static void
logistic_exact(double t, double *y, const void *par)
{
	(void)par;
	y[0] = 1.0 / (1.0 + 9.0 * exp(-t));
}

static void
logistic_fe(double t, const double *y, double *f, const void *par)
{
	(void)t;
	(void)par;
	f[0] = y[0];
}

static void
logistic_fi(double t, const double *y, double *f, const void *par)
{
	(void)t;
	(void)par;
	f[0] = -y[0] * y[0];
}

static void
logistic_solve(double t, double a, double *y, const void *par)
{
	(void)t;
	(void)par;
	/* the root near z, in the form without cancellation */
	y[0] = 2.0 * y[0] / (1.0 + sqrt(1.0 + 4.0 * a * y[0]));
}

/* Prothero-Robinson: y' = lambda (y - cos t) (implicit) - sin t (explicit). */
static void
pr_exact(double t, double *y, const void *par)
{
	(void)par;
	y[0] = cos(t);
}

static void
pr_fe(double t, const double *y, double *f, const void *par)
{
	(void)y;
	(void)par;
	f[0] = -sin(t);
}

static void
pr_fi(double t, const double *y, double *f, const void *par)
{
	double lambda = *(const double *)par;

	f[0] = lambda * (y[0] - cos(t));
}

static void
pr_solve(double t, double a, double *y, const void *par)
{
	double lambda = *(const double *)par;

	y[0] = (y[0] - a * lambda * cos(t)) / (1.0 - a * lambda);
}

/* ---- the adapters to lib/ode's systems ---- */

static int
whole_rhs(double t, const double *y, double *dydt, void *params)
{
	const struct problem *pb = params;
	double fi[2];
	size_t i;

	pb->fe(t, y, dydt, &pb->par);
	pb->fi(t, y, fi, &pb->par);
	for (i = 0; i < pb->dim; i++)
		dydt[i] += fi[i];
	return 0;
}

static int
imex_rhs(double t, const double *y, double *fe, double *fi, void *params)
{
	const struct problem *pb = params;

	pb->fe(t, y, fe, &pb->par);
	if (fi)
		pb->fi(t, y, fi, &pb->par);
	return 0;
}

static int
imex_solve(double t, double a, double *y, const double *guess, const double *guess_fi,
    double *fi, void *params)
{
	const struct problem *pb = params;

	(void)guess;
	(void)guess_fi;
	pb->solve(t, a, y, &pb->par);
	pb->fi(t, y, fi, &pb->par);
	return 0;
}

/* The largest error at t_end after N steps of METHOD, or HUGE_VAL when a
 * step failed or the state is not finite. */
static double
run(const struct problem *pb, int method, long n)
{
	double y[2], ex[2], h = pb->t_end / (double)n, e = 0.0;
	struct ode_system sys = { whole_rhs, pb->dim, (void *)pb };
	struct ode_imex_system isys;
	struct ode_rk4 rk;
	struct ode_ark ark;
	long k;
	int rc = 0, imex = ode_integrator(method)->tab != NULL;
	size_t i;

	memset(&isys, 0, sizeof isys);
	isys.rhs = imex_rhs;
	isys.solve = imex_solve;
	isys.dim = pb->dim;
	isys.nranges = 1;
	isys.range_lo[0] = (size_t)pb->imex_lo;
	isys.range_len[0] = (size_t)pb->imex_len;
	isys.params = (void *)pb;
	memcpy(y, pb->y0, sizeof y);
	if ((imex ? ode_ark_init(&ark, pb->dim, method) : ode_rk4_init(&rk, pb->dim)) < 0)
		return HUGE_VAL;
	for (k = 0; k < n && rc == 0; k++)
		rc = imex ? ode_ark_step(&ark, &isys, (double)k * h, h, y, NULL, NULL) :
		    ode_rk4_step(&rk, &sys, (double)k * h, h, y);
	if (imex)
		ode_ark_free(&ark);
	else
		ode_rk4_free(&rk);
	pb->exact(pb->t_end, ex, &pb->par);
	for (i = 0; i < pb->dim; i++) {
		if (!isfinite(y[i]))        /* (fmax would drop a NaN) */
			return HUGE_VAL;
		e = fmax(e, fabs(y[i] - ex[i]));
	}
	return rc == 0 ? e : HUGE_VAL;
}

/* 3. The observed orders over N0, 2 N0, 4 N0, 8 N0 steps. */
static void
check_order(const struct problem *pb, int method, long n0)
{
	const struct ode_integrator *in = ode_integrator(method);
	double e[4], lo = HUGE_VAL, hi = -HUGE_VAL;
	char what[96];
	int k;

	printf("%s on %s: errors", in->name, pb->name);
	for (k = 0; k < 4; k++) {
		e[k] = run(pb, method, n0 << k);
		printf(" %.3g", e[k]);
	}
	printf("; observed orders");
	for (k = 1; k < 4; k++) {
		double q = log2(e[k - 1] / e[k]);

		printf(" %.3f", q);
		lo = fmin(lo, q);
		hi = fmax(hi, q);
	}
	printf(" (nominal %d, tolerance %g)\n", in->order, ORDER_SLACK);
	snprintf(what, sizeof(what), "%s on %s: smallest observed order", in->name, pb->name);
	check(fabs(lo - in->order) <= ORDER_SLACK, what, lo, in->order);
	snprintf(what, sizeof(what), "%s on %s: largest observed order", in->name, pb->name);
	check(fabs(hi - in->order) <= ORDER_SLACK, what, hi, in->order);
}

/* 4. Stiff: each additive method stable and accurate at h |lambda| >> 1. */
static void
check_stiff(const struct problem *pb)
{
	long steps[] = { 1000, 100, 10 };     /* h |lambda| 1e3, 1e4, 1e5 */
	int m;
	size_t k;

	for (m = 0; m < ODE_NMETHODS; m++) {
		const struct ode_integrator *in = ode_integrator(m);
		char what[96];

		if (in->tab == NULL)
			continue;
		printf("%s on %s (lambda %g): errors", in->name, pb->name, pb->par);
		for (k = 0; k < sizeof steps / sizeof steps[0]; k++) {
			double e = run(pb, m, steps[k]);

			printf(" %.3g at h|lambda| %g%s", e, -pb->par * pb->t_end / (double)steps[k],
			    k + 1 < sizeof steps / sizeof steps[0] ? "," : "");
			snprintf(what, sizeof(what), "%s on %s: error", in->name, pb->name);
			check(e <= STIFF_TOL, what, e, STIFF_TOL);
		}
		printf(" (tolerance %g)\n", STIFF_TOL);
	}
	/* the contrast: explicit RK4 at h |lambda| = 10, outside its region */
	{
		double e = run(pb, ODE_RK4, (long)(-pb->par * pb->t_end / 10.0));

		printf("rk4 on %s at h|lambda| 10: error %.3g (diverges)\n", pb->name, e);
		check(!(e <= 1.0), "rk4 diverges on the stiff equation", e, HUGE_VAL);
	}
}

int
main(int argc, char *argv[])
{
	struct problem osc = { "oscillator", 2, 10.0, { 1.0, 0.0 }, osc_exact, osc_fe, osc_fi,
	    osc_solve, 1, 1, 2.0 };
	struct problem logistic = { "logistic", 1, 5.0, { 0.1, 0.0 }, logistic_exact,
	    logistic_fe, logistic_fi, logistic_solve, 0, 1, 0.0 };
	struct problem pr = { "stiff Prothero-Robinson", 1, 1.0, { 1.0, 0.0 }, pr_exact, pr_fe,
	    pr_fi, pr_solve, 0, 1, -1e6 };
	int m;

	if (argc == 2 && strcmp(argv[1], "table") == 0) {
		for (m = 0; m < ODE_NMETHODS; m++) {
			const struct ode_integrator *in = ode_integrator(m);

			printf("%s %.17g %.17g %.17g %.17g\n", in->name, in->default_dt_s[0],
			    in->default_dt_s[1], in->stable_dt_s[0], in->stable_dt_s[1]);
		}
		return 0;
	}
	check_table();
	for (m = 0; m < ODE_NMETHODS; m++)
		if (ode_integrator(m)->tab)
			check_conditions(ode_integrator(m)->name, ode_integrator(m)->tab,
			    ode_integrator(m)->order);
	for (m = 0; m < ODE_NMETHODS; m++) {
		check_order(&osc, m, 100);
		check_order(&logistic, m, 20);
	}
	check_stiff(&pr);
	printf("ok: %d failures\n", failures);
	return failures != 0;
}
