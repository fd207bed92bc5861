/*
 * metrics: stream summaries.  See metrics.h.
 */
#include <float.h>
#include <math.h>

#include "metrics.h"
#include "numfmt.h"
#include "numparse.h"

void
metrics_gapref_init(struct metrics_gapref *m)
{
	*m = (struct metrics_gapref){ 0 };
}

void
metrics_gapref_add(struct metrics_gapref *m, double rate_mps, double acc_mps2,
    double jerk_mps3)
{
	m->rows++;
	m->max_rate_mps = fmax(m->max_rate_mps, fabs(rate_mps));
	m->max_acc_mps2 = fmax(m->max_acc_mps2, fabs(acc_mps2));
	m->max_jerk_mps3 = fmax(m->max_jerk_mps3, fabs(jerk_mps3));
}

void
metrics_options_default(struct metrics_options *o)
{
	o->jerk_cutoff_hz = JERK_CUTOFF_HZ;
	o->comfort_hz = JERK_COMFORT_HZ;
	o->separation_m = METRICS_SEPARATION_M;
	o->release_window_s = METRICS_RELEASE_WINDOW_S;
}

void
metrics_trainsim_init(struct metrics_trainsim *m,
    const struct metrics_options *o)
{
	*m = (struct metrics_trainsim){ .opt = *o, .prev_transition = -1 };
	jerk_init(&m->jerk, o->jerk_cutoff_hz);
	jerk_comfort_init(&m->comfort, o->comfort_hz);
	m->t_end_s = NAN;
}

static void
open_window(struct metrics_trainsim *m, double t_s)
{
	m->has_window = 1;
	m->window_end_s = t_s + METRICS_WINDOW_S;
}

/*
 * After the decoupling time: the release's end, and each new contact,
 * which belongs with its force to the phase it began in.  The release
 * ends once the faces are SEPARATION farther apart than on the decoupling
 * row (a coupler in tension at the release leaves them a millimetre or
 * more apart at once, and its draft gears' rebound closes them again), or
 * RELEASE_WINDOW after the decoupling time.
 */
static void
count_contacts(struct metrics_trainsim *m, double t_s, double gap_m,
    double force)
{
	if (m->in_release && (gap_m >= m->release_gap_m + m->opt.separation_m ||
	    t_s - m->decoupling_time_s >= m->opt.release_window_s))
		m->in_release = 0;
	if (gap_m > 0.0) {
		m->in_contact = 0;
		return;
	}
	if (!m->in_contact) {
		m->in_contact = 1;
		m->contact_in_release = m->in_release;
		if (m->in_release)
			m->release_contacts++;
		else
			m->impacts++;
	}
	if (m->contact_in_release)
		m->max_release_contact_force_N = fmax(
		    m->max_release_contact_force_N, force);
	else
		m->max_impact_force_N = fmax(m->max_impact_force_N, force);
}

/* A new maximum and the time it is first reached. */
static void
raise_max(double *max, double *t_max, double v, double t_s)
{
	if (v > *max) {
		*max = v;
		*t_max = t_s;
	}
}

/*
 * The leader's distance up to this row, and the transition's start and
 * the reference's end.
 */
static void
track_process(struct metrics_trainsim *m, const struct metrics_row *r)
{
	m->prev_dist_m = m->dist_m;
	if (m->rows > 0)
		m->dist_m += 0.5 * (m->prev_v_mps + r->leader_v_mps) *
		    (r->t_s - m->last_t_s);
	m->prev_v_mps = r->leader_v_mps;
	if (r->transition == 1 && !m->has_transition_start) {
		m->has_transition_start = 1;
		m->transition_start_s = r->t_s;
		m->dist_transition_start_m = m->dist_m;
	}
	if (r->transition == 0 && m->prev_transition == 1 &&
	    !m->has_reference_end) {
		m->has_reference_end = 1;
		m->reference_end_s = m->last_t_s;
		m->dist_reference_end_m = m->prev_dist_m;
	}
	m->prev_transition = r->transition;
}

/* The smallest gap before the first coupling, and from the decoupling on. */
static void
track_min_gap(struct metrics_trainsim *m, const struct metrics_row *r)
{
	if (!m->has_coupling && !m->released && !r->coupled) {
		if (!m->has_min_gap_coupling || r->gap_m < m->min_gap_coupling_m)
			m->min_gap_coupling_m = r->gap_m;
		m->has_min_gap_coupling = 1;
	}
	if (m->has_decoupling) {
		if (!m->has_min_gap_decoupling ||
		    r->gap_m < m->min_gap_decoupling_m)
			m->min_gap_decoupling_m = r->gap_m;
		m->has_min_gap_decoupling = 1;
	}
}

