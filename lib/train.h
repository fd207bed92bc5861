/*
 * train: the cars and couplers of one or two trains as one ODE system,
 * y' = f(t, y), in two implementations behind one interface:
 *
 *   TRAIN_MODEL_2D      each car 7 rigid bodies (car body, 2 bogie frames,
 *                       4 wheelsets) with surge x, bounce z and pitch theta
 *                       (21 DOF a car; a wheelset's pitch rate is its spin
 *                       omega, its spin angle does not enter the forces and
 *                       is not integrated); doc/model.md section 4, appendix.
 *   TRAIN_MODEL_LUMPED  one longitudinal DOF per car, the same draft gears,
 *                       resistance, gradient, traction and lag; the car's
 *                       inertia includes its wheelsets' rotary mass 4*J/r^2
 *                       so both models coast alike.
 *
 * Conventions (doc/model.md appendix): x along the track in the direction of
 * travel (absolute track position), z up, theta nose-up; a point at
 * (a_P forward, h_P up) of a body's CoG moves as x_P = x - h_P*theta,
 * z_P = z + a_P*theta.  z and theta are measured from the static
 * equilibrium on a perfect level track: the suspensions carry their static
 * preloads at z = 0, and a wheelset's Hertz compression is
 * delta = delta0 + eta(x_w) - z_w (delta0 the static compression, eta the
 * irregularity), so the appendix's z_w is our z_w - delta0.
 *
 * State layout (structure of arrays, 2D, n cars; indices of frames are
 * 2*car + {0 front, 1 rear}, of wheelsets 4*car + {0..3, front to rear}):
 *     positions   bx[n] bz[n] bth[n] fx[2n] fz[2n] fth[2n] wx[4n] wz[4n]   17n
 *     velocities  the same 17n in the same order, then omega[4n]           21n
 *     lag         fa[2]: the applied (lagged) T/B force of each train
 *     brakes      fb[2]: the applied friction brake force of each train,
 *                 only after train_enable_brakes (else dim ends at fa)
 * so the derivative of the first 17n entries is a copy of the next 17n.
 * Lumped: x[n] v[n] fa[2] (fb[2]).
 *
 * Friction brakes (train_enable_brakes; doc/controller.md section 17):
 * each train's applied friction force fb follows its target fb_u_N (an
 * input held over a step, like u_N) with the lag tau_b*fb' + fb = u,
 * and is spread over the train's cars in proportion to their effective
 * masses (every car decelerates alike).  Lumped: car i's share f_i acts
 * on the car as -min(f_i, mu*m_i*g)*tanh(v_i/v_band) (brakes.h).  2D: it
 * acts as a torque on each of the car's four wheelsets, a rim force
 * f_i/4*tanh(v_w/v_band) against the spin (v_w the wheelset's speed), so
 * adhesion and wheel slide come from the wheel-rail contact.  The running
 * resistance takes the same smooth sign (below 0.95 m/s), so a stopped
 * train stays stopped.  Without train_enable_brakes the layout, the
 * right-hand side and every bit are as before.
 *
 * Couplers: coupler c (0-based) joins car c and car c+1; its deflection is
 * the distance between the rear coupler face of car c and the front face
 * of car c+1 (positive apart), tension positive.  With two trains the end
 * coupler joins the leader's last car and the follower's first; its mode
 * (latched or compression only) and the two T/B commands are inputs held
 * constant over a step, set between steps by the caller.
 *
 * The right-hand side allocates nothing and touches no state but its
 * scratch arrays (not reentrant on one train object).  Never prints.
 * Implemented in lib/train.c and the pieces lib/train_impl.h lists (the
 * 2D and the lumped right-hand sides, the stiff solve, the thread team,
 * the statics, the checks).
 */
#ifndef TRAIN_H
#define TRAIN_H

#include <stddef.h>

#include "irregularity.h"
#include "params.h"
#include "track.h"

enum train_model { TRAIN_MODEL_2D = 0, TRAIN_MODEL_LUMPED = 1 };

/*
 * The end coupler's force element: latched, a draft-gear pair in tension
 * and compression with zero slack; compression only, no force while the
 * faces are apart.  The coupling state machine (coupling.h) chooses it.
 */
