/*
 * simtable: trainsim's output table (simtable.h).  The columns are one
 * table (columns[] below), which gives both the header and every row.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "simtable.h"
#include "train.h"

/* Where a sample has a value for a column (else the field is empty). */
enum column_when {
	ALWAYS,
	TWO_TRAINS,     /* two trains (--train coupled or dynamic) */
	SCENARIO,       /* --train dynamic, and the value is not NAN (none yet) */
	EVENT           /* the column exists only in a run with a safety event
	                 * (a leader brake, a radio loss: dcsafety_has_event);
	                 * a NAN value is an empty field */
};

/* What a column's getter reads: the sample, and car or coupler I (0-based). */
struct sample_at {
	struct simtable *t;
	const struct sim *s;
	const struct train *tr;
	int i;
};

struct column {
	const char *name;
	enum column_when when;
	double (*get)(const struct sample_at *at);
};

/* The columns' instances in output order: the header and each row. */
struct simtable_cell {
	const struct column *col;
	int i;
	char name[48];
};

static double
col_t(const struct sample_at *at)
{
	return at->s->t_s;
}

static double
col_gap(const struct sample_at *at)
{
	return sim_gap(at->s);
}

static double
col_gap_ref(const struct sample_at *at)
{
	return at->t->view.gap_ref_m;
}

static double
col_gap_meas(const struct sample_at *at)
{
	return at->t->view.gap_meas_m;
}

static double
col_coupled(const struct sample_at *at)
{
	if (at->t->dc != NULL)
		return at->t->view.coupled;
	return at->tr->end_mode == TRAIN_COUPLER_LATCHED;
}

static double
col_end_force(const struct sample_at *at)
{
	return sim_end_coupler_force(at->s);
}

static double
col_leader_v(const struct sample_at *at)
{
	return train_car_v(at->tr, at->s->y, 0);
}

static double
col_follower_v(const struct sample_at *at)
{
	return train_car_v(at->tr, at->s->y, at->tr->split);
}

static double
col_leader_tb(const struct sample_at *at)
{
	return train_applied_tb(at->tr, at->s->y, 0);
}

static double
col_follower_tb(const struct sample_at *at)
{
	return train_applied_tb(at->tr, at->s->y, 1);
}

static double
col_f1_acc(const struct sample_at *at)
{
	return train_car_acc(at->tr, at->s->dydt, at->tr->split);
}

static double
col_gap_target(const struct sample_at *at)
{
	return at->t->view.gap_target_m;
}

/* The relative speed at the joint: the leader's last car minus the
 * follower's first (positive opening). */
static double
col_gap_rate(const struct sample_at *at)
{
	return train_car_v(at->tr, at->s->y, at->tr->split - 1) -
	    train_car_v(at->tr, at->s->y, at->tr->split);
}

/* Jerk of the output samples through lib/jerk.c, the filter metrics
 * uses, so that the column and metrics' maxima agree (one call a row). */
static double
col_f1_jerk(const struct sample_at *at)
{
	return jerk_step(&at->t->jerk, at->s->t_s, col_f1_acc(at));
}

/* The controller's own filtered gap, once it runs (or tracks while
 * latched): what it acts on, against gap_m and gap_meas_m. */
static double
col_gap_est(const struct sample_at *at)
{
	return at->t->view.gap_est_m;
}

/* The reference's transition flag at t (metrics: where a process starts
 * and its reference ends). */
static double
col_transition(const struct sample_at *at)
{
	return at->t->view.transition;
}

/* The time of the run's last planned row, sim_step's t at the last
 * sampled step: metrics tells a stream cut short by it. */
static double
col_t_end(const struct sample_at *at)
{
	long last = at->s->nsteps - at->s->nsteps % at->s->steps_per_sample;

	return at->s->steps_per_s > 0.0 ? (double)last / at->s->steps_per_s :
	    last * at->s->cfg.dt_s;
}

/* The event columns (dcsafety.h): the brake levels demanded of each
 * train, 0 none, 1 service, 2 emergency. */
