/*
 * irregularity: the rail's vertical irregularity (doc/model.md section 5),
 * the vertical profile of an FRA track class (6 by default), one-sided PSD
 * (cm^2/(rad/m))
 *
 *     S(Omega) = k*Av*Omegac^2 / (Omega^2*(Omega^2 + Omegac^2))
 *
 * sampled as a sum of cosines with random phases over the wavelength band
 * [lambda_min, lambda_max]: on an FFT grid of N = 2^m points at spacing h
 * (period L = N*h), bin j has Omega_j = 2*pi*j/L and amplitude
 * sqrt(2*S(Omega_j)*dOmega), dOmega = 2*pi/L; one inverse real FFT (GSL)
 * gives the profile at every grid point.  Its variance is the PSD's
 * integral over the band (closed form: k*Av*[1/O1 - 1/O2 - (atan(O2/Oc) -
 * atan(O1/Oc))/Oc], about (2.30 mm)^2 for class 6 over 1-50 m).
 * Built once over the stretch the run covers; each wheelset then reads it
 * by linear interpolation (branch-free, no transcendental calls).
 * Up positive (the rail rises).
 */
#ifndef IRREGULARITY_H
#define IRREGULARITY_H

#include <math.h>
#include <stddef.h>

struct irregularity_params {
	double psd_k;               /* k, 0.25 */
	double psd_av_cm2radpm;     /* Av, cm^2 rad/m */
	double psd_omegac_radpm;    /* Omegac, rad/m */
	double lambda_min_m, lambda_max_m;
	double step_m;              /* table spacing h */
};

struct irregularity {
	double x0_m, inv_h;
	size_t n;                   /* table points */
	double *eta_m;              /* n + 1 points, last = first (guard) */
};

/*
 * Builds the table over [X_FROM_M, X_TO_M] from SEED (a gsl_rng seed).
 * ENABLED = 0 gives a perfect track (a table of zeros).  Returns 0, or -1
 * with a message.
 */
int irregularity_build(struct irregularity *irr, const struct irregularity_params *p,
    double x_from_m, double x_to_m, unsigned long seed, int enabled,
    char *err, size_t errlen);
void irregularity_free(struct irregularity *irr);

/*
 * The FRA track classes 1 (roughest) to 6 (smoothest) for the vertical
 * profile: the same k = 0.25 and Omegac = 0.8245 rad/m, Av by class
 * (doc/model.md section 5 has the table and where it comes from).
 */
enum { IRREGULARITY_FRA_CLASSES = 6 };

/*
 * Sets P's k, Av and Omegac to FRA class CLS (a whole number 1 to 6);
 * the band and the step are left as they are.  0, or -1 when CLS is not
 * a class.
 */
int irregularity_set_fra_class(struct irregularity_params *p, double cls);

/* The FRA class whose k, Av and Omegac P has (1 to 6), or 0 for none. */
int irregularity_fra_class(const struct irregularity_params *p);

/* The band's RMS (m) in closed form. */
double irregularity_rms_closed_form(const struct irregularity_params *p);

/* First and last position (m) the table covers. */
static inline double irregularity_start_m(const struct irregularity *irr) { return irr->x0_m; }
static inline double
irregularity_end_m(const struct irregularity *irr)
{
	return irr->inv_h > 0.0 ? irr->x0_m + (double)(irr->n - 1) / irr->inv_h : HUGE_VAL;
}

/*
 * Profile (m) at X_M without the clamp, for the right-hand side: X_M must
 * lie in [irregularity_start_m, irregularity_end_m] (train_check keeps the
 * train 10 m inside).  A perfect rail (ENABLED = 0) has inv_h = 0 and
 * reads its zero at any position.  The index is an int (the table has at
 * most 2^28 points), which vector code converts and gathers in one
 * instruction each; the value is the same as with a size_t.
 */
static inline double
irregularity_at_unchecked(const struct irregularity *irr, double x_m)
{
	double p = (x_m - irr->x0_m) * irr->inv_h;
	int i = (int)p;

	return irr->eta_m[i] + (p - (double)i) * (irr->eta_m[i + 1] - irr->eta_m[i]);
}

/* Profile (m) at X_M; clamped to the table. */
static inline double
irregularity_at(const struct irregularity *irr, double x_m)
{
	double p = (x_m - irr->x0_m) * irr->inv_h;
	double lim = (double)(irr->n - 1);
	size_t i;

	p = p < 0.0 ? 0.0 : (p > lim ? lim : p);
	i = (size_t)p;
	return irr->eta_m[i] + (p - (double)i) * (irr->eta_m[i + 1] - irr->eta_m[i]);
}

#endif
