/*
 * trainsim_units: the force elements one by one, against closed forms
 * written out here from doc/model.md (issue 3).  Each line names the check,
 * the value, the expected value and the tolerance.
 */
#include <math.h>
#include <stdio.h>

#include "draftgear.h"
#include "params.h"
#include "resistance.h"
#include "track.h"
#include "traction.h"
#include "wheelrail.h"

static int failures;

static void
near(const char *what, double got, double want, double rel, double abs_tol)
{
	double lim = fabs(want) * rel > abs_tol ? fabs(want) * rel : abs_tol;
	int ok = fabs(got - want) <= lim;

	printf("%-62s %.12g (expected %.12g +- %.3g) %s\n", what, got, want, lim,
	    ok ? "ok" : "FAIL");
	if (!ok)
		failures++;
}

int
main(void)
{
	struct model_params p;
	struct draftgear_coef dg;
	struct wheelrail_coef wr;
	const struct traction_params *tb;
	struct track t;
	double x[4] = { 0, 1000, 2500, 4000 }, g[4] = { 0, 5, -3, 0 }, r[4] = { 0, 1200, 0, 0 };
	char err[256];
	double n0 = 117720.0, v = 80 / 3.6, slope, f, fsat;

	params_default(&p);
	draftgear_coef_init(&dg, &p.dg);
	wheelrail_coef_init(&wr, &p.wr);
	tb = &p.vehicle[PARAMS_MOTOR].tb;

	/* Draft gear (doc/model.md: 0:0 10:30 20:70 30:130 40:220 50:350 kN, unloading
	 * 0.6, stop 2e8 N/m, damping 2e4 N s/m). */
	near("draft gear loading at 15 mm (linear between 30 and 70 kN)",
	    draftgear_loading(&dg, 0.015), 50e3, 1e-12, 0);
	near("draft gear loading at 60 mm (350 kN + 2e8 * 10 mm)",
	    draftgear_loading(&dg, 0.060), 350e3 + 2e8 * 0.010, 1e-12, 0);
	near("one gear, 25 mm, loading fast (rate >> blend): loading curve + damping",
	    draftgear_force(&dg, 0.025, 1.0), 100e3 + 2e4 * 1.0, 1e-12, 0);
	near("one gear, 25 mm, unloading fast: 0.6 * loading + damping",
	    draftgear_force(&dg, 0.025, -1.0), 0.6 * 100e3 - 2e4 * 1.0, 1e-12, 0);
	near("one gear, -25 mm at rest: -(0.8 * loading) (compression negative)",
	    draftgear_force(&dg, -0.025, 0.0), -0.8 * 100e3, 1e-12, 0);
	near("pair (two in series) at 50 mm, 0.2 m/s = one gear at 25 mm, 0.1 m/s",
	    draftgear_pair_force(&dg, 0.050, 0.2), draftgear_force(&dg, 0.025, 0.1), 1e-15, 0);
	{
		/* The vector loops' form (selects) is the indexed one, segment by
		 * segment, on the stop and in compression: equal bits. */
		double dd, worst = 0.0;

		for (dd = -0.2; dd <= 0.2; dd += 1e-4)
			worst += draftgear_pair_force_sel(&dg, dd, 0.01, 1) !=
			    draftgear_pair_force_sel(&dg, dd, 0.01, 0);
		near("draft gear by selects = by index, 4001 deflections (count differing)",
		    worst, 0.0, 0, 0);
	}
	near("pair at rest: deflection for 80 kN inverts the rest force",
	    draftgear_pair_force(&dg, draftgear_pair_deflection_at_rest(&dg, 80e3), 0.0),
	    80e3, 1e-9, 0);

	/* Traction and brake envelopes (88 kN, 920 kW; 96 kN, 1100 kW, fade < 8 km/h). */
	near("traction limit at 80 km/h: min(88 kN, 920 kW / v)", traction_limit_N(tb, v),
	    fmin(88e3, 920e3 / v), 1e-15, 0);
	near("traction limit at 20 km/h: 88 kN", traction_limit_N(tb, 20 / 3.6), 88e3, 1e-15, 0);
	near("brake limit at 80 km/h: min(96 kN, 1100 kW / v)", traction_brake_limit_N(tb, v),
	    fmin(96e3, 1100e3 / v), 1e-15, 0);
	near("brake limit at 4 km/h: 96 kN * 4/8 (fade)", traction_brake_limit_N(tb, 4 / 3.6),
	    48e3, 1e-12, 0);
	near("saturation of a 200 kN traction demand at 80 km/h",
	    traction_saturate_N(tb, 200e3, v), fmin(88e3, 920e3 / v), 1e-15, 0);
	near("saturation of a 200 kN brake demand at 80 km/h: -min(96 kN, 1100 kW / v)",
	    traction_saturate_N(tb, -200e3, v), -fmin(96e3, 1100e3 / v), 1e-15, 0);
	near("saturation of a 200 kN brake demand at 4 km/h: -96 kN * 4/8 (fade)",
	    traction_saturate_N(tb, -200e3, 4 / 3.6), -48e3, 1e-12, 0);
	near("saturation of a 50 kN brake demand at rest: no dynamic brake",
	    traction_saturate_N(tb, -50e3, 0.0), 0.0, 0, 1e-12);
	near("a 30 kN brake demand at 80 km/h passes unchanged",
	    traction_saturate_N(tb, -30e3, v), -30e3, 1e-15, 0);
	near("a 30 kN brake demand at 2 km/h: clipped to -96 kN * 2/8 = -24 kN",
	    traction_saturate_N(tb, -30e3, 2 / 3.6), -24e3, 1e-12, 0);
	near("lag rate (u - fa)/tau, tau 0.3 s", traction_lag_rate(0.3, 1000.0, 400.0),
	    2000.0, 1e-15, 0);

	/* Resistance: Rockl 650/(R - 55) N/kN; Davis m*(A + B v) + C v^2. */
	near("Rockl at R = 1200 m (N/N)", resistance_curve_per_weight(1200), 650.0 / 1145 / 1000,
	    1e-15, 0);
	near("Rockl straight (R = 0)", resistance_curve_per_weight(0), 0, 0, 0);
	near("Davis, 48 t at 80 km/h, C = 0.6", resistance_running_N(&p.res, 48000, 0.6, v),
	    48000 * (0.0059 + 1.18e-4 * v) + 0.6 * v * v, 1e-15, 0);

	/* Hertz: N = 2 C_H delta^1.5. */
	{
		double sq, d = 80e-6;

		near("Hertz normal force at 80 um", wheelrail_normal(&wr, d, &sq),
		    2 * 8.5e10 * pow(d, 1.5), 1e-14, 0);
		near("Hertz, loss of contact (delta < 0)", wheelrail_normal(&wr, -1e-6, &sq), 0, 0, 0);
	}
	/* Polach: small creepage slope (kA + kS)*G*a*b*c11/2 per wheel, x2 per wheelset,
	 * with a*b scaled by (Q/Q_ref)^(2/3); saturation mu*N (kA eps/(1+..) -> 0, atan -> pi/2). */
	{
		double q = n0 / 2, ab = 5.8e-3 * 4.4e-3 * pow(q / 55e3, 2.0 / 3.0);
		double sq = sqrt(pow(n0 / (2 * 8.5e10), 2.0 / 3.0)), s = 1e-7;

		slope = 2 * (1.0 + 0.4) * 8.0e10 * ab * 4.4 / 2;
		f = wheelrail_creep(&wr, n0, sq, v, v * (1 + s));
		near("Polach creep force at s = 1e-7 (linear slope, N)", f, slope * s, 1e-6, 0);
		fsat = wheelrail_creep(&wr, n0, sq, v, v * (1 + 0.4));
		/* w = 0.4 v; mu = 0.55*((1 - 0.4)*exp(-0.6 w) + 0.4); eps huge: g -> atan(ks eps) */
		{
			double w = 0.4 * v, mu = 0.55 * (0.6 * exp(-0.6 * w) + 0.4);
			double eps = M_PI * 8.0e10 * ab * 4.4 * 0.4 / (4 * q * mu);
			double gg = eps / (1 + eps * eps) + atan(0.4 * eps);

			near("Polach creep force at s = 0.4 (slip, falling friction)", fsat,
			    2 * q * mu * 2 / M_PI * gg, 1e-12, 0);
		}
		near("creepage for 2.75 kN inverts the creep law",
		    wheelrail_creep(&wr, n0, sq, v, v * (1 + wheelrail_creepage_for_force(&wr, n0, v,
		    2750.0))), 2750.0, 1e-9, 0);
		near("creep force is odd in the creepage",
		    wheelrail_creep(&wr, n0, sq, v, v * (1 - 1e-4)),
		    -wheelrail_creep(&wr, n0, sq, v, v * (1 + 1e-4)), 1e-12, 0);
		near("Cephes atan vs libm at 0.7, 3, -20", wheelrail_atan(0.7) + wheelrail_atan(3) +
		    wheelrail_atan(-20), atan(0.7) + atan(3) + atan(-20), 1e-15, 0);
		/* The series for exp(-B*w) below WHEELRAIL_EXP_SMALL (1e-2) against
		 * libm, 1001 points: within 2 ulp of 1 (truncation 2e-18 plus
		 * Horner's rounding). */
		{
			double worst = 0.0;
			int i;

			for (i = 0; i <= 1000; i++) {
				double xe = WHEELRAIL_EXP_SMALL * i / 1000.0 * (i == 1000 ? 0.999999 : 1.0);
				double e = fabs(wheelrail_expm_small(xe) - exp(-xe)) / exp(-xe);

				worst = e > worst ? e : worst;
			}
			near("exp series vs libm on [0, 1e-2): worst relative error", worst, 0.0,
			    0, 4.5e-16);
		}
	}
	/*
	 * The creep law's derivatives (the stage solves' Jacobian) against
	 * central differences, h = 1e-6 of the slip velocity (truncation ~h^2,
	 * relative 1e-6 is ample), while rolling (creepage 1e-5, the short
	 * series) and in slip (0.2, exp and the general atan), both signs; the
	 * value equals wheelrail_creep's to 1e-14 (different rounding).  The
	 * rolling form flags slip and leaves rolling alone; no contact gives 0.
	 */
	{
		double sq = sqrt(pow(n0 / (2 * 8.5e10), 2.0 / 3.0));
		/* 3e-4: B*|slip| = 4e-3, traction's creepage, inside the series */
		double cr[6] = { 1e-5, -1e-5, 0.2, -0.2, 3e-4, -3e-4 };
		int j;

		for (j = 0; j < 6; j++) {
			double omr = v * (1 + cr[j]), hh = 1e-6 * fabs(omr - v), dfo, dfv, large = 0.0;
			double fj = wheelrail_creep_jac(&wr, n0, sq, v, omr, &dfo, &dfv);
			char what[96];

			snprintf(what, sizeof what, "creep Jacobian dF/d(omega r) at creepage %g", cr[j]);
			near(what, dfo, (wheelrail_creep(&wr, n0, sq, v, omr + hh) -
			    wheelrail_creep(&wr, n0, sq, v, omr - hh)) / (2 * hh), 1e-6, 0);
			snprintf(what, sizeof what, "creep Jacobian dF/dv at creepage %g", cr[j]);
			near(what, dfv, (wheelrail_creep(&wr, n0, sq, v + hh, omr) -
			    wheelrail_creep(&wr, n0, sq, v - hh, omr)) / (2 * hh), 1e-6, 0);
			snprintf(what, sizeof what, "creep Jacobian's value at creepage %g", cr[j]);
			near(what, fj, wheelrail_creep(&wr, n0, sq, v, omr), 1e-14, 0);
			snprintf(what, sizeof what, "rolling form: flagged at creepage %g (1 = slip)",
			    cr[j]);
			fj = wheelrail_creep_core(&wr, n0, sq, v, omr, 1, &large);
			near(what, large, fabs(cr[j]) > 1e-3 ? 1.0 : 0.0, 0, 0);
			if (large == 0.0) {
				snprintf(what, sizeof what, "rolling form = general law at creepage %g",
				    cr[j]);
				near(what, fj, wheelrail_creep(&wr, n0, sq, v, omr), 0, 0);
			}
		}
		near("no contact (N = 0, delta = 0) in slip: F = 0",
		    wheelrail_creep(&wr, 0.0, 0.0, v, 1.2 * v), 0.0, 0, 0);
		{
			double dfo, dfv, fj = wheelrail_creep_jac(&wr, 0.0, 0.0, v, 1.2 * v, &dfo, &dfv);

			near("no contact: the Jacobian's F, dF/d(omega r), dF/dv all 0 (sum of |.|)",
			    fabs(fj) + fabs(dfo) + fabs(dfv), 0.0, 0, 0);
		}
	}

	/* Track look-up: sections hold from their start to the next. */
	if (track_from_arrays(&t, 4, x, g, r, err, sizeof err) < 0) {
		fprintf(stderr, "%s\n", err);
		return 1;
	}
	near("track row at 999.999 m", (double)track_row(&t, 999.999), 0, 0, 0);
	near("track row at 1000 m", (double)track_row(&t, 1000.0), 1, 0, 0);
	near("track row at 2500.5 m", (double)track_row(&t, 2500.5), 2, 0, 0);
	near("slope sine at 1500 m (5 per mille)", t.sin_slope[track_row(&t, 1500)],
	    sin(atan(0.005)), 1e-15, 0);
	near("curving resistance at 1500 m (R 1200)", t.curve_per_weight[track_row(&t, 1500)],
	    650.0 / 1145 / 1000, 1e-15, 0);
	track_free(&t);

	/*
	 * The row is exact on a section's bounds however the cell index rounds:
	 * a track starting at 12.34 m has a cell (1 m) starting at 12.34 + 48,
	 * also a section start, and the position just below it computes to
	 * cell 48 (12.34 + 48 - ulp - 12.34 rounds to 48).  x_m[r] <= x <
	 * x_m[r + 1] exactly (0 tolerance) one and two ulps around every bound.
	 */
	{
		double xs[4] = { 12.34, 12.34 + 48.0, 500.0, 1000.0 }, gs[4] = { 0, 1, 2, 0 };
		double rs[4] = { 0, 0, 0, 0 };
		int bad = 0, b, u;

		if (track_from_arrays(&t, 4, xs, gs, rs, err, sizeof err) < 0) {
			fprintf(stderr, "%s\n", err);
			return 1;
		}
		for (b = 1; b < 3; b++)
			for (u = -2; u <= 2; u++) {
				double xq = xs[b];
				size_t row;
				int k;

				for (k = 0; k < (u < 0 ? -u : u); k++)
					xq = nextafter(xq, u < 0 ? -INFINITY : INFINITY);
				row = track_row(&t, xq);
				bad += !(t.x_m[row] <= xq && xq < t.x_m[row + 1]);
			}
		near("track rows off their section, 2 ulps around the bounds", bad, 0, 0, 0);
		near("track row 1 ulp below the cell-aligned start 60.34 m",
		    (double)track_row(&t, nextafter(xs[1], 0.0)), 0, 0, 0);
		track_free(&t);
	}
	printf("%d failure(s)\n", failures);
	return failures ? 1 : 0;
}
