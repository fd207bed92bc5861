/* ato: leader PID speed controller with acceleration and jerk limits (see ato.h). */
#include <math.h>

#include "ato.h"

void
ato_init(struct ato *a, const struct ato_params *p, double v_ref_mps,
    double a_preset_mps2)
{
	a->p = *p;
	a->v_ref_mps = v_ref_mps;
	a->integral_mps2 = a_preset_mps2;
	a->demand_mps2 = a_preset_mps2;
	a->e_prev_mps = 0.0;
	a->started = 0;
}

double
ato_update(struct ato *a, double v_mps, double dt_s)
{
	double e = a->v_ref_mps - v_mps;
	double de = a->started ? (e - a->e_prev_mps) / dt_s : 0.0;
	double raw, lim, step, out;

	raw = a->p.kp_1ps * e + a->integral_mps2 + a->p.ki_1ps2 * e * dt_s +
	    a->p.kd * de;
	lim = a->p.acc_max_mps2;
	out = raw > lim ? lim : (raw < -lim ? -lim : raw);
	step = a->p.jerk_max_mps3 * dt_s;
	if (out > a->demand_mps2 + step)
		out = a->demand_mps2 + step;
	if (out < a->demand_mps2 - step)
		out = a->demand_mps2 - step;
	/* Conditional integration (anti-windup): hold I while the output is
	 * limited and e would push it further into the limit. */
	if (!((out < raw && e > 0.0) || (out > raw && e < 0.0)))
		a->integral_mps2 += a->p.ki_1ps2 * e * dt_s;
	a->e_prev_mps = e;
	a->started = 1;
	a->demand_mps2 = out;
	return out;
}
