/*
 * metrics: one-pass, constant-memory summaries of the suite's streams
 * (INTERFACES.md, metrics; MODEL.md sections 8-9).  The command reads the
 * rows and feeds them in; this module never prints and never exits.
 */
#ifndef METRICS_H
#define METRICS_H

#include "jerk.h"

#define METRICS_WINDOW_S 10.0   /* the "_10s" window after an event */

/* A gapref stream: absolute maxima of the reference's derivatives. */
struct metrics_gapref {
	long rows;
	double max_rate_mps;
	double max_acc_mps2;
	double max_jerk_mps3;
};

void metrics_gapref_init(struct metrics_gapref *m);
void metrics_gapref_add(struct metrics_gapref *m, double rate_mps,
    double acc_mps2, double jerk_mps3);

/*
 * A trainsim stream.  Events (MODEL.md section 8):
 *   coupling time: the first row with coupled = 1 after a row with 0;
 *   release time: the first row with coupled = 0 after a row with 1;
 *   decoupling time: after that, the first row with gap > 0 (the time in
 *   between is how long the faces stayed pressed together);
 *   impacts: after the decoupling time, each new run of rows with
 *   gap <= 0 (a contact), and the largest |end coupler force| on them.
 * Acceleration and jerk are those of the follower's first vehicle, the
 * jerk from jerk_step(); "_10s" values are maxima over rows with
 * t_event <= t <= t_event + 10 s of either event.  Forces as magnitudes.
 */
struct metrics_trainsim {
	struct jerk_filter jerk;
	long rows;
	int prev_coupled;
	int released;            /* coupled went 1 -> 0 */
	double release_time_s;
	int has_coupling, has_decoupling, has_window;
	double coupling_time_s;
	double decoupling_time_s;
	double window_end_s;
	double max_force_N;
	double max_acc_mps2, max_jerk_mps3;
	double max_acc_10s_mps2, max_jerk_10s_mps3;
	int in_contact;
	int jerk_nonfinite;      /* the filter overflowed (huge a, tiny dt) */
	long impacts;
	double max_impact_force_N;
};

/* JERK_CUTOFF_HZ: see jerk.h. */
void metrics_trainsim_init(struct metrics_trainsim *m, double jerk_cutoff_hz);

/* One row; COUPLED is 0 or 1, T_S increases (the caller checks both). */
void metrics_trainsim_add(struct metrics_trainsim *m, double t_s,
    double gap_m, int coupled, double end_coupler_force_N,
    double f1_acc_mps2);

#endif