static double
col_leader_brake(const struct sample_at *at)
{
	int l, f;

	dcsafety_levels(&at->t->dc->safety, at->s->t_s, at->t->view.coupled == 1,
	    &l, &f);
	return l;
}

static double
col_follower_brake(const struct sample_at *at)
{
	int l, f;

	dcsafety_levels(&at->t->dc->safety, at->s->t_s, at->t->view.coupled == 1,
	    &l, &f);
	return f;
}

/* 1 when a leader message sent at t is lost (in a --radio-loss window). */
static double
col_radio_loss(const struct sample_at *at)
{
	return dcsafety_lost_at(&at->t->dc->safety, at->s->t_s);
}

/* The largest wheel slide of the row (2D; NAN, an empty field, lumped). */
static double
col_wheel_slide(const struct sample_at *at)
{
	return train_wheel_slide(at->tr, at->s->y);
}

static double
col_car_x(const struct sample_at *at)
{
	return train_car_x(at->tr, at->s->y, at->i);
}

static double
col_car_v(const struct sample_at *at)
{
	return train_car_v(at->tr, at->s->y, at->i);
}

static double
col_car_acc(const struct sample_at *at)
{
	return train_car_acc(at->tr, at->s->dydt, at->i);
}

static double
col_coupler_force(const struct sample_at *at)
{
	return train_coupler_force(at->tr, at->s->y, at->i);
}

static double
col_coupler_deflection(const struct sample_at *at)
{
	return train_coupler_deflection(at->tr, at->s->y, at->i);
}

static double
col_car_tb(const struct sample_at *at)
{
	return train_car_tb(at->tr, at->s->y, at->i);
}

/*
 * Which cars or couplers a column is written for: once a row; with
 * --full, every car (named carN_...), every coupler (couplerN_...), every
 * motor car (carN_...).  Per-car columns are grouped by car.
 */
enum column_set { EVERY_ROW, EVERY_CAR, EVERY_COUPLER, EVERY_MOTOR_CAR };

static const struct column_group {
	enum column_set set;
	const char *prefix;             /* "car" gives car1_x_m, ... */
	struct column cols[32];         /* up to the first without a name */
} columns[] = {
	{ EVERY_ROW, NULL, {
		{ "t_s", ALWAYS, col_t },
		{ "gap_m", TWO_TRAINS, col_gap },
		{ "gap_ref_m", SCENARIO, col_gap_ref },
		{ "gap_meas_m", SCENARIO, col_gap_meas },
		{ "coupled", TWO_TRAINS, col_coupled },
		{ "end_coupler_force_N", TWO_TRAINS, col_end_force },
		{ "leader_v_mps", ALWAYS, col_leader_v },
		{ "follower_v_mps", TWO_TRAINS, col_follower_v },
		{ "leader_tb_N", ALWAYS, col_leader_tb },
		{ "follower_tb_N", TWO_TRAINS, col_follower_tb },
		{ "f1_acc_mps2", TWO_TRAINS, col_f1_acc },
		{ "gap_target_m", SCENARIO, col_gap_target },
		{ "gap_rate_mps", TWO_TRAINS, col_gap_rate },
		{ "f1_jerk_mps3", TWO_TRAINS, col_f1_jerk },
		{ "gap_est_m", SCENARIO, col_gap_est },
		{ "transition", SCENARIO, col_transition },
		{ "t_end_s", ALWAYS, col_t_end },
		{ "leader_brake", EVENT, col_leader_brake },
		{ "follower_brake", EVENT, col_follower_brake },
		{ "radio_loss", EVENT, col_radio_loss },
		{ "wheel_slide", EVENT, col_wheel_slide },
	} },
	{ EVERY_CAR, "car", {
		{ "x_m", ALWAYS, col_car_x },
		{ "v_mps", ALWAYS, col_car_v },
		{ "acc_mps2", ALWAYS, col_car_acc },
	} },
	{ EVERY_COUPLER, "coupler", {
		{ "force_N", ALWAYS, col_coupler_force },
		{ "deflection_m", ALWAYS, col_coupler_deflection },
	} },
	{ EVERY_MOTOR_CAR, "car", {
		{ "tb_N", ALWAYS, col_car_tb },
	} },
};

