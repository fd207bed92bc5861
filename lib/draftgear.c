/* draftgear: look-up table draft gear with hysteresis (see draftgear.h). */
#include <math.h>

#include "draftgear.h"

void
draftgear_coef_init(struct draftgear_coef *c, const struct draftgear_params *p)
{
	int i;

	c->inv_step = 1.0 / p->step_m;
	c->d_end = p->step_m * (DRAFTGEAR_NPOINTS - 1);
	for (i = 0; i < DRAFTGEAR_NPOINTS; i++)
		c->f[i] = p->load_N[i];
	c->f[DRAFTGEAR_NPOINTS] = p->load_N[DRAFTGEAR_NPOINTS - 1];
	for (i = 0; i < DRAFTGEAR_NPOINTS - 1; i++)
		c->slope[i] = c->f[i + 1] - c->f[i];
	c->slope[DRAFTGEAR_NPOINTS - 1] = 0.0;
	c->unload = p->unload_ratio;
	c->stop_k = p->stop_k_Npm;
	c->damping = p->damping_Nspm;
	c->half_inv_blend = 0.5 / p->blend_mps;
}

int
draftgear_check(const struct draftgear_params *p, const char **why)
{
	int i;

	if (p->load_N[0] != 0.0) {
		*why = "draftgear loading curve must start at 0 N (zero slack)";
		return -1;
	}
	for (i = 1; i < DRAFTGEAR_NPOINTS; i++)
		if (!(p->load_N[i] > p->load_N[i - 1])) {
			*why = "draftgear loading curve must increase";
			return -1;
		}
	if (!(p->unload_ratio > 0.0 && p->unload_ratio <= 1.0)) {
		*why = "draftgear unload ratio must be in (0, 1]";
		return -1;
	}
	return 0;
}

double
draftgear_pair_deflection_at_rest(const struct draftgear_coef *c, double f_N)
{
	/* Rest force of one gear: 0.5*(1 + unload)*f_load(|d|); bisection on |d|. */
	double target = fabs(f_N) / (0.5 * (1.0 + c->unload));
	double lo = 0.0, hi = c->d_end;
	int i;

	if (target == 0.0)
		return 0.0;
	while (draftgear_loading(c, hi) < target)
		hi *= 2.0;
	for (i = 0; i < 200 && hi - lo > 1e-15; i++) {
		double mid = 0.5 * (lo + hi);

		if (draftgear_loading(c, mid) < target)
			lo = mid;
		else
			hi = mid;
	}
	/* one gear at d, the pair at e = 2*d */
	return copysign(2.0 * 0.5 * (lo + hi), f_N);
}