/*
 * Stop ST of a train at speed V_MPS on the row at T_S, from the first row
 * with START on: the distance, and the stop's row.
 */
static void
track_stop(struct metrics_stop *st, int start, double t_s, double v_mps)
{
	if (st->stopped || (!st->started && !start))
		return;
	if (!st->started) {
		st->started = 1;
		st->t0_s = t_s;
	} else
		st->dist_m += 0.5 * (st->prev_v_mps + v_mps) * (t_s - st->prev_t_s);
	st->prev_t_s = t_s;
	st->prev_v_mps = v_mps;
	if (v_mps <= METRICS_STOP_MPS) {
		st->stopped = 1;
		st->t_s = t_s;
	}
}

/* The safety events' instants, the unplanned contact, the force and the
 * stops after the event, the wheel slide (metrics.h). */
static void
track_events(struct metrics_trainsim *m, const struct metrics_row *r,
    double force)
{
	int apart = r->gap_m > 0.0 && !r->coupled;

	if (!m->has_event && (r->leader_brake > 0 || r->radio_loss == 1)) {
		m->has_event = 1;
		m->event_t_s = r->t_s;
	}
	if (!m->has_leader_brake && r->leader_brake > 0) {
		m->has_leader_brake = 1;
		m->leader_brake_t_s = r->t_s;
	}
	if (!m->has_follower_brake && r->follower_brake > 0) {
		m->has_follower_brake = 1;
		m->follower_brake_t_s = r->t_s;
	}
	if (!isnan(r->wheel_slide) && (!m->has_slide || r->wheel_slide > m->max_slide)) {
		m->has_slide = 1;
		m->max_slide = r->wheel_slide;
	}
	if (!m->has_event)
		return;
	m->max_force_event_N = fmax(m->max_force_event_N, force);
	if (!isnan(r->coupler_force_N)) {
		m->has_coupler_event = 1;
		m->max_coupler_force_event_N = fmax(m->max_coupler_force_event_N,
		    r->coupler_force_N);
	}
	if (apart)
		m->apart_since_event = 1;
	else if (m->apart_since_event && !m->has_unplanned) {
		m->has_unplanned = 1;
		m->unplanned_t_s = r->t_s;
		if (!isnan(m->prev_gap_rate_mps)) {
			m->has_unplanned_speed = 1;
			m->unplanned_speed_kmh = -3.6 * m->prev_gap_rate_mps;
		}
	}
	if (!isnan(r->leader_v_mps))
		track_stop(&m->leader_stop, r->leader_brake > 0, r->t_s,
		    r->leader_v_mps);
	if (!isnan(r->follower_v_mps)) {
		track_stop(&m->follower_stop_brake, r->leader_brake > 0, r->t_s,
		    r->follower_v_mps);
		track_stop(&m->follower_stop_event, 1, r->t_s, r->follower_v_mps);
	}
}

void
metrics_trainsim_add(struct metrics_trainsim *m, const struct metrics_row *r)
{
	double jerk = jerk_step(&m->jerk, r->t_s, r->f1_acc_mps2);
	double comfort = fabs(jerk_comfort_step(&m->comfort, r->t_s,
	    r->f1_acc_mps2));
	double force = fabs(r->end_coupler_force_N);
	double acc = fabs(r->f1_acc_mps2);

	track_process(m, r);
	if (m->rows > 0) {
		if (!m->prev_coupled && r->coupled && !m->has_coupling) {
			/* the closing speed just before the faces touched: on
			 * the last row with a gap (the first coupled row's rate
			 * already carries up to a sample period of contact force) */
			double rate = m->prev_gap_m > 0.0 ? m->prev_gap_rate_mps : r->gap_rate_mps;

			m->has_coupling = 1;
			m->coupling_time_s = r->t_s;
			m->dist_coupling_m = m->dist_m;
			open_window(m, r->t_s);
			if (!isnan(rate)) {
				m->has_contact_speed = 1;
				m->contact_speed_kmh = -3.6 * rate;
			}
		}
		if (m->prev_coupled && !r->coupled && !m->released) {
			m->released = 1;
			m->release_time_s = r->t_s;
			m->dist_release_m = m->dist_m;
		}
	}
	if (m->has_decoupling)
		count_contacts(m, r->t_s, r->gap_m, force);
	else if (m->released && r->gap_m > 0.0) {
		m->has_decoupling = 1;
		m->decoupling_time_s = r->t_s;
		m->release_gap_m = r->gap_m;
		m->in_release = 1;
		open_window(m, r->t_s);
		count_contacts(m, r->t_s, r->gap_m, force);
	}
	track_min_gap(m, r);
	track_events(m, r, force);
	if (!isfinite(jerk) || !isfinite(comfort))
		m->jerk_nonfinite = 1;
	m->max_comfort_jerk_mps3 = fmax(m->max_comfort_jerk_mps3, comfort);
	raise_max(&m->max_force_N, &m->max_force_t_s, force, r->t_s);
	raise_max(&m->max_acc_mps2, &m->max_acc_t_s, acc, r->t_s);
	raise_max(&m->max_jerk_mps3, &m->max_jerk_t_s, fabs(jerk), r->t_s);
	if (m->has_window && r->t_s <= m->window_end_s) {
		m->max_acc_10s_mps2 = fmax(m->max_acc_10s_mps2, acc);
		m->max_jerk_10s_mps3 = fmax(m->max_jerk_10s_mps3, fabs(jerk));
		m->max_force_10s_N = fmax(m->max_force_10s_N, force);
		m->max_comfort_jerk_10s_mps3 = fmax(
		    m->max_comfort_jerk_10s_mps3, comfort);
	}
	m->prev_t_s = m->last_t_s;
	m->last_t_s = r->t_s;
	m->t_end_s = r->t_end_s;
	m->prev_coupled = r->coupled;
	m->prev_gap_m = r->gap_m;
	m->prev_gap_rate_mps = r->gap_rate_mps;
	m->rows++;
}

