/*
 * dcsafety: what the two trains do when the leader brakes and when the
 * radio drops out (doc/controller.md section 17), on top of the
 * scenario (dcsim.h) and the friction brakes of the train model
 * (train.h's train_enable_brakes, brakes.h).
 *
 * Leader.  From the brake event's instant T on, its ATO's command is
 * replaced by the brake: emergency, friction alone and traction cut
 * (command 0); service at a fraction, the dynamic brake first up to the
 * motor cars' envelope (a negative T/B command), the friction brake for
 * the rest.  The brake stays on to standstill and after (a stop).
 *
 * Follower, apart (not latched).
 *  - A brake message: the first delivered message whose brake level is
 *    not none is known at the control instant it arrives; the follower
 *    applies the same level its reaction time later.
 *  - A stale link: once the freshest message is older than the radio
 *    timeout, the fallback: the emergency brake (brakes.fallback_level
 *    2, the default: d0's case) or the full service brake (1; the level of
 *    --leader-brake T:service) its reaction time after the timeout
 *    expired.  The age counts from the run's start for the message sent
 *    before the run (the trains were in radio contact up to then), so a
 *    loss window from t = 0 trips the fallback a timeout after 0, as any
 *    loss.
 *  - The resume (dcsafety_resume): when, the fallback on and no brake
 *    message known, a fresh message (no older than the timeout) without
 *    a brake level arrives, the fallback's brake is released (the
 *    friction target back to 0, the brake's lag does the rest) and the
 *    controller takes the command back; the scenario re-times its
 *    reference to the gap the follower has (dcsim.h).  A later loss
 *    trips the fallback again (a new episode).  A fallback whose brake
 *    was not yet due when messages returned is cancelled.
 *  - A brake message's brake (the leader braking) stays on to standstill
 *    and after, the stronger of it and a fallback's: it is never
 *    released (a new coupling needs a new plan).  While a brake owns
 *    the command the controller's output is not used; the controller is
 *    kept current with the applied command by dcctl_track, which adapts
 *    nothing (the friction brake is no part of its plant model: the
 *    resistance estimate is frozen).
 *  - With worst_case, from the leader's brake instant until its own brake
 *    starts the follower commands its maximum traction (the safe-braking
 *    model's case); otherwise its controller runs on until then.
 * Follower, latched: the coupled train brakes as one, both trains' brakes
 * at the leader's instant (the train line, not the radio); a stale link
 * changes nothing.
 *
 * Stale data.  The message's extrapolation (Eq 8) is capped at the
 * timeout and the leader's extrapolated speed floored at 0
 * (dcsafety_extrapolate), so that an old message never drives the
 * controller beyond what a fresh one would.
 *
 * Inactive (dcsafety_init not called, the struct zeroed) every function
 * leaves the scenario as it was.  Never prints, never exits.
 */
#ifndef DCSAFETY_H
#define DCSAFETY_H

#include <stddef.h>

#include "brakes.h"
#include "comms.h"
#include "events.h"

struct model_params;
struct sim;

struct dcsafety {
	int active;
	struct events ev;
	struct brakes_params bp;
	struct sim *sim;                /* its train's friction targets are set */
	double m_eff_kg[2];             /* each train's sum of effective masses */
	double max_traction_N;          /* the follower's nmotor * traction_fmax_N */
	int leader_braking;
	struct brakes_demand follower;  /* the follower's brake once due */
	double t_known_s;               /* brake message received (NAN: not yet) */
	double t_fallback_s;            /* the first timeout expired (NAN: never) */
	double t_apply_s;               /* the follower's brake starts (NAN) */
	double t_follower_brake_s;      /* its first braking control instant (NAN) */
	int fallback;                   /* a fallback episode is on */
	int n_fallback, n_resume;       /* episodes tripped, released */
	double t_resume_s;              /* the last release (NAN: none) */
};

/* Activates S for events E, the model's brake parameters P and SIM
 * (built with cfg.brakes = 1, two trains).  0, or -1 with a reason. */
int dcsafety_init(struct dcsafety *s, const struct events *e,
    const struct model_params *p, struct sim *sim, char *err, size_t errlen);

/* The leader's command at T_S given the ATO's ATO_N; sets its friction
 * target. */
double dcsafety_leader(struct dcsafety *s, double t_s, double ato_N);

/* Stamps the leader's brake state into MSG (sent at msg->t_sent_s). */
void dcsafety_stamp(const struct dcsafety *s, struct comms_msg *msg);

/* Eq 8 on C's freshest message at T_S, capped at the timeout when
 * active (comms_extrapolate's outputs). */
void dcsafety_extrapolate(const struct dcsafety *s, const struct comms *c,
    double t_s, int extrapolate_speed, double *x_m, double *v_mps, double *a_mps2);

/*
 * The follower at T_S (a control instant) with C's messages, LATCHED 1
 * while the end couplers are latched, its speed V_MPS: 1 when the safety
 * logic owns the follower's command (in *CMD_N; its friction target
 * set), 0 when the controller (or the latched copy) does.
 */
int dcsafety_follower(struct dcsafety *s, const struct comms *c, double t_s,
    int latched, double v_mps, double *cmd_N);

/*
 * The resume at T_S (a control instant, before dcsafety_follower): 1 when
 * the fallback's brake, on, is released now (a fresh message without a
 * brake level, no brake message known, LATCHED 0): the friction target
 * back to 0, the follower's brake no longer due; the caller hands the
 * command back to the controller (a bumpless take-over) and re-times
 * the reference.  A fallback whose brake was not yet due is cancelled
 * (0: the controller has been in charge all along).
 */
int dcsafety_resume(struct dcsafety *s, const struct comms *c, double t_s,
    int latched);

/*
 * For the output (simtable.h's event columns).  dcsafety_has_event: 1
 * when S is active with a leader brake or a loss window (the columns
 * exist only then).  dcsafety_levels: the brake levels demanded at T_S,
 * the leader's from its event's instant on, the follower's from the
 * instant its brake is due (its reaction time after the message or the
 * timeout; LATCHED 1 while the end couplers are latched: the leader's
 * level from its instant, the train line).  dcsafety_lost_at: 1 when a message sent at T_S is
 * lost.  dcsafety_abandoned: 1 while a brake holds the approach (the
 * leader braking, or the follower's brake due and not released), so
 * that a coupling that did not happen was given up on purpose.
 */
int dcsafety_has_event(const struct dcsafety *s);
void dcsafety_levels(const struct dcsafety *s, double t_s, int latched,
    int *leader, int *follower);
int dcsafety_lost_at(const struct dcsafety *s, double t_s);
int dcsafety_abandoned(const struct dcsafety *s);

#endif
