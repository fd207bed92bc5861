/*
 * metrics: one-pass, constant-memory summaries of the suite's streams
 * (dyncouple(7); doc/model.md sections 8-9).  The command reads the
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
 * A trainsim stream.  Events (doc/model.md section 8):
 *   coupling time: the first row with coupled = 1 after a row with 0;
 *   contact speed: the closing speed -gap_rate at that row (the true
 *   relative speed of the two joint cars), in km/h;
 *   release time: the first row with coupled = 0 after a row with 1;
 *   decoupling time: after that, the first row with gap > 0 (the time in
 *   between is how long the faces stayed pressed together);
 *   contacts: after the decoupling time, each new run of rows with
 *   gap <= 0, and the largest |end coupler force| on them.  A contact is
 *   a release contact while the release lasts: until the faces have
 *   first been apart by the separation distance, and at most for the
 *   release window after the decoupling time (the draft gears' rebound);
 *   every later contact is an impact (the follower running into the
 *   leader again).  A separation or a window of 0 makes every contact
 *   an impact.
 * Acceleration and jerk are those of the follower's first vehicle, the
 * jerk from jerk_step(), the comfort jerk from jerk_comfort_step(); "_10s"
 * values (acceleration, jerk, comfort jerk, end coupler force) are maxima
 * over rows with t_event <= t <= t_event + 10 s of either event.  Forces
 * as magnitudes.
 *
 * The smallest gap: in a coupling, or a run without events, over the
 * rows before the first coupled one; in a decoupling (a release and no
 * coupling), over the rows from the decoupling time on.
 *
 * The planned end (a t_end_s column, trainsim's last planned row): the
 * stream is complete when its last row is within half an output period
 * (the last two rows' spacing) of it.
 *
 * The process (metrics(1)): a coupling from the start of the
 * reference's transition (the first row with transition = 1) to the
 * coupling time; a decoupling from the release (the decoupling command
 * taking effect) to the end of the reference (the last row with
 * transition = 1, seen once a row with 0 follows it).  Its time, and its
 * length: the distance the leader travels meanwhile, the trapezoidal
 * integral of leader_v_mps over the rows.  The leader, because it runs at
 * the cruising speed under its own ATO whatever the process does, so the
 * length is the cruising speed times the time, the same measure for both
 * processes; the follower travels the gap's change less (d0 more while
 * coupling).
 */
/*
 * Safety events (the stream's leader_brake, follower_brake and radio_loss
 * columns, which trainsim writes in a run with a brake or a radio loss;
 * doc/controller.md section 17):
 *   the event instant: the first row with leader_brake > 0 or
 *   radio_loss = 1; the brake instants: each train's first row with its
 *   brake > 0;
 *   an unplanned contact: the first row at or after the event instant
 *   where the faces touch (gap <= 0, or coupled = 1) after a row at or
 *   after it where they were apart (gap > 0 and coupled = 0), whatever
 *   the reference planned; its speed, as the contact speed's, the
 *   closing speed -gap_rate on the last row apart, km/h (a pair already
 *   latched or touching at the event has none until the faces part);
 *   the largest |end coupler force| over the rows from the event on, and
 *   of every coupler's (the couplerN_force_N columns of --full);
 *   the stops: each train's from the leader's brake instant, or in a run
 *   without a leader brake the follower's from the event instant (the
 *   loss that sets its fallback off), to the first row with the train's speed (leader_v_mps,
 *   follower_v_mps) at most METRICS_STOP_MPS, the time between and the
 *   trapezoidal integral of the speed over the rows;
 *   the largest wheel slide: the largest wheel_slide over the rows.
 */
#define METRICS_STOP_MPS        0.01  /* a train at most this fast has stopped */
#define METRICS_COUPLER_KMH     5.0   /* the automatic coupler's impact speed */

/* One train's stop after an event (above). */
struct metrics_stop {
	int started, stopped;
	double t0_s, t_s;       /* the start's row, the stop's */
	double dist_m;          /* travelled from the start's row */
	double prev_t_s, prev_v_mps;
};

#define METRICS_SEPARATION_M      0.001 /* faces apart: the release is over */
#define METRICS_RELEASE_WINDOW_S  0.5   /* the rebound lasts at most this */

struct metrics_options {
	double jerk_cutoff_hz;   /* > 0; JERK_CUTOFF_HZ: see jerk.h */
	double comfort_hz;       /* > 0; JERK_COMFORT_HZ: see jerk.h */
	double separation_m;     /* >= 0 */
	double release_window_s; /* >= 0 */
};

/* The defaults above. */
void metrics_options_default(struct metrics_options *o);

/* One row of a trainsim stream. */
struct metrics_row {
	double t_s;
	double gap_m;
	int coupled;             /* 0 or 1 */
	double end_coupler_force_N;
	double f1_acc_mps2;
	double gap_rate_mps;     /* NAN when the stream has no such column */
	double leader_v_mps;     /* NAN when the stream has no such column */
	int transition;          /* 0 or 1; -1 when the stream does not say */
	double t_end_s;          /* NAN when the stream has no such column */
	double follower_v_mps;   /* NAN when the stream has no such column */
	int leader_brake;        /* 0, 1, 2; -1 when the stream has no such column */
	int follower_brake;      /* the same */
	int radio_loss;          /* 0 or 1; -1 when the stream has no such column */
	double wheel_slide;      /* NAN when the stream has none (or lumped) */
	double coupler_force_N;  /* the largest |couplerN_force_N|; NAN: none */
};

