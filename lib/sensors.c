/* sensors: see sensors.h. */
#include "sensors.h"

#include <math.h>
#include <stddef.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "rngstream.h"

void
sensors_params_default(struct sensors_params *p)
{
	p->switch_gap_m = 1.0;
	p->gnss_std_m = 0.05;
	p->gnss_corr_time_s = 2.0;
	p->gnss_dt_s = 0.1;
	p->its_std_m = 0.025;
	p->its_corr_time_s = 0.0;
	p->its_dt_s = 0.01;
	p->disturbances = 1;
}

static int
bad(double v, double lo, double hi)
{
	return !isfinite(v) || v < lo || v > hi;
}

const char *
sensors_params_check(const struct sensors_params *p)
{
	if (bad(p->switch_gap_m, -1e3, 1e3))
		return "sensor switch gap must be in [-1000, 1000] m";
	if (bad(p->gnss_std_m, 0, 100) || bad(p->its_std_m, 0, 100))
		return "sensor standard deviations must be in [0, 100] m";
	if (bad(p->gnss_corr_time_s, 0, 1e6) || bad(p->its_corr_time_s, 0, 1e6))
		return "sensor correlation times must be in [0, 1e6] s";
	if (bad(p->gnss_dt_s, 1e-6, 1e3) || p->gnss_dt_s == 0 ||
	    bad(p->its_dt_s, 1e-6, 1e3))
		return "sensor sample intervals must be in [1e-6, 1000] s";
	return NULL;
}

/*
 * The steady-state Kalman filter of the header as an AR(1): for a
 * correlation time T and sample interval dt, K = 1 - exp(-dt/T) (T = 0:
 * K = 1, white), input std sqrt(r) = std*sqrt((2 - K)/K).
 */
static int
ar1_init(struct sensors_ar1 *a, double std, double corr_s, double dt_s,
    unsigned long seed)
{
	gsl_rng *r;

	a->rng = NULL;
	if ((r = gsl_rng_alloc(gsl_rng_mt19937)) == NULL)
		return -1;
	gsl_rng_set(r, seed);
	a->rng = r;
	a->dt_s = dt_s;
	a->gain = corr_s > 0 ? -expm1(-dt_s / corr_s) : 1.0;
	a->phi = 1.0 - a->gain;
	a->meas_std = std * sqrt((2.0 - a->gain) / a->gain);
	/* Start in the stationary distribution, N(0, std^2). */
	a->x = std > 0 ? gsl_ran_gaussian(r, std) : 0.0;
	a->k = 0;
	return 0;
}

static void
ar1_free(struct sensors_ar1 *a)
{
	if (a->rng != NULL)
		gsl_rng_free(a->rng);
	a->rng = NULL;
}

/* Advances to the sample holding at T_S and returns it. */
static double
ar1_at(struct sensors_ar1 *a, double t_s)
{
	long want = (long)floor(t_s / a->dt_s + 1e-9);

	while (a->k < want) {
		/* Kalman update x += K*(z - x) with z ~ N(0, r). */
		double z = a->meas_std > 0 ?
		    gsl_ran_gaussian(a->rng, a->meas_std) : 0.0;

		a->x += a->gain * (z - a->x);
		a->k++;
	}
	return a->x;
}

int
sensors_init(struct sensors *s, const struct sensors_params *p,
    unsigned long long seed)
{
	s->gnss_leader.rng = s->gnss_follower.rng = s->its.rng = NULL;
	if (sensors_params_check(p) != NULL)
		return -1;
	s->p = *p;
	s->regime = 1;
	if (ar1_init(&s->gnss_leader, p->gnss_std_m, p->gnss_corr_time_s,
	    p->gnss_dt_s, rngstream_seed(seed, RNGSTREAM_GNSS_LEADER)) != 0 ||
	    ar1_init(&s->gnss_follower, p->gnss_std_m, p->gnss_corr_time_s,
	    p->gnss_dt_s, rngstream_seed(seed, RNGSTREAM_GNSS_FOLLOWER)) != 0 ||
	    ar1_init(&s->its, p->its_std_m, p->its_corr_time_s,
	    p->its_dt_s, rngstream_seed(seed, RNGSTREAM_INTERTRAIN)) != 0) {
		sensors_free(s);
		return -1;
	}
	return 0;
}

void
sensors_free(struct sensors *s)
{
	ar1_free(&s->gnss_leader);
	ar1_free(&s->gnss_follower);
	ar1_free(&s->its);
}

double
sensors_gnss_leader_m(struct sensors *s, double t_s)
{
	return ar1_at(&s->gnss_leader, t_s);
}

double
sensors_gnss_follower_m(struct sensors *s, double t_s)
{
	return ar1_at(&s->gnss_follower, t_s);
}

double
sensors_its_m(struct sensors *s, double t_s)
{
	return ar1_at(&s->its, t_s);
}

double
sensors_gap_error(struct sensors *s, double t_s, double gap_m)
{
	/* Every process advances, used or not (path independence). */
	double el = ar1_at(&s->gnss_leader, t_s);
	double ef = ar1_at(&s->gnss_follower, t_s);
	double ei = ar1_at(&s->its, t_s);

	s->regime = gap_m > s->p.switch_gap_m;
	if (!s->p.disturbances)
		return 0.0;
	return s->regime ? el - ef : ei;
}
