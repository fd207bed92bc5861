/* wheelrail: Hertz normal contact and Polach creep force (see wheelrail.h). */
#include <math.h>

#include "wheelrail.h"

void
wheelrail_coef_init(struct wheelrail_coef *c, const struct wheelrail_params *p)
{
	/* delta_ref = (Q_ref/C_H)^(2/3): Hertz compression at the reference load. */
	double delta_ref = pow(p->q_ref_n / p->hertz_c, 2.0 / 3.0);

	c->two_ch = 2.0 * p->hertz_c;
	c->eps_k = M_PI * p->shear_modulus_pa * p->kalker_c11 * p->semi_a_m *
	    p->semi_b_m / (4.0 * p->hertz_c * delta_ref);
	c->ka = p->polach_ka;
	c->ks = p->polach_ks;
	c->mu0 = p->mu0;
	c->mu_a = p->mu_a;
	c->mu_b = p->mu_b_spm;
	c->two_over_pi = 2.0 / M_PI;
}

double
wheelrail_static_compression(const struct wheelrail_params *p, double n_N)
{
	/* N = 2*C_H*delta^1.5  =>  delta = (N/(2*C_H))^(2/3). */
	return pow(n_N / (2.0 * p->hertz_c), 2.0 / 3.0);
}

double
wheelrail_creepage_for_force(const struct wheelrail_coef *c, double n_N,
    double v_mps, double f_N)
{
	double sq, delta, s = 0.0, h = 1e-9;
	int i;

	if (n_N <= 0.0 || v_mps <= 0.0 || f_N == 0.0)
		return 0.0;
	delta = pow(n_N / c->two_ch, 2.0 / 3.0);
	sq = sqrt(delta);
	/* Newton with a numerical derivative; F(s) is monotone below saturation. */
	for (i = 0; i < 60; i++) {
		double f = wheelrail_creep(c, n_N, sq, v_mps, v_mps * (1.0 + s)) - f_N;
		double f2 = wheelrail_creep(c, n_N, sq, v_mps, v_mps * (1.0 + s + h)) - f_N;
		double d = (f2 - f) / h;
		double ds;

		if (d <= 0.0)
			break;
		ds = -f / d;
		s += ds;
		if (fabs(ds) < 1e-15)
			break;
	}
	return s;
}
