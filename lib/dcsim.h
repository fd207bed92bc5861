/*
 * dcsim: the Dynamic Coupling scenario on top of the sim loop (sim.h):
 * the gap reference (dcref.h), the leader-to-follower
 * radio (comms.h), the gap measurement (sensors.h), the follower's
 * controller (dcctl.h) and the end coupler's state machine (coupling.h),
 * joined through the sim's two hooks.  doc/model.md sections 6-8.
 *
 * At t = 0 and every control period after it (dcsim_follower_command;
 * at t = 0 the controller takes over from the preset force, so the first
 * measurement and the estimate's start are the run's first row):
 *  1. the leader sends its state (rear coupler face position; the
 *     train's speed and acceleration, mass-averaged over its cars; T/B
 *     command) stamped with the time;
 *  2. the follower takes the freshest message that has arrived and
 *     brings it to the present with Eq 8;
 *  3. the measured gap = leader's position so estimated - own front face
 *     position + the localisation error (GNSS/IMU above 1 m, the
 *     inter-train sensor below);
 *     the follower's own speed and acceleration are likewise its
 *     train's mass averages (the controller's plant is the whole train:
 *     the end cars' surge vibration is no part of it);
 *  4. while the end couplers are latched the follower applies the
 *     leader's command (copied from the latest message); otherwise the
 *     controller tracks reference(t) + rg.
 * With safety events (dcsafety.h: a leader brake, radio loss) the
 * leader's message carries its brake state, Eq 8's age is capped at the
 * radio timeout, and a brake or the fallback takes the follower's
 * command before step 4 (dcsim_leader_command, a sim hook, brakes the
 * leader).  When the fallback is released (dcsafety_resume) the
 * controller takes over again from the applied force and the reference
 * is re-timed: read at t - s from then on, the shift s chosen so that
 * reference + rg at the resume instant is the measured gap
 * (dcref_time_at_gap: a coupling steps back along its approach, a
 * decoupling's opening forward); a shifted time beyond the reference's
 * end holds its end.
 * After every integration step (dcsim_after_step) the coupling state
 * machine sees the true gap and the end coupler force; it latches at the
 * first gap <= 0 (coupling), releases at the command time (decoupling),
 * and sets the end coupler's mode for the next step.
 *
 * Never prints, never exits.
 */
#ifndef DCSIM_H
#define DCSIM_H

#include <stddef.h>

#include "comms.h"
#include "coupling.h"
#include "dcctl.h"
#include "dcsafety.h"
#include "dcref.h"
#include "sensors.h"

struct track;
struct sim;
struct sim_observation;

struct dcsim_params {
	enum coupling_process process;
	double rg_m;                    /* RG@CI (couple) or RG@DI (decouple) */
	double t_command_s;             /* decoupling command time */
	unsigned long long seed;
	int disturbances;               /* 0: no delay, no sensor error */
	/*
	 * Gain schedule after a decoupling release: the tracking law's
	 * triple pole (1/s) from the release on, so that the follower pulls
	 * clear within the end cars' vibration; 0 keeps the gains of ctl.
	 */
	double release_pole_per_s;
	/*
	 * ... until the designed reference (without rg) has opened this far
	 * (m); then the poles go back to ctl's over release_blend_s.  The
	 * fast loop follows the inter-train sensor's noise into the T/B
	 * command (+-5 kN); once the faces are out of each other's reach it
	 * is no longer needed.  <= 0: fast for the rest of the run.
	 */
	double release_span_m;
	double release_blend_s;
	/*
	 * Shaped opening at a decoupling release: the target starts at the
	 * gap estimate of the release instant and moves to reference + rg
	 * over release_shape_s along a smooth step whose rate, acceleration
	 * and jerk start and end at zero (dcsim.c), so that the first
	 * command continues the applied force.  0: the target is reference
	 * + rg at once (a command step of about tau*m*pole^3 per metre of
	 * rg).
	 */
	double release_shape_s;
	struct comms_params comms;
	struct sensors_params sensors;
	struct dcctl_params ctl;
};

