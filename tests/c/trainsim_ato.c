/*
 * trainsim_ato: the leader's ATO over the synthetic example track
 * (issue 3: holds 80 km/h within 0.5 km/h, its demand within 1.5 m/s^2 and
 * 0.9 m/s^3).  Usage: trainsim_ato TRACK [single|coupled] [2d|lumped]
 * [duration_s].  From 5.0 km, FRA class 6 irregularity (seed 1), checks
 * after every step: |v - 80 km/h| <= 0.5 km/h for car 1; at every control
 * period: |a_demand| <= 1.5 m/s^2 and |a_demand(k) - a_demand(k-1)| <=
 * 0.9 m/s^3 * 0.01 s (to 1e-12).  Prints the band and the extremes.
 * First a unit check where the limits bind: a 10 m/s speed error makes the
 * demand ramp at exactly the jerk limit to exactly the acceleration limit,
 * and back down when the error reverses.
 */
#include <math.h>

#include "trainsim_common.h"

struct watch {
	double vmin, vmax, amax, jmax, a_prev;
	long nctl;
};

static int
after_step(void *ctx, struct sim *s, const struct sim_observation *o)
{
	struct watch *w = ctx;
	double v = o->leader_v_mps * 3.6;

	if (v < w->vmin)
		w->vmin = v;
	if (v > w->vmax)
		w->vmax = v;
	if (s->step % s->steps_per_control == 1 || s->steps_per_control == 1) {
		double a = s->ato.demand_mps2, j = fabs(a - w->a_prev) / s->p.control_period_s;

		if (fabs(a) > w->amax)
			w->amax = fabs(a);
		if (w->nctl > 0 && j > w->jmax)
			w->jmax = j;
		w->a_prev = a;
		w->nctl++;
	}
	return 0;
}

int
main(int argc, char *argv[])
{
	struct model_params p;
	struct consist c;
	struct track t;
	struct sim_config cfg;
	struct sim s;
	struct sim_hooks h = { 0 };
	struct watch w = { 1e9, -1e9, 0.0, 0.0, 0.0, 0 };
	char err[512];
	int ok;

	{
		struct ato a;
		double prev = 0.0, jm = 0.0, am = 0.0;
		int k, bad = 0;

		params_default(&p);
		ato_init(&a, &p.ato, 80.0 / 3.6, 0.0);
		for (k = 0; k < 800; k++) {
			double d = ato_update(&a, k < 400 ? 12.0 : 32.0, 0.01);

			if (fabs(d - prev) / 0.01 > jm)
				jm = fabs(d - prev) / 0.01;
			if (fabs(d) > am)
				am = fabs(d);
			if (k == 100 && fabs(d - 101 * 0.009) > 1e-12)
				bad = 1;    /* ramping at the jerk limit */
			if (k == 399 && fabs(d - 1.5) > 1e-12)
				bad = 1;    /* held at the acceleration limit */
			if (k == 799 && fabs(d + 1.5) > 1e-12)
				bad = 1;
			prev = d;
		}
		bad |= jm > 0.9 + 1e-9 || am > 1.5 + 1e-12;
		printf("ato limits: max |demand| %.6f m/s^2, max |jerk| %.6f m/s^3: %s\n", am, jm,
		    bad ? "FAIL" : "ok");
		if (bad)
			return 1;
	}
	if (argc < 2) {
		fprintf(stderr, "usage: trainsim_ato track [single|coupled] [2d|lumped] [duration]\n");
		return 2;
	}
	params_default(&p);
	if (consist_default(&c) < 0)
		return 1;
	if (track_read(&t, argv[1], err, sizeof err) < 0) {
		fprintf(stderr, "%s\n", err);
		return 1;
	}
	default_config(&cfg);
	cfg.two_trains = argc > 2 && strcmp(argv[2], "coupled") == 0;
	cfg.model = argc > 3 && strcmp(argv[3], "lumped") == 0 ? TRAIN_MODEL_LUMPED : TRAIN_MODEL_2D;
	cfg.duration_s = argc > 4 ? strtod(argv[4], NULL) : 240.0;
	cfg.irregularity = 1;
	if (sim_init(&s, &p, &c, &t, &cfg, err, sizeof err) < 0) {
		fprintf(stderr, "sim_init: %s\n", err);
		return 1;
	}
	w.a_prev = s.ato.demand_mps2;
	h.after_step = after_step;
	h.ctx = &w;
	sim_set_hooks(&s, &h);
	if (sim_run(&s, NULL, NULL, err, sizeof err) != 0) {
		fprintf(stderr, "sim_run: %s\n", err);
		return 1;
	}
	ok = w.vmin >= 79.5 && w.vmax <= 80.5 && w.amax <= 1.5 + 1e-12 && w.jmax <= 0.9 + 1e-9;
	printf("%s %s %.0f s from %.0f m to %.0f m: speed %.4f..%.4f km/h (limit 79.5..80.5), "
	    "max |demand| %.4f m/s^2 (1.5), max |jerk| %.4f m/s^3 (0.9), %ld control periods: %s\n",
	    cfg.two_trains ? "coupled" : "single", cfg.model ? "lumped" : "2d", cfg.duration_s,
	    cfg.start_m, train_car_x(&s.train, s.y, 0), w.vmin, w.vmax, w.amax, w.jmax, w.nctl,
	    ok ? "ok" : "FAIL");
	sim_free(&s);
	track_free(&t);
	consist_free(&c);
	return ok ? 0 : 1;
}
