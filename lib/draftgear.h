/*
 * draftgear: the force of one draft gear and of a connection between two
 * vehicles (doc/model.md section 4).
 *
 * One draft gear: a look-up table of force against deflection (symmetric
 * in tension and compression, zero slack), linear between the points, a
 * loading curve and an unloading curve (unload_ratio times the loading
 * curve), a stiff stop beyond the table's end, and a linear damper.
 *
 * Hysteresis without internal state: which curve applies follows the sign
 * of the deflection rate u = d|d|/dt (loading while |d| grows).  A hard
 * switch would make the force jump by 40 % whenever the rate changes sign
 * (chatter and a stiff, discontinuous right-hand side); it is smoothed
 * over a rate band blend_mps (a common device in longitudinal train
 * dynamics, e.g. Cole, "Longitudinal train dynamics", Handbook of Railway
 * Vehicle Dynamics, 2006):
 *
 *     w = clamp(1/2 + u/(2*blend), 0, 1)
 *     f = sign(d)*f_load(|d|)*(r + (1 - r)*w) + c*d'
 *
 * so at rest the force lies midway between the curves.
 *
 * A connection is two identical draft gears in series: by symmetry each
 * takes half the deflection and half the rate, so the pair's force is the
 * force of one gear at e/2 and e'/2 exactly, without internal state.
 * e is the distance between the two coupler faces (positive apart);
 * tension positive.
 */
#ifndef DRAFTGEAR_H
#define DRAFTGEAR_H

#include <math.h>

#define DRAFTGEAR_NPOINTS 6     /* 0, 1, ... 5 table steps */

struct draftgear_params {
	double step_m;                      /* table spacing (10 mm) */
	double load_N[DRAFTGEAR_NPOINTS];   /* loading curve, load_N[0] = 0 */
	double unload_ratio;                /* unloading / loading */
	double stop_k_Npm;                  /* stiff stop beyond the table */
	double damping_Nspm;                /* one gear */
	double blend_mps;                   /* hysteresis rate band */
};

struct draftgear_coef {
	double inv_step, d_end;
	double f[DRAFTGEAR_NPOINTS + 1];    /* f[NPOINTS] = f[NPOINTS-1], guard */
	double slope[DRAFTGEAR_NPOINTS];
	double unload, stop_k, damping, half_inv_blend;
};

void draftgear_coef_init(struct draftgear_coef *c, const struct draftgear_params *p);

/* Returns 0, or -1 with a reason in *WHY for an invalid table. */
int draftgear_check(const struct draftgear_params *p, const char **why);

/*
 * Loading-curve force (N) of one gear at deflection magnitude AD_M >= 0.
 * SEL (a constant where it is inlined) = 1 picks the table's segment by
 * selects, not an indexed load, so that a loop over couplers runs on
 * vectors (GCC does not gather from the table); 0 indexes (cheaper in
 * scalar code).  The same segment, so the same value, either way.
 */
_Static_assert(DRAFTGEAR_NPOINTS == 6, "draftgear_loading selects among 5 segments");
static inline double
draftgear_loading_sel(const struct draftgear_coef *c, double ad_m, int sel)
{
	double dt = ad_m < c->d_end ? ad_m : c->d_end;
	double pos = dt * c->inv_step;
	int i = (int)pos;
	double over = ad_m - c->d_end, f, slope;

	i = i > DRAFTGEAR_NPOINTS - 2 ? DRAFTGEAR_NPOINTS - 2 : i;
	if (sel) {
		f = c->f[0];
		slope = c->slope[0];
		f = i >= 1 ? c->f[1] : f;
		slope = i >= 1 ? c->slope[1] : slope;
		f = i >= 2 ? c->f[2] : f;
		slope = i >= 2 ? c->slope[2] : slope;
		f = i >= 3 ? c->f[3] : f;
		slope = i >= 3 ? c->slope[3] : slope;
		f = i >= 4 ? c->f[4] : f;
		slope = i >= 4 ? c->slope[4] : slope;
	} else {
		f = c->f[i];
		slope = c->slope[i];
	}
	return f + (pos - i) * slope + c->stop_k * (over > 0.0 ? over : 0.0);
}

static inline double
draftgear_loading(const struct draftgear_coef *c, double ad_m)
{
	return draftgear_loading_sel(c, ad_m, 0);
}

/* Force (N, tension positive) of one gear at deflection D_M and rate
 * V_MPS; SEL as in draftgear_loading_sel. */
static inline double
draftgear_force_sel(const struct draftgear_coef *c, double d_m, double v_mps, int sel)
{
	double ad = fabs(d_m);
	double u = d_m >= 0.0 ? v_mps : -v_mps;      /* d|d|/dt */
	double w = 0.5 + u * c->half_inv_blend;
	double f;

	w = w < 0.0 ? 0.0 : (w > 1.0 ? 1.0 : w);
	f = draftgear_loading_sel(c, ad, sel) * (c->unload + (1.0 - c->unload) * w);
	return copysign(f, d_m) + c->damping * v_mps;
}

/* Force of a connection (two gears in series) at face distance E_M, rate
 * V; SEL as in draftgear_loading_sel. */
static inline double
draftgear_pair_force_sel(const struct draftgear_coef *c, double e_m, double v_mps, int sel)
{
	return draftgear_force_sel(c, 0.5 * e_m, 0.5 * v_mps, sel);
}

static inline double
draftgear_force(const struct draftgear_coef *c, double d_m, double v_mps)
{
	return draftgear_force_sel(c, d_m, v_mps, 0);
}

static inline double
draftgear_pair_force(const struct draftgear_coef *c, double e_m, double v_mps)
{
	return draftgear_pair_force_sel(c, e_m, v_mps, 0);
}

/*
 * The face distance e at which a connection at rest (rate 0) carries
 * F_N (tension positive): the inverse of the rest characteristic.
 */
double draftgear_pair_deflection_at_rest(const struct draftgear_coef *c, double f_N);

#endif