enum train_coupler_mode { TRAIN_COUPLER_COMPRESSION_ONLY = 0, TRAIN_COUPLER_LATCHED = 1 };

/*
 * Every array of struct train, once: X(element type, name, entries per car).
 * The struct's fields, train_init's allocation and train_free all come from
 * these lists: the parameters (read only once set), then the scratch the
 * right-hand side and the stage solve write, car by car (with --threads,
 * each thread has a copy of its own: train_set_threads).  Wheelsets are
 * 4*car + {0..3}, frames 2*car + {0, 1}.
 */
#define TRAIN_ARRAYS(X) TRAIN_PARAM_ARRAYS(X) TRAIN_SCRATCH_ARRAYS(X)
#define TRAIN_PARAM_ARRAYS(X) \
	X(int, type, 1)               /* PARAMS_TRAILER or PARAMS_MOTOR */ \
	X(int, train_of, 1)           /* 0 leader, 1 follower */ \
	X(double, motor, 1)           /* 1.0 for a motor car */ \
	X(double, m_car, 1)           /* static mass of the car */ \
	X(double, inv_m_eff, 1)       /* 1/(mass + rotary mass) */ \
	X(double, aero, 1)            /* C of C*v^2 on this car */ \
	X(double, half_len, 1) \
	X(double, h_coupler_b, 1)     /* coupler height above the body's CoG */ \
	X(double, mb, 1) \
	X(double, inv_mb, 1) \
	X(double, inv_ib, 1) \
	X(double, half_spacing, 1) \
	X(double, half_wheelbase, 1) \
	X(double, h_sec_b, 1)         /* traction rod above the body's CoG */ \
	X(double, h_sec_f, 1)         /* traction rod above the frame's CoG */ \
	X(double, h_prim_f, 1)        /* axle above the frame's CoG */ \
	X(double, ps, 1)              /* secondary vertical preload, k, c */ \
	X(double, ksz, 1) \
	X(double, csz, 1) \
	X(double, ksx, 1)             /* secondary longitudinal k, c */ \
	X(double, csx, 1) \
	X(double, pp, 1)              /* primary vertical preload, k, c */ \
	X(double, kpz, 1) \
	X(double, cpz, 1) \
	X(double, kpx, 1)             /* primary longitudinal k, c */ \
	X(double, cpx, 1) \
	X(double, mf, 1)              /* frame mass */ \
	X(double, f_inv_m, 2)         /* per frame: 1/m_f, 1/I_f */ \
	X(double, f_inv_i, 2) \
	X(double, mw, 4)              /* per wheelset: m, 1/m, 1/J, r */ \
	X(double, inv_mw, 4) \
	X(double, inv_jw, 4) \
	X(double, r, 4) \
	X(double, delta0, 4)          /* static Hertz compression, its sqrt */ \
	X(double, sqrt_delta0, 4) \
	X(double, w_weight, 4)        /* m_w*g */ \
	X(double, w_r_inv_j, 4)       /* r/J */ \
	X(double, brake_share, 1)     /* m_eff over its train's sum of m_eff */ \
	X(double, eq_defl, 1)         /* train_equilibrium scratch: coupler deflections */ \
	X(double, eq_xb, 1)           /* train_equilibrium scratch: body positions */ \
	X(double, eq_acc, 1)          /* train_equilibrium scratch: car accelerations */
#define TRAIN_SCRATCH_ARRAYS(X) \
	X(double, s_tb_car, 1)        /* rhs scratch: applied T/B per car */ \
	X(double, s_nrm, 4)          /* stage-solve scratch: normal force, */ \
	X(double, s_sq, 4)           /* sqrt of the compression, */ \
	X(double, s_d0, 4)           /* the normal block's A, */ \
	X(double, s_u, 4)            /* Newton's iterate, */ \
	X(double, s_du, 4)           /* its correction, */ \
	X(double, s_dr, 4)           /* the inverse or the derivative of the residual, */ \
	X(double, s_large, 4)        /* non-zero: the creep law off its rolling form */ \
	X(size_t, s_row, 1)           /* rhs scratch: 1 + track row of a car in one section, or 0 */ \
	X(double, s_gbx, 1)           /* rhs scratch: weight*sin, weight*cos of the slope */ \
	X(double, s_gbz, 1)           /* per body, frame, wheelset (kept while the car */ \
	X(double, s_gfx, 2)           /* stays in one section), and m*g*r_c of the car */ \
	X(double, s_gfz, 2) \
	X(double, s_gwx, 4) \
	X(double, s_gwz, 4) \
	X(double, s_gcw, 1) \
	X(double, s_gstale, 1)        /* rhs scratch: non-zero: the car left its kept section */ \
	X(double, s_cn, 4)            /* rhs scratch: contact normal force, creep force, */ \
	X(double, s_cf, 4)            /* non-zero: the creep law off its rolling form */ \
	X(double, s_cl, 4) \
	X(double, s_tq, 4)            /* rhs scratch: a quarter of the car's T/B force */ \
	X(double, s_fcpl, 2)          /* rhs scratch: coupler c's force at c + 1 (n + 1 used) */

