/* plant1d: see plant1d.h. */
#include "plant1d.h"

#include <math.h>

#define G_MPS2 9.80665

void
plant1d_params_default(struct plant1d_params *p)
{
	struct dcctl_params c;

	dcctl_params_default(&c);
	p->mass_kg = c.mass_kg;
	p->grav_mass_kg = c.grav_mass_kg;
	p->tau_s = 0.3;
	p->r0_N = 0.0059 * c.grav_mass_kg;
	p->r1_N_per_mps = 1.18e-4 * c.grav_mass_kg;
	p->r2_N_per_mps2 = 6.0;
	p->grade_permille = 0;
	p->saturate = 1;
	p->env = c.env;
}

double
plant1d_resistance(const struct plant1d_params *p, double v_mps)
{
	return p->r0_N + p->r1_N_per_mps * v_mps +
	    p->r2_N_per_mps2 * v_mps * v_mps +
	    p->grav_mass_kg * G_MPS2 * sin(atan(p->grade_permille / 1000));
}

double
plant1d_acc(const struct plant1d_params *p, const struct plant1d *s)
{
	return (s->fa_N - plant1d_resistance(p, s->v_mps)) / p->mass_kg;
}

/* Right-hand side of Eq 1: (x, v, fa)' for the held command U. */
static void
rhs(const struct plant1d_params *p, const struct plant1d *s, double u,
    struct plant1d *d)
{
	d->x_m = s->v_mps;
	d->v_mps = plant1d_acc(p, s);
	d->fa_N = (u - s->fa_N) / p->tau_s;
}

static void
axpy(struct plant1d *y, const struct plant1d *x, double h,
    const struct plant1d *d)
{
	y->x_m = x->x_m + h * d->x_m;
	y->v_mps = x->v_mps + h * d->v_mps;
	y->fa_N = x->fa_N + h * d->fa_N;
}

double
plant1d_step(const struct plant1d_params *p, struct plant1d *s, double u_N,
    double dt_s)
{
	struct plant1d k1, k2, k3, k4, t;

	if (p->saturate) {
		double umin, umax;

		dcctl_envelope_limits(&p->env, s->v_mps, &umin, &umax);
		if (u_N > umax)
			u_N = umax;
		if (u_N < umin)
			u_N = umin;
	}
	rhs(p, s, u_N, &k1);
	axpy(&t, s, dt_s / 2, &k1);
	rhs(p, &t, u_N, &k2);
	axpy(&t, s, dt_s / 2, &k2);
	rhs(p, &t, u_N, &k3);
	axpy(&t, s, dt_s, &k3);
	rhs(p, &t, u_N, &k4);
	s->x_m += dt_s / 6 * (k1.x_m + 2 * k2.x_m + 2 * k3.x_m + k4.x_m);
	s->v_mps += dt_s / 6 * (k1.v_mps + 2 * k2.v_mps + 2 * k3.v_mps + k4.v_mps);
	s->fa_N += dt_s / 6 * (k1.fa_N + 2 * k2.fa_N + 2 * k3.fa_N + k4.fa_N);
	return u_N;
}