struct metrics_trainsim {
	struct metrics_options opt;
	struct jerk_filter jerk;
	struct jerk_comfort comfort;
	long rows;
	int prev_coupled;
	int released;            /* coupled went 1 -> 0 */
	double release_time_s;
	int has_coupling, has_decoupling, has_window;
	double coupling_time_s;
	int has_contact_speed;
	double contact_speed_kmh;
	double decoupling_time_s;
	double window_end_s;
	double max_force_N;
	double max_acc_mps2, max_jerk_mps3;
	double max_acc_10s_mps2, max_jerk_10s_mps3, max_force_10s_N;
	double max_comfort_jerk_mps3, max_comfort_jerk_10s_mps3;
	int has_min_gap_coupling, has_min_gap_decoupling;
	double min_gap_coupling_m;   /* before the first coupled row */
	double min_gap_decoupling_m; /* from the decoupling time on */
	double last_t_s;         /* the last row's time */
	double prev_t_s;         /* the row's before it */
	double t_end_s;          /* the last row's planned end, or NAN */
	double max_force_t_s, max_acc_t_s, max_jerk_t_s; /* first time of each */
	int in_contact;
	int contact_in_release;  /* the current contact began in the release */
	int in_release;          /* after the decoupling time, the release lasts */
	double release_gap_m;    /* the gap on the decoupling row (> 0), which the
	                          * separation is counted from */
	double prev_gap_m, prev_gap_rate_mps;   /* the previous row's */
	int jerk_nonfinite;      /* the filter overflowed (huge a, tiny dt) */
	long release_contacts;
	double max_release_contact_force_N;
	long impacts;
	double max_impact_force_N;
	/* The process: the leader's distance from the first row (NAN once a
	 * row has no speed), and its value at the events. */
	double dist_m, prev_v_mps, prev_dist_m;
	int prev_transition;
	int has_transition_start, has_reference_end;
	double transition_start_s, reference_end_s;
	double dist_transition_start_m, dist_reference_end_m;
	double dist_coupling_m, dist_release_m;
	/* Safety events (above). */
	int has_event, has_leader_brake, has_follower_brake;
	double event_t_s, leader_brake_t_s, follower_brake_t_s;
	int apart_since_event;   /* a row apart at or after the event */
	int has_unplanned, has_unplanned_speed;
	double unplanned_t_s, unplanned_speed_kmh;
	double max_force_event_N;
	struct metrics_stop leader_stop;
	struct metrics_stop follower_stop_brake;  /* from the leader's brake */
	struct metrics_stop follower_stop_event;  /* from the event instant */
	int has_slide;
	double max_slide;
	int has_coupler_event;
	double max_coupler_force_event_N;
};

void metrics_trainsim_init(struct metrics_trainsim *m,
    const struct metrics_options *o);

/* One row; R->coupled is 0 or 1, R->t_s increases (the caller checks both). */
void metrics_trainsim_add(struct metrics_trainsim *m,
    const struct metrics_row *r);

/*
 * The run maxima (over all rows) that are first reached within the last
 * METRICS_END_S of the run, as bits: a maximum there says more about
 * where the run stopped than about the event (a force still growing when
 * the run ends peaks on or just before its last sample).  A maximum of 0
 * never counts.
 */
#define METRICS_END_S 1.0
enum {
	METRICS_END_FORCE = 1,   /* max_end_coupler_force_N */
	METRICS_END_ACC = 2,     /* max_acc_mps2 */
	METRICS_END_JERK = 4     /* max_jerk_mps3 */
};
int metrics_trainsim_max_at_end(const struct metrics_trainsim *m);

/* 1 when the run ends less than 10 s after the event ("_10s" cut short). */
int metrics_trainsim_window_cut(const struct metrics_trainsim *m);

/*
 * The process's time and length (above).  Returns a bit mask: 1 when
 * *TIME_S has a value, 2 when *LENGTH_M has one (not without a leader
 * speed in every row); 0 without a coupling after the transition's start
 * or a release before the reference's end, or without a transition column.
 */
int metrics_trainsim_process(const struct metrics_trainsim *m,
    double *time_s, double *length_m);

/* The smallest gap (above) in *GAP_M: returns 1, or 0 when it has none. */
int metrics_trainsim_min_gap(const struct metrics_trainsim *m,
    double *gap_m);

/*
 * A train's stop after the event (above): 1 with its time and distance in
 * *TIME_S and *DIST_M, 0 without one (no event, no start, not stopped).
 * LEADER: 1 the leader, 0 the follower.
 */
int metrics_trainsim_stop(const struct metrics_trainsim *m, int leader,
    double *time_s, double *dist_m);

/*
 * 1 when the stream has a planned end and its last row falls short of
 * it by more than half an output period (above), else 0.
 */
int metrics_trainsim_cut_short(const struct metrics_trainsim *m);

#endif
