/* dcref: see dcref.h. */
#include "dcref.h"
#include "strbuf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvio.h"

static const char *const ref_cols[5] = {
	"t_s", "gap_m", "gap_rate_mps", "gap_acc_mps2", "gap_jerk_mps3",
};

void
dcref_free(struct dcref *r)
{
	free(r->t_s);
	free(r->gap_m);
	free(r->rate_mps);
	free(r->acc_mps2);
	free(r->jerk_mps3);
	memset(r, 0, sizeof(*r));
}

/* Field COL (speed_kmh) of the current row: the first row's, in every row. */
static int
read_speed(struct dcref *r, struct csvin *in, int col)
{
	double v;

	if (csvin_number(in, col, &v) != 0)
		return -1;
	if (r->n == 0) {
		if (!(v > 0))
			return csvin_fail(in, col, "must be greater than 0");
		r->speed_kmh = v;
		r->speed_line = csvin_line(in);
		snprintf(r->speed_text, sizeof(r->speed_text), "%s",
		    csvin_field(in, col));
		return 0;
	}
	if (v != r->speed_kmh) {
		char why[128];

		snprintf(why, sizeof(why), "differs from line %ld's '%s' (one "
		    "reference, one speed)", r->speed_line, r->speed_text);
		return csvin_fail(in, col, why);
	}
	return 0;
}

/* Field COL (transition) of the current row, at time T_S: 0 or 1, the 1s
 * one run of rows. */
static int
read_transition(struct dcref *r, struct csvin *in, int col, double t_s)
{
	double v;

	if (csvin_number(in, col, &v) != 0)
		return -1;
	if (v != 0.0 && v != 1.0)
		return csvin_fail(in, col, "must be 0 or 1");
	if (v == 0.0)
		return 0;
	if (isnan(r->transition_begin_s))
		r->transition_begin_s = t_s;
	else if (r->transition_end_s != r->t_s[r->n - 1])
		return csvin_fail(in, col, "a second transition (one reference, "
		    "one transition)");
	r->transition_end_s = t_s;
	return 0;
}

int
dcref_read(struct dcref *r, struct csvin *in, char *err, size_t errlen)
{
	double **arr[5];
	int col[5], speed_col, transition_col, i, rc;
	size_t cap[5] = { 0, 0, 0, 0, 0 };

	memset(r, 0, sizeof(*r));
	r->speed_kmh = NAN;
	r->transition_begin_s = r->transition_end_s = NAN;
	arr[0] = &r->t_s;
	arr[1] = &r->gap_m;
	arr[2] = &r->rate_mps;
	arr[3] = &r->acc_mps2;
	arr[4] = &r->jerk_mps3;
	for (i = 0; i < 5; i++) {
		if ((col[i] = csvin_require(in, ref_cols[i])) < 0) {
			snprintf(err, errlen, "%s (a gapref stream is needed)",
			    csvin_error(in));
			return -1;
		}
	}
	speed_col = csvin_column(in, "speed_kmh");
	transition_col = csvin_column(in, "transition");
	r->has_transition = transition_col >= 0;
	while ((rc = csvin_next(in)) == 1) {
		double v[5];

		for (i = 0; i < 5; i++) {
			if (csvin_number(in, col[i], &v[i]) != 0)
				goto bad;
		}
		if (speed_col >= 0 && read_speed(r, in, speed_col) != 0)
			goto bad;
		if (r->n > 0 && !(v[0] > r->t_s[r->n - 1])) {
			csvin_fail(in, col[0], "time does not increase");
			goto bad;
		}
		if (transition_col >= 0 &&
		    read_transition(r, in, transition_col, v[0]) != 0)
			goto bad;
		for (i = 0; i < 5; i++)
			if (strbuf_grow(arr[i], &cap[i], (size_t)r->n + 1,
			    sizeof(double)) != 0) {
				snprintf(err, errlen, "out of memory");
				dcref_free(r);
				return -1;
			}
		for (i = 0; i < 5; i++)
			(*arr[i])[r->n] = v[i];
		r->n++;
	}
	if (rc < 0)
		goto bad;
	if (r->n < 2) {
		snprintf(err, errlen, "%s: the reference needs at least two rows",
		    csvin_name(in));
		dcref_free(r);
		return -1;
	}
	return 0;
bad:
	snprintf(err, errlen, "%s", csvin_error(in));
	dcref_free(r);
	return -1;
}

