/*
 * ode: the fixed-step integrator, after GSL's ode-initval2 layout (a system
 * struct: right-hand side, dimension, parameters; a stepper with its own
 * workspace).
 *
 * The classical fourth-order Runge-Kutta method (Kutta 1901; Hairer,
 * Norsett, Wanner, Solving ODEs I, section II.1, Table 1.2):
 *
 *     k1 = f(t, y)            k2 = f(t + h/2, y + h/2*k1)
 *     k3 = f(t + h/2, y + h/2*k2)   k4 = f(t + h, y + h*k3)
 *     y += h/6*(k1 + 2*k2 + 2*k3 + k4)
 *
 * Global error O(h^4); its stability region reaches -2.785 on the real axis
 * and +-2.828i on the imaginary axis, which with the wheelset's Hertz mode
 * (about 176 Hz) and creep relaxation (about 1300 1/s) bounds the step near
 * 2e-3 s (doc/convergence.md).  The workspace is allocated once; a step
 * allocates nothing.
 */
#ifndef ODE_H
#define ODE_H

#include <stddef.h>

struct ode_system {
	int (*rhs)(double t, const double *y, double *dydt, void *params);
	size_t dim;
	void *params;
};

struct ode_rk4 {
	size_t dim;
	double *k1, *k2, *k3, *k4, *ytmp;
};

/* Returns 0, or -1 when out of memory. */
int ode_rk4_init(struct ode_rk4 *s, size_t dim);
void ode_rk4_free(struct ode_rk4 *s);

/* Advances Y (dim values) from T by H. Returns the first non-zero rhs status, or 0. */
int ode_rk4_step(struct ode_rk4 *s, const struct ode_system *sys, double t, double h,
    double *y);

/* The same with K1 = f(t, y) already known (NULL: evaluated here), which
 * saves one evaluation when the caller needed the derivative anyway. */
int ode_rk4_step_k1(struct ode_rk4 *s, const struct ode_system *sys, double t, double h,
    double *y, const double *k1);

#endif
