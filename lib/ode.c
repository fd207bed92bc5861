/* ode: classical RK4, fixed step (see ode.h). */
/*
 * GCC's -O2 vectorises only loops whose trip count is a multiple of the
 * vector width; the state's length is not, so allow the cheap cost model
 * (loops with an epilogue) here.  Portable: other compilers ignore it.
 */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("vect-cost-model=cheap")
#endif
#include <stdlib.h>
#include <string.h>

#include "ode.h"

int
ode_rk4_init(struct ode_rk4 *s, size_t dim)
{
	double *block = calloc(5 * (dim ? dim : 1), sizeof *block);

	memset(s, 0, sizeof *s);
	if (block == NULL)
		return -1;
	s->dim = dim;
	s->k1 = block;
	s->k2 = block + dim;
	s->k3 = block + 2 * dim;
	s->k4 = block + 3 * dim;
	s->ytmp = block + 4 * dim;
	return 0;
}

void
ode_rk4_free(struct ode_rk4 *s)
{
	free(s->k1);
	memset(s, 0, sizeof *s);
}

int
ode_rk4_step(struct ode_rk4 *s, const struct ode_system *sys, double t, double h,
    double *y)
{
	return ode_rk4_step_k1(s, sys, t, h, y, NULL);
}

int
ode_rk4_step_k1(struct ode_rk4 *s, const struct ode_system *sys, double t, double h,
    double *y, const double *k1_known)
{
	size_t i, n = s->dim;
	/* restrict: the five arrays never overlap (one block, disjoint parts),
	 * which lets the compiler vectorise the updates. */
	double *restrict k1 = s->k1, *restrict k2 = s->k2, *restrict k3 = s->k3;
	double *restrict k4 = s->k4, *restrict yt = s->ytmp, *restrict yy = y;
	double h2 = 0.5 * h, h6 = h / 6.0, h3 = h / 3.0;
	int rc;

	if (k1_known)
		memcpy(k1, k1_known, n * sizeof *k1);
	else if ((rc = sys->rhs(t, y, k1, sys->params)) != 0)
		return rc;
	for (i = 0; i < n; i++)
		yt[i] = yy[i] + h2 * k1[i];
	if ((rc = sys->rhs(t + h2, yt, k2, sys->params)) != 0)
		return rc;
	for (i = 0; i < n; i++)
		yt[i] = yy[i] + h2 * k2[i];
	if ((rc = sys->rhs(t + h2, yt, k3, sys->params)) != 0)
		return rc;
	for (i = 0; i < n; i++)
		yt[i] = yy[i] + h * k3[i];
	if ((rc = sys->rhs(t + h, yt, k4, sys->params)) != 0)
		return rc;
	for (i = 0; i < n; i++)
		yy[i] = yy[i] + h6 * (k1[i] + k4[i]) + h3 * (k2[i] + k3[i]);
	return 0;
}
