/*
 * brakes: the friction (electro-pneumatic) brake of a train and its
 * blending with the motor cars' dynamic brake (doc/controller.md section 17).
 * Pure functions: no I/O, no allocation, no state but what the caller
 * passes.  This module never prints and never exits.
 *
 * Demand.  A brake level (none, service at a fraction 0..1 of the service
 * rate, emergency) sets the train's target deceleration
 *     a = 0,  fraction * a_service,  a_emergency
 * and the force for the whole train F = a * sum(m_eff) (m_eff the cars'
 * effective masses, rotary inertia included when the caller has it).
 *
 * Blending (brakes_blend).  Service: the dynamic brake first, up to the
 * motor cars' envelope n_motor * F_B(v) (traction.h), shared evenly among
 * the motor cars as the model shares its T/B force; the friction brake
 * supplies the rest, spread over the cars in proportion to their
 * effective masses (equal deceleration of every car, no coupler force
 * from the brake alone).  Emergency: friction alone, at its full force on
 * every car, the dynamic brake not counted on (an emergency brake is
 * friction-only and fail-safe; the caller cuts traction).  Each car's
 * friction force is limited by
 *     its equipment   a_emergency * m_eff       (sized for the emergency rate)
 *     adhesion        mu * m * g - (its dynamic brake share)
 * and what a saturated car cannot take goes to the cars with room, so the
 * sum meets the demand unless every car is at its limit (the shortfall is
 * returned).
 *
 * Build-up.  The applied friction force f of a car follows its target u
 * with a first-order lag, tau*f' + f = u (brakes_rate_N_s: an ODE state
 * like the T/B lag fa of train.h), whose step response is
 *     f(t) = u + (f0 - u) * exp(-t/tau)                   (brakes_step_N)
 * A first-order lag rather than a dead time plus a ramp: it is an ODE
 * state without a history buffer, smooth for the integrators, the form
 * the T/B lag already has, and with tau = 0.6 s it reaches 63% at 0.6 s
 * and 90% at tau*ln 10 = 1.38 s, inside the 1-2 s build-up of an EMU's
 * EP brake (assumed; doc/controller.md section 17).  Release uses the same tau.
 *
 * Standstill.  The force on a car opposes its motion through a smooth
 * sign, F_x = -f * tanh(v / v_band): zero at v = 0, so a stopped train
 * stays stopped on level track, with no switching and no chatter.  It
 * adds an eigenvalue of about -a/v_band near v = 0 (24 1/s at 1.2 m/s^2
 * and v_band = 0.05 m/s) and lengthens a stop from v0 by
 * (pi^2/12) * v_band^2 / a (1.7 mm at the defaults: the integral of
 * v*(coth(v/v_band) - 1)/a over v).  On a gradient it lets a braked train
 * creep at v_band * atanh(g*grade / a) (4.1 mm/s at 1%); a parking
 * brake is out of scope.
 */
#ifndef BRAKES_H
#define BRAKES_H

/* Standard gravity (m/s^2), for the adhesion limit. */
#define BRAKES_G_MPS2 9.80665

enum brakes_level {
	BRAKES_NONE = 0,
	BRAKES_SERVICE = 1,     /* at a fraction 0..1 of the service rate */
	BRAKES_EMERGENCY = 2
};

/* A brake demand: a level and, for a service brake, its fraction. */
struct brakes_demand {
	enum brakes_level level;
	double fraction;        /* BRAKES_SERVICE only, in [0, 1] */
};

struct brakes_params {
	double emergency_mps2;  /* 1.2: d0calc's ab (doc/model.md section 2) */
	double service_mps2;    /* 0.9: about 9%g, a full service brake */
	double tau_s;           /* 0.6: build-up lag (90% in 1.38 s) */
	double adhesion;        /* 0.15: braking adhesion limit, lumped model */
	double v_band_mps;      /* 0.05: the smooth sign's speed band */
	double fallback_level;  /* 2: the radio fallback brakes in emergency
	                         * (d0's case), 1: at the full service level */
};

/* The train the blending spreads the force over, n cars front to rear. */
struct brakes_train {
	int n;
	const double *m_kg;     /* static mass of each car (adhesion) */
	const double *m_eff_kg; /* effective mass (demand, spread); NULL: m_kg */
	const double *motor;    /* 1.0 for a motor car, 0.0 a trailer */
};

/* Fills P with the defaults above. */
void brakes_params_default(struct brakes_params *p);

/*
 * Checks P; returns NULL when valid, else a reason ("service deceleration
 * must be in (0, emergency]") for the caller to print.
 */
const char *brakes_params_check(const struct brakes_params *p);

/* Checks D: a known level, a service fraction in [0, 1]; NULL or a reason. */
const char *brakes_demand_check(const struct brakes_demand *d);

/* The train's target deceleration (m/s^2, >= 0) for a valid demand D. */
double brakes_target_mps2(const struct brakes_params *p,
    const struct brakes_demand *d);

/* The brake force (N, >= 0) the whole train T needs for demand D. */
double brakes_demand_N(const struct brakes_params *p,
    const struct brakes_demand *d, const struct brakes_train *t);

/* The friction force one car can take (N): min(equipment, adhesion). */
double brakes_car_limit_N(const struct brakes_params *p, double m_kg,
    double m_eff_kg, double dynamic_N);

/*
 * Blends demand D for train T at speed V_MPS with the dynamic-brake
 * envelope DYN_LIMIT_N of one motor car (traction_brake_limit_N at that
 * speed; 0 for a train without one).  Writes each car's friction target
 * FRICTION_N[n] (>= 0) and returns the whole train's dynamic brake force
 * (>= 0, to be shared evenly among the motor cars: 0 in emergency).
 * *SHORTFALL_N (may be NULL) gets the force no car could take.
 */
double brakes_blend(const struct brakes_params *p,
    const struct brakes_demand *d, const struct brakes_train *t,
    double dyn_limit_N, double *friction_N, double *shortfall_N);

/* Build-up (tau*f' + f = u): d(applied)/dt for target TARGET_N. */
double brakes_rate_N_s(const struct brakes_params *p, double target_N,
    double applied_N);

/* The closed form: APPLIED0_N after T_S s of a constant TARGET_N. */
double brakes_step_N(const struct brakes_params *p, double applied0_N,
    double target_N, double t_s);

/*
 * The force along the track on a car of static mass M_KG moving at V_MPS
 * with the applied friction force APPLIED_N (>= 0): the adhesion limit,
 * then the smooth sign, -min(f, mu*m*g) * tanh(v / v_band).
 */
double brakes_force_N(const struct brakes_params *p, double applied_N,
    double m_kg, double v_mps);

#endif