struct dcsim {
	struct dcsim_params p;
	struct dcref *ref;
	struct comms comms;
	struct sensors sensors;
	struct dcctl ctl;
	struct coupling cpl;
	int ctl_started;                /* the controller has taken over */
	int restart_ctl;                /* take over at the next control call */
	/* the last control instant, for the output */
	double gap_meas_m;              /* NAN before the first */
	double gap_target_m;            /* reference + rg */
	double ref_now[4];
	double last_ctl_t_s;
	/* Gain schedule state: 0 nominal, 1 fast (after the release),
	 * 2 blending back since t_blend_s, 3 back to nominal. */
	int schedule;
	double t_blend_s;
	double nominal_k, nominal_c1, nominal_c0;
	/* Shaped opening: the target's offset e0 from reference + rg at the
	 * release t_shape_s, decaying to 0 over release_shape_s. */
	int shaping;
	double t_shape_s, shape_e0_m;
	double prev_t_s;                /* the last control call */
	int have_prev;
	const struct track *track;      /* for the grade (may be NULL) */
	double follower_half_length_m;  /* front face to the train's middle */
	/* The sim, as dcsim_after_step last saw it: the trains' mass-averaged
	 * speeds and accelerations are read from it (NULL before the first
	 * step: the observation's car values are used then). */
	const struct sim *sim;
	struct dcsafety safety;         /* inactive unless dcsafety_init'd */
	/* The reference's time shift: it is read at t - ref_shift_s (0 until
	 * a resume after the radio fallback re-times it, dcsim.c). */
	double ref_shift_s;
	/* After a resume, while the gap opens faster than the reference
	 * does (the follower slower than the leader): the shift follows it. */
	int recovering;
	int failed;                     /* the reference ran out */
	char err[256];
};

/* The article's reference offsets: RG@CI when coupling, RG@DI when decoupling. */
#define DCSIM_RG_COUPLE_M (-0.005)
#define DCSIM_RG_DECOUPLE_M 0.002

/* Defaults: couple, rg DCSIM_RG_COUPLE_M, command at 30 s, release pole 5 1/s until
 * the reference has opened 0.05 m, blended back over 2 s, seed 1,
 * disturbances on. */
void dcsim_params_default(struct dcsim_params *p);

/* Returns 0, or -1 with a message (bad parameters, allocation). */
int dcsim_init(struct dcsim *d, const struct dcsim_params *p, struct dcref *ref,
    char *err, size_t errlen);
void dcsim_free(struct dcsim *d);

/*
 * The sim hooks (CTX is a struct dcsim).  dcsim_after_step returns 0, or
 * DCSIM_FAILED when the scenario cannot go on (the radio queue full, the
 * run beyond the reference), the reason in d->err.
 */
#define DCSIM_FAILED 1
double dcsim_follower_command(void *ctx, const struct sim_observation *obs);
/* The leader's command (sim_hooks.leader_command): dcsafety_leader. */
double dcsim_leader_command(void *ctx, double t_s, double ato_command_N);
int dcsim_after_step(void *ctx, struct sim *s, const struct sim_observation *obs);

/* 1 while the end couplers are latched. */
int dcsim_coupled(const struct dcsim *d);

/*
 * The track under the follower (for the grade its controller's
 * feedforward takes, NULL: level) and the distance from its front face to
 * its middle, where that grade is read.  Call before the run.
 */
void dcsim_set_track(struct dcsim *d, const struct track *track,
    double follower_half_length_m);

/* What an output sample shows of the scenario at its time. */
struct dcsim_view {
	double gap_ref_m;       /* the designed reference; NAN outside it */
	double gap_target_m;    /* reference + rg, what is tracked; NAN outside */
	double gap_meas_m;      /* at the last control instant (t = 0 is the first,
				 * and sim_run samples after an instant's update);
				 * NAN before the first */
	double gap_est_m;       /* the controller's filtered gap; NAN until it runs */
	double transition;      /* 1 within the reference's transition, 0 outside;
				 * NAN when the reference does not say */
	int coupled;            /* 1 while the end couplers are latched */
};

/* The view at T_S (moves the reference's lookup cursor, nothing else). */
void dcsim_view(struct dcsim *d, double t_s, struct dcsim_view *v);

/* What the user must be told after the run. */
struct dcsim_outcome {
	enum coupling_process process;
	long saturated_steps;   /* control steps the T/B envelope clipped */
	double saturated_s;     /* time spent clipped */
	double max_excess_N;    /* largest clipped amount */
	int coupled;            /* the end couplers are latched at the end */
	int separated;          /* the faces parted after a release */
};

void dcsim_outcome(const struct dcsim *d, struct dcsim_outcome *o);

#endif
