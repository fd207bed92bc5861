/* brakes: see brakes.h. */
#include "brakes.h"

#include <math.h>
#include <stddef.h>

/*
 * The defaults (doc/controller.md section 17).  Emergency: d0calc's ab.
 * Service: a full service brake of a disc-braked multiple unit is about
 * 9%g (0.88 m/s^2, rail-traction.com, "What is low adhesion"); 0.9.
 * Adhesion: 0.20-0.40 on dry clean rail, 0.10-0.20 wet (same source);
 * 0.15, a wet rail, still above the 0.122 the emergency rate needs.
 * tau and v_band: assumed (brakes.h).
 */
void
brakes_params_default(struct brakes_params *p)
{
	p->emergency_mps2 = 1.2;
	p->service_mps2 = 0.9;
	p->tau_s = 0.6;
	p->adhesion = 0.15;
	p->v_band_mps = 0.05;
	p->fallback_level = 2;
}

const char *
brakes_params_check(const struct brakes_params *p)
{
	if (!isfinite(p->emergency_mps2) || !(p->emergency_mps2 > 0) ||
	    p->emergency_mps2 > 10)
		return "emergency deceleration must be in (0, 10] m/s^2";
	if (!isfinite(p->service_mps2) || !(p->service_mps2 > 0) ||
	    p->service_mps2 > p->emergency_mps2)
		return "service deceleration must be in (0, emergency] m/s^2";
	if (!isfinite(p->tau_s) || !(p->tau_s > 0) || p->tau_s > 60)
		return "brake build-up time constant must be in (0, 60] s";
	if (!isfinite(p->adhesion) || !(p->adhesion > 0) || p->adhesion > 1)
		return "adhesion limit must be in (0, 1]";
	if (!isfinite(p->v_band_mps) || !(p->v_band_mps > 0) ||
	    p->v_band_mps > 1)
		return "standstill speed band must be in (0, 1] m/s";
	if (p->fallback_level != 1 && p->fallback_level != 2)
		return "fallback level must be 1 (full service) or 2 (emergency)";
	return NULL;
}

const char *
brakes_demand_check(const struct brakes_demand *d)
{
	switch (d->level) {
	case BRAKES_NONE:
	case BRAKES_EMERGENCY:
		return NULL;
	case BRAKES_SERVICE:
		if (!isfinite(d->fraction) || d->fraction < 0 || d->fraction > 1)
			return "service brake fraction must be in [0, 1]";
		return NULL;
	}
	return "unknown brake level";
}

double
brakes_target_mps2(const struct brakes_params *p, const struct brakes_demand *d)
{
	switch (d->level) {
	case BRAKES_SERVICE:
		return d->fraction * p->service_mps2;
	case BRAKES_EMERGENCY:
		return p->emergency_mps2;
	case BRAKES_NONE:
		break;
	}
	return 0;
}

static double
m_eff(const struct brakes_train *t, int i)
{
	return t->m_eff_kg != NULL ? t->m_eff_kg[i] : t->m_kg[i];
}

double
brakes_demand_N(const struct brakes_params *p, const struct brakes_demand *d,
    const struct brakes_train *t)
{
	double m = 0;
	int i;

	for (i = 0; i < t->n; i++)
		m += m_eff(t, i);
	return brakes_target_mps2(p, d) * m;
}

double
brakes_car_limit_N(const struct brakes_params *p, double m_kg, double m_eff_kg,
    double dynamic_N)
{
	double equip = p->emergency_mps2 * m_eff_kg;
	double adh = p->adhesion * m_kg * BRAKES_G_MPS2 - dynamic_N;

	if (adh < 0)
		adh = 0;
	return equip < adh ? equip : adh;
}

/*
 * The dynamic brake of each motor car for a demand of DEMAND_N: the
 * whole demand shared evenly, at most the envelope and the adhesion of
 * the lightest motor car (an even share must fit every one).
 */
static double
dynamic_share_N(const struct brakes_params *p, const struct brakes_train *t,
    double demand_N, double dyn_limit_N, int *n_motor)
{
	double share = HUGE_VAL;
	int i, nm = 0;

	for (i = 0; i < t->n; i++) {
		double adh = p->adhesion * t->m_kg[i] * BRAKES_G_MPS2;

		if (t->motor[i] == 0)
			continue;
		nm++;
		if (adh < share)
			share = adh;
	}
	*n_motor = nm;
	if (nm == 0 || !(dyn_limit_N > 0))
		return 0;
	if (dyn_limit_N < share)
		share = dyn_limit_N;
	if (demand_N / nm < share)
		share = demand_N / nm;
	return share;
}

/*
 * Spreads REST_N over the cars in proportion to their effective masses,
 * each at most its LIMIT (brakes_car_limit_N with its dynamic share);
 * what a saturated car cannot take goes round again to those with room.
 * Every round saturates a car or places everything: at most n + 1.
 * Returns what is left.
 */
static double
spread(const struct brakes_params *p, const struct brakes_train *t,
    double share_N, double rest_N, double *f)
{
	int i, round;

	for (round = 0; round <= t->n && rest_N > 0; round++) {
		double w = 0, placed = 0;
		int saturated = 0;

		for (i = 0; i < t->n; i++)
			if (f[i] < brakes_car_limit_N(p, t->m_kg[i], m_eff(t, i),
			    t->motor[i] != 0 ? share_N : 0))
				w += m_eff(t, i);
		if (!(w > 0))
			break;
		for (i = 0; i < t->n; i++) {
			double lim = brakes_car_limit_N(p, t->m_kg[i], m_eff(t, i),
			    t->motor[i] != 0 ? share_N : 0), add;

			if (!(f[i] < lim))
				continue;
			add = rest_N * m_eff(t, i) / w;
			if (f[i] + add >= lim) {
				add = lim - f[i];
				saturated = 1;
			}
			f[i] += add;
			placed += add;
		}
		rest_N = saturated ? rest_N - placed : 0;
	}
	return rest_N > 0 ? rest_N : 0;
}

double
brakes_blend(const struct brakes_params *p, const struct brakes_demand *d,
    const struct brakes_train *t, double dyn_limit_N, double *friction_N,
    double *shortfall_N)
{
	double demand = brakes_demand_N(p, d, t), share = 0, rest;
	int i, nm = 0;

	for (i = 0; i < t->n; i++)
		friction_N[i] = 0;
	if (d->level == BRAKES_SERVICE)
		share = dynamic_share_N(p, t, demand, dyn_limit_N, &nm);
	rest = spread(p, t, share, demand - share * nm, friction_N);
	if (shortfall_N != NULL)
		*shortfall_N = rest;
	return share * nm;
}

double
brakes_rate_N_s(const struct brakes_params *p, double target_N, double applied_N)
{
	return (target_N - applied_N) / p->tau_s;
}

double
brakes_step_N(const struct brakes_params *p, double applied0_N, double target_N,
    double t_s)
{
	return target_N + (applied0_N - target_N) * exp(-t_s / p->tau_s);
}

double
brakes_force_N(const struct brakes_params *p, double applied_N, double m_kg,
    double v_mps)
{
	double adh = p->adhesion * m_kg * BRAKES_G_MPS2;
	double f = applied_N < adh ? applied_N : adh;

	if (f < 0)
		f = 0;
	return -f * tanh(v_mps / p->v_band_mps);
}
