/*
 * dcref: the gap reference trainsim follows, read whole from a gapref
 * stream (doc/model.md section 3, dyncouple(7)), and its value between
 * samples.  A few MB hold hours of reference.
 *
 * Never prints, never exits.
 */
#ifndef DCREF_H
#define DCREF_H

#include <stddef.h>

struct csvin;

struct dcref {
	double *t_s, *gap_m, *rate_mps, *acc_mps2, *jerk_mps3;
	long n;
	long cursor;            /* interval of the last lookup */
	/* The cruising speed the reference was designed for (its speed_kmh
	 * column), NAN when it has none; as written in the file, and where. */
	double speed_kmh;
	char speed_text[64];
	long speed_line;
	/* Its transition column, when it has one (has_transition): the first
	 * and the last sample with transition = 1, NAN when none has. */
	int has_transition;
	double transition_begin_s, transition_end_s;
};

/*
 * Reads a gapref stream (columns t_s, gap_m, gap_rate_mps, gap_acc_mps2,
 * gap_jerk_mps3, and speed_kmh and transition when there; others ignored)
 * from IN, whose header has been read.  Time must increase strictly; at
 * least two rows; speed_kmh, when there, positive and the same in every
 * row; transition, when there, 0 or 1, its 1s one run of rows (one
 * transition).  Returns 0, or -1 with "file:line: column: reason:
 * 'value'" in ERR.
 */
int dcref_read(struct dcref *r, struct csvin *in, char *err, size_t errlen);
void dcref_free(struct dcref *r);

/*
 * 1 when T_S lies within the transition (from its first to its last
 * sample with transition = 1, both included), 0 outside it, -1 when the
 * reference has no transition column.
 */
int dcref_transition(const struct dcref *r, double t_s);

/*
 * The reference at T_S (within [t_s[0], t_s[n-1]]): gap and rate by cubic
 * Hermite interpolation on (gap, rate) and (rate, acc), acceleration and
 * jerk linearly.  OUT: gap, rate, acc, jerk.  Returns 0, or -1 outside
 * (or when fewer than two rows are stored).
 */
int dcref_eval(struct dcref *r, double t_s, double out[4]);

/*
 * The instant within the reference whose gap is GAP_M: of the sample
 * intervals the gap crosses, the one nearest NEAR_T_S, the instant found
 * in it by bisection on dcref_eval; when no interval crosses (GAP_M
 * beyond the reference's largest or smallest gap), the sample whose gap
 * is nearest GAP_M (the end value held), of several the one nearest
 * NEAR_T_S.  The reference has at least two rows (dcref_read).
 */
double dcref_time_at_gap(struct dcref *r, double gap_m, double near_t_s);

#endif
