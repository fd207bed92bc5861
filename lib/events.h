/*
 * events: a scenario's safety events, parsed from option text and
 * validated against the run (doc/controller.md section 17,
 * "Braking and radio loss").
 *
 *   --leader-brake T[:service[:F]|:emergency]
 *       the leader brakes at T s to standstill; emergency by default, a
 *       service brake at the fraction F in (0, 1] of the service rate
 *       (1 when omitted).  One event a run: a second is refused.
 *   --radio-loss T1:T2
 *       the leader's messages sent in [T1, T2) are lost; repeatable, at
 *       most COMMS_LOSS_MAX windows, overlapping ones act as their union.
 *   --reaction-time S
 *       the follower's reaction to a brake message (default 0.4 s,
 *       d0calc's tr), in [0, 10] s.
 *   --radio-timeout S
 *       the message age beyond which the follower falls back (default
 *       0.2 s), in (0, 60] s.  The default lies between two bounds.
 *       Below: a healthy link's freshest message is never older than the
 *       delay bound plus one send period, 0.045 + 8*0.010 + 0.010 =
 *       0.135 s (comms.h, events_age_floor_s), so no healthy link trips
 *       it.  Above: a loss that starts as the leader brakes is known
 *       "timeout" after it, and the follower brakes its reaction time
 *       later; in the safe-braking model's worst case (full traction
 *       until then) the closing speed gained is (at + ab) * (timeout +
 *       tr) = 2.2 * 0.6 = 1.32 m/s (4.75 km/h), below the coupler's
 *       5 km/h (a timeout above 0.231 s would exceed it), for a
 *       fallback as hard as the leader's brake; the service fallback
 *       (dcsafety.h) is not (doc/controller.md section 17).
 *   --worst-case
 *       the follower at full traction until its own brake starts (the
 *       safe-braking model's case); the caller sets worst_case = 1.
 *
 * Each parse function takes the option's text as typed and returns 0, or
 * -1 with "--name: reason: 'text'" in ERR for the command to print (exit
 * 2).  events_check validates the whole against the run's duration.
 * Numbers are read by numparse.h (whole string, finite, C locale).  This
 * module never prints and never exits.
 */
#ifndef EVENTS_H
#define EVENTS_H

#include <stddef.h>

#include "brakes.h"
#include "comms.h"

#define EVENTS_REACTION_DEFAULT_S 0.4
#define EVENTS_TIMEOUT_DEFAULT_S 0.2
/* The option text kept for messages (longer text is cut). */
#define EVENTS_ARG_MAX 64

struct events {
	int have_leader_brake;
	double leader_brake_t_s;
	struct brakes_demand leader_brake;
	char leader_brake_arg[EVENTS_ARG_MAX];
	int n_loss;
	struct comms_window loss[COMMS_LOSS_MAX];
	char loss_arg[COMMS_LOSS_MAX][EVENTS_ARG_MAX];
	double reaction_time_s;
	double radio_timeout_s;
	int worst_case;
};

/* No brake event, no loss, the default reaction time and timeout. */
void events_default(struct events *e);

int events_parse_leader_brake(struct events *e, const char *arg, char *err,
    size_t errlen);
int events_parse_radio_loss(struct events *e, const char *arg, char *err,
    size_t errlen);
int events_parse_reaction_time(struct events *e, const char *arg, char *err,
    size_t errlen);
int events_parse_radio_timeout(struct events *e, const char *arg, char *err,
    size_t errlen);

/*
 * Checks E against a run of DURATION_S s: the brake instant and each
 * window's start in [0, duration), each window's end at most the
 * duration (a window may last to the end of the run).  Returns 0, or -1
 * with "--name: reason: 'text'" in ERR.
 */
int events_check(const struct events *e, double duration_s, char *err,
    size_t errlen);

/* Copies E's loss windows into the link's parameters P. */
void events_to_comms(const struct events *e, struct comms_params *p);

/*
 * The oldest a healthy link's freshest message gets under P: the delay
 * bound plus one send period (s).  A timeout at or below it makes the
 * follower fall back on a healthy link.
 */
double events_age_floor_s(const struct comms_params *p);

#endif