int
dcref_transition(const struct dcref *r, double t_s)
{
	if (!r->has_transition)
		return -1;
	return t_s >= r->transition_begin_s && t_s <= r->transition_end_s;
}

int
dcref_eval(struct dcref *r, double t, double out[4])
{
	long k = r->cursor;
	double h, s, s2, s3, h00, h10, h01, h11;

	if (r->n < 2 || !(t >= r->t_s[0] && t <= r->t_s[r->n - 1]))
		return -1;
	/* Time runs forward in a simulation: walk from the last interval. */
	if (k < 0 || k > r->n - 2 || r->t_s[k] > t)
		k = 0;
	while (k < r->n - 2 && r->t_s[k + 1] < t)
		k++;
	r->cursor = k;
	h = r->t_s[k + 1] - r->t_s[k];
	s = (t - r->t_s[k]) / h;
	s2 = s * s;
	s3 = s2 * s;
	h00 = 2 * s3 - 3 * s2 + 1;
	h10 = s3 - 2 * s2 + s;
	h01 = -2 * s3 + 3 * s2;
	h11 = s3 - s2;
	out[0] = h00 * r->gap_m[k] + h10 * h * r->rate_mps[k] +
	    h01 * r->gap_m[k + 1] + h11 * h * r->rate_mps[k + 1];
	out[1] = h00 * r->rate_mps[k] + h10 * h * r->acc_mps2[k] +
	    h01 * r->rate_mps[k + 1] + h11 * h * r->acc_mps2[k + 1];
	out[2] = (1 - s) * r->acc_mps2[k] + s * r->acc_mps2[k + 1];
	out[3] = (1 - s) * r->jerk_mps3[k] + s * r->jerk_mps3[k + 1];
	return 0;
}

/* The instant in [T0, T1] where the reference's gap is GAP_M, its
 * samples' gaps on either side of it (dcref_time_at_gap). */
static double
bisect_gap(struct dcref *r, double gap_m, double t0, double t1)
{
	double out[4], below0, tm;
	int i;

	(void)dcref_eval(r, t0, out);
	below0 = out[0] < gap_m;
	for (i = 0; i < 60 && t1 - t0 > 1e-9; i++) {
		tm = 0.5 * (t0 + t1);
		(void)dcref_eval(r, tm, out);
		if ((out[0] < gap_m) == below0)
			t0 = tm;
		else
			t1 = tm;
	}
	return 0.5 * (t0 + t1);
}

double
dcref_time_at_gap(struct dcref *r, double gap_m, double near_t_s)
{
	double best_dt = INFINITY, best_e = INFINITY, best_et = INFINITY;
	double t_clamp = r->t_s[0];
	long k, kc = -1;

	for (k = 0; k < r->n; k++) {
		double a = r->gap_m[k] - gap_m, e = fabs(a);
		double dt = fabs(r->t_s[k] - near_t_s);

		if (e < best_e || (e == best_e && dt < best_et)) {
			best_e = e;
			best_et = dt;
			t_clamp = r->t_s[k];
		}
		if (k + 1 < r->n && a * (r->gap_m[k + 1] - gap_m) <= 0) {
			dt = fabs(0.5 * (r->t_s[k] + r->t_s[k + 1]) - near_t_s);
			if (dt < best_dt) {
				best_dt = dt;
				kc = k;
			}
		}
	}
	if (kc < 0)
		return t_clamp;
	return bisect_gap(r, gap_m, r->t_s[kc], r->t_s[kc + 1]);
}