struct train {
	int model;
	int n;                      /* cars */
	int ntrains;                /* 1 or 2 */
	int split;                  /* first car of train 2 (n when one train) */
	int end_coupler;            /* split - 1, or -1 */
	int threads;                /* the 2D right-hand side and stage solve split over
	                               this many OpenMP threads (1: none; the bits do not
	                               depend on it) */
	struct train *team;         /* threads > 1: each thread's view (team.c: team_view) */
	char *team_blk;             /* and its scratch arrays, team_blk_per bytes a thread */
	size_t team_blk_per;
	enum train_coupler_mode end_mode;
	double u_N[2];              /* T/B command of each train (input) */
	int nmotor[2];
	double inv_nmotor[2];
	double mass_kg[2];          /* each train's mass */
	size_t dim;

	/* state offsets */
	size_t o_bx, o_bz, o_bth, o_fx, o_fz, o_fth, o_wx, o_wz;
	size_t o_v;                 /* start of the velocities (2D: 17n) */
	size_t o_om;                /* wheelset spin (2D) */
	size_t o_fa;
	size_t o_fb;                /* friction brake states (brakes_on), else dim */
	int brakes_on;              /* train_enable_brakes called */
	double fb_u_N[2];           /* friction brake target of each train (input) */
	struct brakes_params bp;

	/* the per-car arrays (TRAIN_ARRAYS below), allocated by train_init */
#define TRAIN_ARRAY_FIELD(type, name, per_car) type *name;
	TRAIN_ARRAYS(TRAIN_ARRAY_FIELD)
#undef TRAIN_ARRAY_FIELD

	struct wheelrail_coef wr;
	struct draftgear_coef dg;
	struct resistance_params res;
	struct traction_params tb[PARAMS_NTYPES];
	struct vehicle_statics statics[PARAMS_NTYPES];
	double g, tau;
	const struct track *track;
	const struct irregularity *irr;
};

/*
 * Builds the system for consist C (all cars; SPLIT = index of the first
 * car of the second train, or C->n for one train).  TRACK and IRR must
 * outlive the train.  Returns 0, or -1 with a message.
 */
int train_init(struct train *tr, int model, const struct model_params *p,
    const struct consist *c, int split, const struct track *track,
    const struct irregularity *irr, char *err, size_t errlen);
void train_free(struct train *tr);

/*
 * Adds the friction brake states fb[2] to the layout (dim grows by 2),
 * with the brake parameters of P.  Call after train_init, before the
 * state is allocated.
 */
void train_enable_brakes(struct train *tr, const struct model_params *p);

/*
 * The lag entries of DYDT at Y: each train's T/B lag (Eq 1) and, with
 * brakes, its friction brake's build-up, from the inputs held now.
 */
void train_lag_rates(const struct train *tr, const double *y, double *dydt);

/* The applied friction brake force of train K (N, >= 0; 0 without brakes). */
double train_friction_N(const struct train *tr, const double *y, int k);

/* The right-hand side; CTX is a struct train.  Returns 0. */
int train_rhs(double t, const double *y, double *dydt, void *ctx);

/*
 * The additive split f = fE + fI of the ARK integrators (ode.h): fI is the
 * stiff part local to each wheelset (2D; none in the lumped model): its
 * Hertz normal force on v_zw, its creep force on v_xw and omega, and
 * z_w' = v_zw; fE is all the rest.  train_rhs_imex gives fE in FE and, with
 * FI non-NULL, fI in the ranges of train_imex_ranges; train_solve_stiff
 * solves the stage equation wheelset by wheelset (the contract of
 * ode_imex_system.solve; 1 + W when Newton's method fails at wheelset W,
 * a diverged state).
 */
