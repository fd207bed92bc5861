/*
 * metrics: stream summaries.  See metrics.h.
 */
#include <math.h>

#include "metrics.h"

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
metrics_trainsim_init(struct metrics_trainsim *m, double jerk_cutoff_hz)
{
	*m = (struct metrics_trainsim){ 0 };
	jerk_init(&m->jerk, jerk_cutoff_hz);
}

static void
open_window(struct metrics_trainsim *m, double t_s)
{
	m->has_window = 1;
	m->window_end_s = t_s + METRICS_WINDOW_S;
}

void
metrics_trainsim_add(struct metrics_trainsim *m, double t_s, double gap_m,
    int coupled, double end_coupler_force_N, double f1_acc_mps2)
{
	double jerk = jerk_step(&m->jerk, t_s, f1_acc_mps2);
	double force = fabs(end_coupler_force_N);
	double acc = fabs(f1_acc_mps2);

	if (m->rows > 0) {
		if (!m->prev_coupled && coupled && !m->has_coupling) {
			m->has_coupling = 1;
			m->coupling_time_s = t_s;
			open_window(m, t_s);
		}
		if (m->prev_coupled && !coupled && !m->released) {
			m->released = 1;
			m->release_time_s = t_s;
		}
	}
	if (m->has_decoupling) {
		if (gap_m <= 0.0) {
			if (!m->in_contact)
				m->impacts++;
			m->in_contact = 1;
			m->max_impact_force_N = fmax(m->max_impact_force_N,
			    force);
		} else
			m->in_contact = 0;
	} else if (m->released && gap_m > 0.0) {
		m->has_decoupling = 1;
		m->decoupling_time_s = t_s;
		open_window(m, t_s);
	}
	if (!isfinite(jerk))
		m->jerk_nonfinite = 1;
	m->max_force_N = fmax(m->max_force_N, force);
	m->max_acc_mps2 = fmax(m->max_acc_mps2, acc);
	m->max_jerk_mps3 = fmax(m->max_jerk_mps3, fabs(jerk));
	if (m->has_window && t_s <= m->window_end_s) {
		m->max_acc_10s_mps2 = fmax(m->max_acc_10s_mps2, acc);
		m->max_jerk_10s_mps3 = fmax(m->max_jerk_10s_mps3, fabs(jerk));
	}
	m->prev_coupled = coupled;
	m->rows++;
}