int
metrics_trainsim_max_at_end(const struct metrics_trainsim *m)
{
	double from = m->last_t_s - METRICS_END_S;
	int bits = 0;

	if (m->max_force_N > 0.0 && m->max_force_t_s >= from)
		bits |= METRICS_END_FORCE;
	if (m->max_acc_mps2 > 0.0 && m->max_acc_t_s >= from)
		bits |= METRICS_END_ACC;
	if (m->max_jerk_mps3 > 0.0 && m->max_jerk_t_s >= from)
		bits |= METRICS_END_JERK;
	return bits;
}

int
metrics_trainsim_window_cut(const struct metrics_trainsim *m)
{
	return m->has_window && m->last_t_s < m->window_end_s;
}

/*
 * T1 - T0 for two sample times, as the double nearest the difference of
 * their decimals when that is within the rounding of the subtraction
 * (75.15 - 30 is 45.150000000000006 in binary arithmetic, 45.15 here).
 */
static double
time_difference(double t1, double t0)
{
	double d = t1 - t0, c;
	char buf[NUMFMT_MAX];

	numfmt_format(buf, sizeof(buf), d, 15);
	if (numparse_double(buf, &c) == NUMPARSE_OK &&
	    fabs(c - d) <= 2 * DBL_EPSILON * fmax(fabs(t0), fabs(t1)))
		return c;
	return d;
}

int
metrics_trainsim_process(const struct metrics_trainsim *m, double *time_s,
    double *length_m)
{
	double t0, t1, d0, d1;

	if (m->has_coupling && m->has_transition_start &&
	    m->transition_start_s <= m->coupling_time_s) {
		t0 = m->transition_start_s;
		d0 = m->dist_transition_start_m;
		t1 = m->coupling_time_s;
		d1 = m->dist_coupling_m;
	} else if (!m->has_coupling && m->released && m->has_reference_end &&
	    m->reference_end_s >= m->release_time_s) {
		t0 = m->release_time_s;
		d0 = m->dist_release_m;
		t1 = m->reference_end_s;
		d1 = m->dist_reference_end_m;
	} else
		return 0;
	*time_s = time_difference(t1, t0);
	*length_m = d1 - d0;
	return isnan(*length_m) ? 1 : 3;
}

int
metrics_trainsim_min_gap(const struct metrics_trainsim *m, double *gap_m)
{
	if (m->has_coupling || !m->released) {
		*gap_m = m->min_gap_coupling_m;
		return m->has_min_gap_coupling;
	}
	*gap_m = m->min_gap_decoupling_m;
	return m->has_min_gap_decoupling;
}

int
metrics_trainsim_cut_short(const struct metrics_trainsim *m)
{
	double half = m->rows > 1 ? 0.5 * (m->last_t_s - m->prev_t_s) : 0.0;

	return m->rows > 0 && !isnan(m->t_end_s) &&
	    m->last_t_s + half < m->t_end_s;
}

int
metrics_trainsim_stop(const struct metrics_trainsim *m, int leader,
    double *time_s, double *dist_m)
{
	const struct metrics_stop *st = leader ? &m->leader_stop :
	    m->has_leader_brake ? &m->follower_stop_brake : &m->follower_stop_event;

	if (!st->stopped)
		return 0;
	*time_s = time_difference(st->t_s, st->t0_s);
	*dist_m = st->dist_m;
	return 1;
}