int train_rhs_imex(double t, const double *y, double *fe, double *fi, void *ctx);
int train_solve_stiff(double t, double a, double *y, const double *guess,
    const double *guess_fi, double *fi, void *ctx);
void train_imex_ranges(const struct train *tr, int *nranges, size_t lo[2], size_t len[2]);

/*
 * The 2D model's step on several threads (ode_imex_system's team
 * functions): the cars split into NTH contiguous parts, thread TH owns
 * its part's entries (every thread carries the lag states, thread 0
 * writes them); each thread evaluates and solves its own cars with its
 * own copy of the scratch arrays, the couplers between two parts in
 * both, and train_team_exchange copies into its stage the neighbouring
 * parts' end bodies.  train_set_threads sets the number of threads (and
 * allocates those copies); 0, or -1 when out of memory.
 */
int train_set_threads(struct train *tr, int threads);
void train_team_exchange(double *yi, const double *const *yall, int th, int nth, void *ctx);
int train_team_begin(int th, int nth, size_t *lo, size_t *len, int max, void *ctx);
int train_rhs_team(double t, const double *y, double *fe, double *fi, int th, int nth, void *ctx);
int train_solve_team(double t, double a, double *y, const double *guess_fi, double *fi, int th,
    int nth, void *ctx);

/*
 * The initial state: every car at speed V_MPS, car 1's front coupler face
 * at X_FRONT_M, the end coupler (two trains) at face distance GAP_M when
 * in compression-only mode, each train's lag state at FA_N[train].
 * Vertically the exact static equilibrium; longitudinally the
 * quasi-static force chain of each independently moving part at its
 * common acceleration (coupler and suspension deflections, creepages).
 * The pitch moments of the longitudinal forces are not balanced (angles
 * of order 1e-5 rad settle within the first second).
 * Returns 0, or -1 with a message (e.g. compression-only with GAP_M <= 0).
 */
int train_equilibrium(struct train *tr, double *y, double v_mps, double x_front_m,
    double gap_m, const double fa_N[2], char *err, size_t errlen);

/*
 * The force each train needs to hold speed V_MPS with its cars laid out
 * from X_FRONT_M at nominal spacing (resistance + gradient), in OUT_N[2].
 */
void train_hold_force(const struct train *tr, double v_mps, double x_front_m,
    double gap_m, double out_N[2]);

/* Observations of a state Y (and its derivative DYDT where named). */
double train_car_x(const struct train *tr, const double *y, int car);
double train_car_v(const struct train *tr, const double *y, int car);
double train_car_acc(const struct train *tr, const double *dydt, int car);
double train_front_face_m(const struct train *tr, const double *y, int car);
double train_rear_face_m(const struct train *tr, const double *y, int car);
double train_coupler_deflection(const struct train *tr, const double *y, int c);
double train_coupler_force(const struct train *tr, const double *y, int c);
/* Applied T/B force of car CAR (0 for a trailer), after saturation. */
double train_car_tb(const struct train *tr, const double *y, int car);
/* Sum of the cars' applied T/B forces of train K. */
double train_applied_tb(const struct train *tr, const double *y, int k);
/* Normal force of wheelset W (2D; 0 in lumped mode). */
double train_wheelset_normal(const struct train *tr, const double *y, int w);
/*
 * The largest slide of the wheelsets, (v - omega*r)/max(v, 0.5 m/s) with v
 * the wheelset's speed, the creep law's creepage with its sign turned
 * (positive: the wheel turns slower than it rolls, as when braking; 1: a
 * locked wheel); NAN in the lumped model (no wheels).
 */
double train_wheel_slide(const struct train *tr, const double *y);

/*
 * Plausibility of a state after a step: finite, bounded displacements,
 * angles, creepages and coupler deflections, cars on the track.  Returns 0,
 * or -1 with "car N: quantity: value" in ERR.
 */
int train_check(const struct train *tr, const double *y, char *err, size_t errlen);

#endif
