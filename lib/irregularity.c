/* irregularity: an FRA class's vertical profile by inverse FFT (see irregularity.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_rng.h>

#include "irregularity.h"

/* One-sided PSD in m^2/(rad/m) (the cm^2 of the FRA form times 1e-4). */
static double
psd_m2(const struct irregularity_params *p, double om)
{
	double oc2 = p->psd_omegac_radpm * p->psd_omegac_radpm;

	return 1e-4 * p->psd_k * p->psd_av_cm2radpm * oc2 / (om * om * (om * om + oc2));
}

/* Av (cm^2 rad/m) of FRA classes 1..6; k and Omegac are the same for all. */
static const double fra_av_cm2radpm[IRREGULARITY_FRA_CLASSES] =
    { 1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339 };
#define FRA_K           0.25
#define FRA_OMEGAC      0.8245

int
irregularity_set_fra_class(struct irregularity_params *p, double cls)
{
	int c;

	if (!(cls >= 1.0 && cls <= IRREGULARITY_FRA_CLASSES) || cls != floor(cls))
		return -1;
	c = (int)cls;
	p->psd_k = FRA_K;
	p->psd_av_cm2radpm = fra_av_cm2radpm[c - 1];
	p->psd_omegac_radpm = FRA_OMEGAC;
	return 0;
}

int
irregularity_fra_class(const struct irregularity_params *p)
{
	int c;

	if (p->psd_k != FRA_K || p->psd_omegac_radpm != FRA_OMEGAC)
		return 0;
	for (c = 1; c <= IRREGULARITY_FRA_CLASSES; c++)
		if (p->psd_av_cm2radpm == fra_av_cm2radpm[c - 1])
			return c;
	return 0;
}

double
irregularity_rms_closed_form(const struct irregularity_params *p)
{
	double o1 = 2.0 * M_PI / p->lambda_max_m, o2 = 2.0 * M_PI / p->lambda_min_m;
	double oc = p->psd_omegac_radpm;
	double var = 1e-4 * p->psd_k * p->psd_av_cm2radpm *
	    (1.0 / o1 - 1.0 / o2 - (atan(o2 / oc) - atan(o1 / oc)) / oc);

	return sqrt(var);
}

void
irregularity_free(struct irregularity *irr)
{
	free(irr->eta_m);
	memset(irr, 0, sizeof *irr);
}

int
irregularity_build(struct irregularity *irr, const struct irregularity_params *p,
    double x_from_m, double x_to_m, unsigned long seed, int enabled,
    char *err, size_t errlen)
{
	double span = x_to_m - x_from_m, h = p->step_m, L, dom;
	size_t n = 1024, j;
	gsl_rng *rng;
	int rc;

	memset(irr, 0, sizeof *irr);
	if (!(span > 0.0) || !(h > 0.0)) {
		snprintf(err, errlen, "irregularity: empty stretch or step");
		return -1;
	}
	/* at most 2^28 points: irregularity_at_unchecked indexes with an int */
	while (n * h < span && n < ((size_t)1 << 28))
		n *= 2;
	if (n * h < span) {
		snprintf(err, errlen, "irregularity: stretch too long (%.0f m)", span);
		return -1;
	}
	if (!enabled)
		n = 2;      /* a perfect rail: a table of zeros */
	if ((irr->eta_m = calloc(n + 1, sizeof *irr->eta_m)) == NULL) {
		snprintf(err, errlen, "irregularity: out of memory");
		return -1;
	}
	irr->n = n;
	irr->x0_m = x_from_m;
	irr->inv_h = 1.0 / h;
	if (!enabled) {
		irr->inv_h = 0.0;       /* every position reads eta_m[0] = 0 */
		return 0;
	}
	if ((rng = gsl_rng_alloc(gsl_rng_mt19937)) == NULL) {
		irregularity_free(irr);
		snprintf(err, errlen, "irregularity: out of memory");
		return -1;
	}
	gsl_rng_set(rng, seed);
	L = n * h;
	dom = 2.0 * M_PI / L;
	/*
	 * Halfcomplex layout (GSL radix-2): data[j] = Re z_j (0 <= j <= n/2),
	 * data[n-j] = Im z_j.  The backward transform gives
	 * x_k = sum_j 2*Re(z_j*exp(2*pi*i*j*k/n)), so z_j = (A_j/2)*exp(i*phi_j)
	 * makes x_k = sum_j A_j*cos(Omega_j*x + phi_j).  Phases are drawn for
	 * every bin (in order) so a band change does not reshuffle the others.
	 */
	for (j = 1; j < n / 2; j++) {
		double om = j * dom, phi = 2.0 * M_PI * gsl_rng_uniform(rng);
		double lam = 2.0 * M_PI / om;

		/* out of the band (most bins: lambda < 1 m at a 5 cm step) the bin
		 * stays zero, its phase drawn all the same */
		if (lam >= p->lambda_min_m && lam <= p->lambda_max_m) {
			double amp = sqrt(2.0 * psd_m2(p, om) * dom);

			irr->eta_m[j] = 0.5 * amp * cos(phi);
			irr->eta_m[n - j] = 0.5 * amp * sin(phi);
		}
	}
	gsl_rng_free(rng);
	/* n is a power of two, so the transform cannot fail on its length. */
	rc = gsl_fft_halfcomplex_radix2_backward(irr->eta_m, 1, n);
	if (rc != GSL_SUCCESS) {
		irregularity_free(irr);
		snprintf(err, errlen, "irregularity: FFT failed");
		return -1;
	}
	irr->eta_m[n] = irr->eta_m[0];
	return 0;
}