#define NCOLS (int)(sizeof(columns[0].cols) / sizeof(columns[0].cols[0]))

/* 1 when SET has an instance for car or coupler I of TR. */
static int
in_set(enum column_set set, const struct train *tr, int i)
{
	switch (set) {
	case EVERY_ROW:
		return i == 0;
	case EVERY_CAR:
		return i < tr->n;
	case EVERY_COUPLER:
		return i + 1 < tr->n;
	case EVERY_MOTOR_CAR:
		return i < tr->n && tr->motor[i] > 0.0;
	}
	return 0;
}

/*
 * Lays out the cells (when CELLS is not NULL) and returns their count;
 * the EVENT columns only when EVENTS.
 */
static int
lay_out(const struct train *tr, int full, int events,
    struct simtable_cell *cells)
{
	const size_t ngroups = sizeof(columns) / sizeof(columns[0]);
	const struct column_group *g;
	const struct column *c;
	int i, k = 0;
	size_t gi;

	for (gi = 0; gi < (full ? ngroups : 1); gi++) {
		g = &columns[gi];
		for (i = 0; i < tr->n; i++) {
			if (!in_set(g->set, tr, i))
				continue;
			for (c = g->cols; c < g->cols + NCOLS && c->name != NULL;
			    c++) {
				if (c->when == EVENT && !events)
					continue;
				if (cells == NULL) {
					k++;
					continue;
				}
				cells[k].col = c;
				cells[k].i = i;
				if (g->prefix != NULL)
					snprintf(cells[k].name, sizeof(cells[k].name),
					    "%s%d_%s", g->prefix, i + 1, c->name);
				else
					snprintf(cells[k].name, sizeof(cells[k].name),
					    "%s", c->name);
				k++;
			}
		}
	}
	return k;
}

int
simtable_start(struct simtable *w, struct csvout *out, const struct train *tr,
    int full, struct dcsim *dc)
{
	const char **names;
	int k, rc;

	w->out = out;
	w->dc = dc;
	jerk_init(&w->jerk, JERK_CUTOFF_HZ);
	w->events = dc != NULL && dcsafety_has_event(&dc->safety);
	w->ncells = lay_out(tr, full, w->events, NULL);
	w->cells = calloc((size_t)w->ncells, sizeof(*w->cells));
	names = calloc((size_t)w->ncells, sizeof(*names));
	if (w->cells == NULL || names == NULL) {
		free(names);
		snprintf(out->err, sizeof(out->err), "out of memory");
		return -1;
	}
	lay_out(tr, full, w->events, w->cells);
	for (k = 0; k < w->ncells; k++)
		names[k] = w->cells[k].name;
	rc = csvout_header(out, names, w->ncells);
	free(names);
	return rc;
}

/* One field of a row: the cell's value, or empty where it has none. */
static int
write_cell(struct simtable *w, const struct simtable_cell *c, struct sample_at *at)
{
	double v;

	switch (c->col->when) {
	case TWO_TRAINS:
		if (at->tr->ntrains != 2)
			return csvout_blank(w->out);
		break;
	case SCENARIO:
		if (w->dc == NULL)
			return csvout_blank(w->out);
		break;
	case ALWAYS:
	case EVENT:
		break;
	}
	at->i = c->i;
	v = c->col->get(at);
	if ((c->col->when == SCENARIO || c->col->when == EVENT) && isnan(v))
		return csvout_blank(w->out);
	return csvout_num(w->out, v);
}

int
simtable_row(struct simtable *w, const struct sim *s)
{
	struct sample_at at = { w, s, &s->train, 0 };
	const struct simtable_cell *c;

	if (w->dc != NULL)
		dcsim_view(w->dc, s->t_s, &w->view);
	for (c = w->cells; c < w->cells + w->ncells; c++)
		if (write_cell(w, c, &at) != 0)
			return -1;
	return csvout_end_row(w->out);
}

void
simtable_free(struct simtable *w)
{
	free(w->cells);
	w->cells = NULL;
	w->ncells = 0;
}
